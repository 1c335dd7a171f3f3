/**
 * One cubic curve as the curve view draws it, between the grid and the handles: Hermite's
 * tangents as arrows, or the control polygon (and on request its convex hull); the curve; the
 * moving point Q(t) and, on request, its velocity.
 */
import { convexHull } from '../math/convexHull';
import { evaluate, velocity } from '../math/curve';
import { formatDecimal } from '../math/format';
import type { Matrix } from '../math/matrix';
import type { Vec2 } from '../math/vector';
import type { Camera } from './camera';
import { worldToScreen } from './camera';
import type { Theme } from './palette';
import type { Pen } from './pen';
import { drawArrow, drawMovingPoint, drawVelocity, pathThrough, strokeCurve } from './shapes';

/** A tangent drawn as an arrow from `from` to `to` (world), in the colour of its row of G. */
export interface TangentArrow {
  readonly row: number;
  readonly from: Vec2;
  readonly to: Vec2;
}

/** What one curve figure shows. */
export interface CurveMarks {
  /** Hermite's tangents; undefined for a basis of control points, which has a polygon. */
  readonly tangents?: readonly TangentArrow[];
  /** The control points, joined by the dashed control polygon (not for Hermite). */
  readonly polygon: readonly Vec2[];
  /** Shade the control points' convex hull. */
  readonly hull: boolean;
  /** C = M·G, for Q(t) and Q′(t). */
  readonly c: Matrix;
  /** The curve's samples, x0,y0,x1,y1,… */
  readonly samples: Float64Array;
  readonly t: number;
  /** Draw the velocity Q′(t), at a third of its length. */
  readonly velocity: boolean;
}

/** Draws one curve figure: polygon or tangent arrows, the curve, Q(t) and its velocity. */
export function drawCurveFigure(pen: Pen, cam: Camera, th: Theme, m: CurveMarks): void {
  const k = th.strokeScale;
  const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
  if (m.tangents) {
    for (const a of m.tangents)
      drawArrow(pen, scr(a.from), scr(a.to), th.geometry[a.row] ?? th.curve, 2 * k);
  } else drawControlPolygon(pen, th, m, scr);

  strokeCurve(pen, cam, th, m.samples);

  const q = evaluate(m.c, m.t) as unknown as Vec2;
  if (m.velocity) drawVelocity(pen, cam, th, q, velocity(m.c, m.t), 2.25 * k);
  drawMovingPoint(pen, scr(q), `Q(${formatDecimal(m.t)})`, th, k, 6, -8);
}

/** The convex hull, if asked for, and the dashed control polygon. */
function drawControlPolygon(pen: Pen, th: Theme, m: CurveMarks, scr: (p: Vec2) => Vec2): void {
  if (m.hull) {
    pen.save();
    pen.fillStyle = th.hull;
    pathThrough(pen, convexHull(m.polygon).map(scr), true);
    pen.fill();
    pen.restore();
  }
  pen.save();
  pen.strokeStyle = th.polygon;
  pen.lineWidth = 1.25 * th.strokeScale;
  pen.setLineDash([6, 5]);
  pathThrough(pen, m.polygon.map(scr));
  pen.stroke();
  pen.restore();
}
