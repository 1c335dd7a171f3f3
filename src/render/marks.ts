/**
 * The small marks every picture and plot draws again and again — a dot, a ringed disc, a
 * straight line — written once (the curve and its velocity are shapes.ts's strokeCurve and
 * drawVelocity).
 */
import type { Pen } from './pen';

/** A full circle as a new current path. */
export function circlePath(pen: Pen, x: number, y: number, r: number): void {
  pen.beginPath();
  pen.arc(x, y, r, 0, Math.PI * 2);
}

/** A disc filled in `fill` and ringed in `ring`, `width` px wide. */
export function ringedDot(
  pen: Pen,
  x: number,
  y: number,
  r: number,
  fill: string,
  ring: string,
  width: number,
): void {
  pen.fillStyle = fill;
  pen.strokeStyle = ring;
  pen.lineWidth = width;
  circlePath(pen, x, y, r);
  pen.fill();
  pen.stroke();
}

/** A straight line from (x0, y0) to (x1, y1) in the pen's current style. */
export function strokeLine(pen: Pen, x0: number, y0: number, x1: number, y1: number): void {
  pen.beginPath();
  pen.moveTo(x0, y0);
  pen.lineTo(x1, y1);
  pen.stroke();
}
