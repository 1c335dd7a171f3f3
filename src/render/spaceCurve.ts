/**
 * One cubic in space, drawn in any view of the 3D view: the control polygon (or, for Hermite,
 * the tangent arrows), the curve's shadow on the ground, the curve, its velocity at t, and
 * Q(t) as a mark in depth order with the handles.
 */
import type { Vec3 } from '../math/vector3';
import type { Theme } from './palette';
import type { Pen } from './pen';
import type { DepthItem, SpaceFrame } from './space';
import { drawArrow3, movingPointItem, strokePolyline3 } from './space';

/** What the picture of one space curve needs, worked out from its state. */
export interface SpaceCurvePicture {
  /** The control polygon through these points (Bezier, Catmull-Rom, B-spline). */
  readonly polygon?: readonly Vec3[];
  /** Tangent arrows (Hermite): from, to, and the colour of their row of G. */
  readonly arrows?: readonly { readonly from: Vec3; readonly to: Vec3; readonly color: string }[];
  /** Samples of Q(t), x0, y0, z0, x1, …. */
  readonly samples: Float64Array;
  /** Q(t) and its name ("Q(0.3)"). */
  readonly point: Vec3;
  readonly pointLabel: string;
  /** Q'(t), drawn at a third of its length from Q(t), when shown. */
  readonly velocity?: Vec3;
}

/** The curve's shadow colour: the polygon's grey, faint. */
function shadow(pen: Pen, frame: SpaceFrame, th: Theme, samples: Float64Array): void {
  pen.save();
  pen.strokeStyle = th.polygon;
  pen.globalAlpha = 0.55;
  pen.lineWidth = 2 * th.strokeScale;
  pen.lineJoin = 'round';
  pen.lineCap = 'round';
  strokePolyline3(pen, frame, samples, samples.length / 3, true);
  pen.restore();
}

/**
 * The curve's lines: polygon or tangent arrows, the shadow on the ground (in the 3D view: the
 * draughtsman's views show the curve itself flattened), the curve, and the velocity.
 */
export function drawSpaceCurve(pen: Pen, frame: SpaceFrame, picture: SpaceCurvePicture): void {
  const th = frame.theme;
  const k = th.strokeScale;
  if (frame.kind === 'orbit') shadow(pen, frame, th, picture.samples);
  if (picture.polygon) {
    const xyz = new Float64Array(picture.polygon.flat());
    pen.save();
    pen.strokeStyle = th.polygon;
    pen.lineWidth = 1.25 * k;
    pen.setLineDash([6, 5]);
    strokePolyline3(pen, frame, xyz, picture.polygon.length);
    pen.restore();
  }
  for (const a of picture.arrows ?? []) drawArrow3(pen, frame, a.from, a.to, a.color, 2 * k);
  pen.save();
  pen.strokeStyle = th.curve;
  pen.lineWidth = 3 * k;
  pen.lineJoin = 'round';
  pen.lineCap = 'round';
  strokePolyline3(pen, frame, picture.samples);
  pen.restore();
  const v = picture.velocity;
  if (v) {
    const q = picture.point;
    const tip: Vec3 = [q[0] + v[0] / 3, q[1] + v[1] / 3, q[2] + v[2] / 3];
    drawArrow3(pen, frame, q, tip, th.velocity, 2.25 * k, [7, 4]);
  }
}

/** Q(t) as a mark drawn in depth order with the handles. */
export function spaceCurveMarks(frame: SpaceFrame, picture: SpaceCurvePicture): DepthItem[] {
  return [movingPointItem(frame, picture.point, picture.pointLabel)];
}
