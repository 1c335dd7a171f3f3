/**
 * The small marks every picture and plot draws again and again — a dot, a ringed disc, a
 * straight line, the curve and its velocity — written once. (strokeCurve and drawVelocity are,
 * call for call, the plane branch's in shapes.ts: one of the two goes when they meet.)
 */
import type { Vec2 } from '../math/vector';
import type { Camera } from './camera';
import { worldToScreen } from './camera';
import type { Theme } from './palette';
import type { Pen } from './pen';
import { drawArrow, strokeSamples } from './shapes';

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

/** The curve Q(t) from its samples (world x0, y0, x1, y1, …): three strokes wide, rounded. */
export function strokeCurve(pen: Pen, cam: Camera, th: Theme, samples: Float64Array): void {
  pen.save();
  pen.strokeStyle = th.curve;
  pen.lineWidth = 3 * th.strokeScale;
  pen.lineJoin = 'round';
  pen.lineCap = 'round';
  strokeSamples(pen, cam, samples);
  pen.restore();
}

/** The velocity Q′(t) at world point Q(t) = `q`: a dashed arrow a third of its length. */
export function drawVelocity(
  pen: Pen,
  cam: Camera,
  th: Theme,
  q: Vec2,
  v: readonly number[],
  width: number,
): void {
  const tip = worldToScreen(cam, q[0] + (v[0] ?? 0) / 3, q[1] + (v[1] ?? 0) / 3);
  drawArrow(pen, worldToScreen(cam, q[0], q[1]), tip, th.velocity, width, [7, 4]);
}
