/** Primitive marks of the curve view, in canvas CSS px: polylines, arrows, handles. */
import type { Vec2 } from '../math/vector';
import type { Camera } from './camera';
import type { HaloLabel } from './labelSprites';
import { labelStampOf } from './labelSprites';
import { worldToScreen, worldToScreenMany } from './camera';
import type { Theme } from './palette';
import type { Pen } from './pen';

/** Screen points of the last polyline of world points, reused from frame to frame. */
let screenSamples = new Float64Array(0);

/** A polyline through world points stored as x0,y0,x1,y1,… (the curve's sample buffer). */
export function strokeSamples(
  pen: Pen,
  cam: Camera,
  samples: Float64Array,
  count = samples.length / 2,
): void {
  if (screenSamples.length < 2 * count) screenSamples = new Float64Array(2 * count);
  const at = worldToScreenMany(cam, samples, count, screenSamples);
  pen.beginPath();
  for (let i = 0; i < count; i++) {
    if (i === 0) pen.moveTo(at[0]!, at[1]!);
    else pen.lineTo(at[2 * i]!, at[2 * i + 1]!);
  }
  pen.stroke();
}

/** The curve Q(t) itself: its samples in the curve colour, three strokes wide, rounded. */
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

/** A polyline or polygon through screen points. */
export function pathThrough(pen: Pen, points: readonly Vec2[], closed = false): void {
  pen.beginPath();
  points.forEach(([x, y], i) => (i === 0 ? pen.moveTo(x, y) : pen.lineTo(x, y)));
  if (closed) pen.closePath();
}

/** An arrow from `from` to `to` (screen px) with a filled head scaled to the line width. */
export function drawArrow(
  pen: Pen,
  from: Vec2,
  to: Vec2,
  color: string,
  width: number,
  dash: readonly number[] = [],
): void {
  const dx = to[0] - from[0];
  const dy = to[1] - from[1];
  const len = Math.hypot(dx, dy);
  if (!(len > 0.5)) return;
  const ux = dx / len;
  const uy = dy / len;
  const head = Math.min(len * 0.6, 7 + width * 3);
  const baseX = to[0] - ux * head;
  const baseY = to[1] - uy * head;
  pen.save();
  pen.strokeStyle = color;
  pen.fillStyle = color;
  pen.lineWidth = width;
  pen.lineCap = 'round';
  pen.setLineDash(dash);
  pen.beginPath();
  pen.moveTo(from[0], from[1]);
  pen.lineTo(baseX + ux * 1, baseY + uy * 1);
  pen.stroke();
  pen.setLineDash([]);
  pen.beginPath();
  pen.moveTo(to[0], to[1]);
  pen.lineTo(baseX - uy * head * 0.45, baseY + ux * head * 0.45);
  pen.lineTo(baseX + uy * head * 0.45, baseY - ux * head * 0.45);
  pen.closePath();
  pen.fill();
  pen.restore();
}

export type HandleShape = 'point' | 'tangent';

export interface HandleStyle {
  readonly color: string;
  readonly ring: string;
  readonly radius: number;
  readonly shape: HandleShape;
  readonly emphasis: 'none' | 'hover' | 'active';
}

/** A control handle: a filled disc for a point, a diamond for a tangent tip. */
export function drawHandle(pen: Pen, at: Vec2, style: HandleStyle): void {
  const r =
    style.radius * (style.emphasis === 'active' ? 1.25 : style.emphasis === 'hover' ? 1.12 : 1);
  const [x, y] = at;
  pen.save();
  if (style.emphasis !== 'none') {
    pen.globalAlpha = 0.18;
    pen.fillStyle = style.color;
    pen.beginPath();
    pen.arc(x, y, r * 2.1, 0, Math.PI * 2);
    pen.fill();
    pen.globalAlpha = 1;
  }
  pen.beginPath();
  handleOutline(pen, style.shape, x, y, r);
  fillAndRing(pen, style, r);
}

/** Adds one handle's outline to the current path: a disc, or a diamond for a tangent tip. */
function handleOutline(pen: Pen, shape: HandleStyle['shape'], x: number, y: number, r: number) {
  if (shape === 'point') {
    pen.arc(x, y, r, 0, Math.PI * 2);
  } else {
    const d = r * 1.25;
    pen.moveTo(x, y - d);
    pen.lineTo(x + d, y);
    pen.lineTo(x, y + d);
    pen.lineTo(x - d, y);
    pen.closePath();
  }
}

/** Fills the handle path in its colour, rings it, and restores the pen saved before. */
function fillAndRing(pen: Pen, style: Pick<HandleStyle, 'color' | 'ring'>, r: number): void {
  pen.fillStyle = style.color;
  pen.fill();
  pen.lineWidth = Math.max(1.5, r * 0.32);
  pen.strokeStyle = style.ring;
  pen.stroke();
  pen.restore();
}

/** Where a halo's copies of a text stand, in steps of 1.5 px: the four sides, then the corners. */
const HALO: readonly (readonly [number, number])[] = [
  [-1, 0],
  [1, 0],
  [0, -1],
  [0, 1],
  [-1, -1],
  [1, 1],
  [-1, 1],
  [1, -1],
];

/** The halo of a text at (x, y): the text filled around it in the pen's fill style. */
export function fillHalo(pen: Pen, text: string, x: number, y: number): void {
  for (let i = 0; i < HALO.length; i++) {
    const [ox, oy] = HALO[i]!;
    pen.fillText(text, x + ox * 1.5, y + oy * 1.5);
  }
}

/** A text label with a halo so it stays readable over grid and curve. */
export function haloText(
  pen: Pen,
  text: string,
  x: number,
  y: number,
  color: string,
  halo: string,
  font: string,
): void {
  const label: HaloLabel = { text, color, halo, font };
  // A screen's canvas copies the label's bitmap (labelSprites.ts); other pens get the text.
  if (labelStampOf(pen)?.stamp(label, x, y, paintHaloText)) return;
  pen.save();
  paintHaloText(pen, label, x, y);
  pen.restore();
}

function paintHaloText(pen: Pen, label: HaloLabel, x: number, y: number): void {
  pen.font = label.font;
  pen.textAlign = 'left';
  pen.textBaseline = 'bottom';
  pen.fillStyle = label.halo;
  fillHalo(pen, label.text, x, y);
  pen.fillStyle = label.color;
  pen.fillText(label.text, x, y);
}

/**
 * The moving point Q(t): a ring in the point colour over the background, and its label
 * (`Q(0.3)`) beside it, `labelDy` px below the centre (negative: above). `k` is the theme's
 * stroke scale.
 */
export function drawMovingPoint(
  pen: Pen,
  at: Vec2,
  label: string,
  th: Theme,
  k: number,
  radius: number,
  labelDy: number,
): void {
  drawMovingRing(pen, at, th, k, radius);
  haloText(
    pen,
    label,
    at[0] + 10 * k,
    at[1] + labelDy * k,
    th.point,
    th.background,
    `600 ${th.fontSize + 1}px ${th.fontFamily}`,
  );
}

/** The moving point's ring alone (the 3D view writes its name with the other names). */
export function drawMovingRing(pen: Pen, at: Vec2, th: Theme, k: number, radius: number): void {
  pen.save();
  pen.fillStyle = th.background;
  pen.strokeStyle = th.point;
  pen.lineWidth = 3 * k;
  pen.beginPath();
  pen.arc(at[0], at[1], radius * k, 0, Math.PI * 2);
  pen.fill();
  pen.stroke();
  pen.restore();
}

/**
 * Many handles of one style at once (screen points x0, y0, x1, y1, …): one path, one fill,
 * one stroke, where drawHandle would save, fill, stroke and restore for each — a spline of
 * 1000 ducks draws all of them every frame. Looks as drawHandle does with emphasis 'none'
 * (where two overlap, the rings all lie over the discs).
 */
export function drawHandles(
  pen: Pen,
  points: ArrayLike<number>,
  count: number,
  style: Omit<HandleStyle, 'emphasis'>,
): void {
  if (count === 0) return;
  const r = style.radius;
  pen.save();
  pen.beginPath();
  for (let i = 0; i < count; i++) {
    const x = points[2 * i]!;
    const y = points[2 * i + 1]!;
    // Each disc its own subpath: without the move, arc() would join it to the last one.
    if (style.shape === 'point') pen.moveTo(x + r, y);
    handleOutline(pen, style.shape, x, y, r);
  }
  fillAndRing(pen, style, r);
}
