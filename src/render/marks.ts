/**
 * The small marks every picture and plot draws again and again — a dot, a ringed disc, a
 * straight line, a sampled curve — written once.
 */
import type { Camera } from './camera';
import type { Pen } from './pen';
import { strokeSamples } from './shapes';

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

/** A curve's samples (world x0, y0, x1, y1, …) as a solid line with round joins and caps. */
export function strokeCurve(
  pen: Pen,
  cam: Camera,
  samples: Float64Array,
  color: string,
  width: number,
): void {
  pen.save();
  pen.strokeStyle = color;
  pen.lineWidth = width;
  pen.lineJoin = 'round';
  pen.lineCap = 'round';
  strokeSamples(pen, cam, samples);
  pen.restore();
}
