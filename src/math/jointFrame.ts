/**
 * A joint seen at its own scale. Where segment a ends and segment b begins, every gap is
 * judged against the size of the two segments themselves, never against where they sit: the
 * geometry is centred on the centroid of both segments' Bezier control points and divided by
 * their largest distance from it. Translating, rotating or uniformly scaling a chain leaves
 * every normalised joint value as it was (up to rounding), so verdicts taken from them do not
 * depend on where the curve is drawn or how large.
 */
import { basis } from './basisMatrix.js';
import type { BasisId } from './basisMatrix.js';
import {
  blendingDerivativeValues,
  blendingSecondDerivativeValues,
  blendingValues,
} from './blendingFunctions.js';
import { convertGeometryFast } from './changeOfBasis.js';
import type { GeometryVector } from './geometryVector.js';
import { Rational } from './rational.js';
import { invertExact, multiplyExact, toNumbers } from './rationalMatrix.js';
import type { Vec2 } from './vector.js';
import { vec2 } from './vector.js';

/** One segment of a piecewise curve, in its own basis. */
export interface Segment {
  readonly basis: BasisId;
  readonly geometry: GeometryVector;
}

export interface JointFrame {
  /** The centroid of both segments' Bezier control points (world units). */
  readonly centre: Vec2;
  /**
   * Their largest distance from it (world units): the length every gap at the joint is
   * measured against. 1 when both segments are one and the same point.
   */
  readonly size: number;
  /**
   * The relative rounding already in the normalised geometry: a coordinate x carries about
   * ε·|x| of rounding, which is ε·|x|/size after the division. Only the sign of a curvature
   * needs it (continuityAt); no tolerance grows with it.
   */
  readonly rounding: number;
}

/** Q, Q', Q'' of one side of a joint, in the joint's frame, with each one's noise gain. */
export interface ScaledSide {
  /** Q^(k)(t) for k = 0, 1, 2, centred and divided by the frame's size. */
  readonly values: readonly [Vec2, Vec2, Vec2];
  /**
   * Σ_r |B_r^(k)(t)|: how much the basis amplifies a relative error in the geometry into
   * Q^(k)(t). A tolerance for the k-th derivative is this many times the one for a point.
   */
  readonly gain: readonly [number, number, number];
}

const translationMemo = new Map<BasisId, readonly number[]>();

/**
 * The geometry rows that move with the curve when it is translated: u = M^-1·[0 0 0 1]^T,
 * since translating Q by v adds v to the row d of C = M·G. 1 for points, 0 for tangents
 * (Hermite [1, 1, 0, 0]; Bezier, Catmull-Rom and B-spline [1, 1, 1, 1]).
 */
export function translationPattern(id: BasisId): readonly number[] {
  let u = translationMemo.get(id);
  if (u === undefined) {
    const inverse = invertExact(basis(id).exact);
    if (inverse.kind !== 'inverse') throw new Error(`the ${id} basis matrix must be invertible`);
    const d = [[Rational.ZERO], [Rational.ZERO], [Rational.ZERO], [Rational.ONE]];
    u = Object.freeze(toNumbers(multiplyExact(inverse.inverse, d)).map((row) => row[0] ?? 0));
    translationMemo.set(id, u);
  }
  return u;
}

/** The frame of the joint where a ends and b begins. */
export function jointFrame(a: Segment, b: Segment): JointFrame {
  const points = [
    ...convertGeometryFast(a.basis, 'bezier', a.geometry),
    ...convertGeometryFast(b.basis, 'bezier', b.geometry),
  ];
  let [cx, cy] = [0, 0];
  for (const p of points) {
    cx += p[0] / points.length;
    cy += p[1] / points.length;
  }
  let size = 0;
  for (const p of points) size = Math.max(size, Math.hypot(p[0] - cx, p[1] - cy));
  let largest = 0;
  for (const row of [...a.geometry, ...b.geometry]) {
    largest = Math.max(largest, Math.abs(row[0]), Math.abs(row[1]));
  }
  const frameSize = size > 0 && Number.isFinite(size) ? size : 1;
  return {
    centre: vec2(cx, cy),
    size: frameSize,
    rounding: Number.EPSILON * (1 + largest / frameSize),
  };
}

/** Σ w_r·Ĝ_r and Σ |w_r| for the segment's normalised rows Ĝ. */
function weightedSum(weights: readonly number[], rows: readonly Vec2[]): [Vec2, number] {
  let [x, y, gain] = [0, 0, 0];
  rows.forEach((row, r) => {
    const w = weights[r] ?? 0;
    x += w * row[0];
    y += w * row[1];
    gain += Math.abs(w);
  });
  return [vec2(x, y), gain];
}

/** The segment's rows in the frame: points centred, then everything divided by the size. */
export function normalisedRows(segment: Segment, frame: JointFrame): Vec2[] {
  const u = translationPattern(segment.basis);
  const k = 1 / frame.size;
  return segment.geometry.map((row, r) => {
    const shift = u[r] ?? 0;
    return vec2((row[0] - shift * frame.centre[0]) * k, (row[1] - shift * frame.centre[1]) * k);
  });
}

/** Q(t), Q'(t), Q''(t) of a segment in the joint's frame. */
export function scaledSide(segment: Segment, t: number, frame: JointFrame): ScaledSide {
  const m = basis(segment.basis).matrix;
  const rows = normalisedRows(segment, frame);
  const [q, g0] = weightedSum(blendingValues(m, t), rows);
  const [v, g1] = weightedSum(blendingDerivativeValues(m, t), rows);
  const [acc, g2] = weightedSum(blendingSecondDerivativeValues(m, t), rows);
  return { values: [q, v, acc], gain: [g0, g1, g2] };
}
