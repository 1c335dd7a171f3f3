/**
 * The curve the constraints scene's own basis draws, Q(t) = T·M·G with M = A⁻¹: the curve, each
 * derivative row as an arrow leaving the curve at Q(t), and, with the slide's row, the curve's
 * real Q'(0) beside the one the row claims. A singular set draws no curve, only why.
 */
import type { Vec2 } from '../../math';
import type { Camera } from '../camera';
import { worldToScreen } from '../camera';
import type { Theme } from '../palette';
import { GEOMETRY_DASHES } from '../palette';
import type { Pen } from '../pen';
import { drawArrow, haloText, strokeCurve } from '../shapes';
import { ringedDot } from '../marks';

/** A derivative row of G drawn as a vector: from where on the curve it is taken to its tip. */
export interface RowVector {
  readonly row: number;
  readonly anchor: Vec2;
  readonly tip: Vec2;
}

export interface BasisCurvePicture {
  /** The curve's samples, x0, y0, x1, y1, … */
  readonly samples: Float64Array;
  readonly vectors: readonly RowVector[];
  /** The curve's own Q'(0), from Q(0) at a third of its length; none without the slide's row. */
  readonly realTangent: { readonly from: Vec2; readonly to: Vec2 } | undefined;
}

export function drawBasisCurve(pen: Pen, cam: Camera, th: Theme, v: BasisCurvePicture): void {
  const k = th.strokeScale;
  const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
  strokeCurve(pen, cam, th, v.samples);
  if (v.realTangent) {
    const tip = scr(v.realTangent.to);
    drawArrow(pen, scr(v.realTangent.from), tip, th.polygon, 2 * k, [3, 4]);
    const font = `italic ${th.fontSize}px ${th.fontFamily}`;
    haloText(pen, "real Q'(0)", tip[0] + 8 * k, tip[1] + 18 * k, th.label, th.background, font);
  }
  for (const vector of v.vectors) drawRowVector(pen, cam, th, vector);
}

/** The arrow in the row's colour and dash, and a small ring at Q(t) where it is taken. */
function drawRowVector(pen: Pen, cam: Camera, th: Theme, { row, anchor, tip }: RowVector): void {
  const k = th.strokeScale;
  const color = th.geometry[row] ?? th.curve;
  const dash = (GEOMETRY_DASHES[row] ?? []).map((x) => x * k);
  const [ax, ay] = worldToScreen(cam, anchor[0], anchor[1]);
  drawArrow(pen, [ax, ay], worldToScreen(cam, tip[0], tip[1]), color, 2.25 * k, dash);
  pen.save();
  ringedDot(pen, ax, ay, 4.5 * k, th.background, color, 2 * k);
  pen.restore();
}

/** In place of the curve: why there is none. */
export function drawNoCurve(pen: Pen, cam: Camera, th: Theme): void {
  pen.save();
  pen.fillStyle = th.label;
  pen.font = `600 ${th.fontSize + 3}px ${th.fontFamily}`;
  pen.textAlign = 'center';
  pen.textBaseline = 'middle';
  pen.fillText('No curve: these constraints do not determine one.', cam.width / 2, cam.height / 2);
  pen.restore();
}
