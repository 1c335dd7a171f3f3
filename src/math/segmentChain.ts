/**
 * A chain of joined segments Q_1, Q_2, …, Q_n (segment k ends where Q_{k+1} begins), and how a
 * continuity level is carried along it when one segment is reshaped: the joints on its right
 * are enforced forwards (enforceContinuity moves the next segment's rows nearest the joint),
 * those on its left backwards (the previous segment's rows nearest its end move), so the
 * reshaped segment itself is never touched.
 */

import type { BasisId } from './basisMatrix.js';
import type { ContinuityLevel } from './continuity.js';
import { enforceContinuity, enforcedRows } from './continuityEnforcement.js';
import type { Segment } from './jointFrame.js';
import type { GeometryVector } from './geometryVector.js';
import type { Vec2 } from './vector.js';

/** Row r of a reversed segment comes from row REVERSED_ROW[basis][r] of the original. */
const REVERSED_ROW: Readonly<Record<BasisId, readonly number[]>> = {
  hermite: [1, 0, 3, 2], // [P4, P1, -R4, -R1]
  bezier: [3, 2, 1, 0],
  'catmull-rom': [3, 2, 1, 0],
  bspline: [3, 2, 1, 0],
};

/** The row of the reversed geometry that holds original row r (the map is its own inverse). */
export function reversedRow(basisId: BasisId, row: number): number {
  return REVERSED_ROW[basisId][row] ?? row;
}

/**
 * The same curve traced backwards, Q_rev(t) = Q(1 - t), in the same basis: Hermite swaps the
 * endpoints and negates and swaps the tangents; Bezier, Catmull-Rom and the uniform B-spline
 * are symmetric, so their control points are simply read in reverse order.
 */
export function reverseSegment(segment: Segment): Segment {
  const g = segment.geometry;
  const negate = segment.basis === 'hermite';
  const row = (r: number): Vec2 => {
    const p = g[REVERSED_ROW[segment.basis][r] as 0];
    // Tangent rows (2, 3) of a Hermite segment point the other way once t runs backwards.
    return negate && r >= 2 ? [-p[0] || 0, -p[1] || 0] : [p[0], p[1]];
  };
  const geometry: GeometryVector = [row(0), row(1), row(2), row(3)];
  return { basis: segment.basis, geometry };
}

/**
 * a (same basis as b) with the fewest rows moved, nearest its end first, so that `level` holds
 * where a ends and b begins; b is the reference and stays. Q_a(1) = Q_b(0), Q_a'(1) = Q_b'(0)
 * and Q_a''(1) = Q_b''(0) read backwards are the same conditions on the reversed segments,
 * with b's reverse ending where a's reverse begins.
 */
export function enforceContinuityBackward(level: ContinuityLevel, a: Segment, b: Segment): Segment {
  const reversed = reverseSegment(a);
  const enforced = enforceContinuity(level, reverseSegment(b), reversed);
  // Unmoved, it is a itself, as enforceContinuity hands back an unmoved segment.
  return enforced === reversed ? a : reverseSegment(enforced);
}

/** The rows of a (0-based, basis order) that enforceContinuityBackward moves for `level`. */
export function enforcedEndRows(level: ContinuityLevel, basisId: BasisId): readonly number[] {
  return enforcedRows(level, basisId).map((r) => reversedRow(basisId, r));
}

/**
 * Enforcement hands back the very segment it was given when the joint holds already, and a
 * moved one only when something had to move: identity says whether a neighbour changed.
 */
const sameGeometry = (a: GeometryVector, b: GeometryVector): boolean => a === b;

export interface ChainOptions {
  /**
   * True when `level` held at every joint before segments first..last were reshaped: a
   * neighbour that comes out unchanged then ends the walk, because every joint beyond it
   * still holds. False (a new level, geometry from outside) walks to both ends.
   */
  readonly heldBefore: boolean;
}

/**
 * The chain after segments first..last (0-based, inclusive; their own joints already hold)
 * were reshaped: every joint to the right of `last` is enforced forwards and every joint to
 * the left of `first` backwards, so `level` holds everywhere and first..last are untouched.
 * Segments that do not move keep their identity (views cache by it). Linear in the length
 * of the chain; with `heldBefore`, only as long as the change keeps spreading.
 */
export function enforceAlongChain(
  level: ContinuityLevel,
  basisId: BasisId,
  chain: readonly GeometryVector[],
  first: number,
  last: number,
  options: ChainOptions,
): GeometryVector[] {
  const out = chain.slice();
  const segment = (geometry: GeometryVector): Segment => ({ basis: basisId, geometry });
  for (let j = Math.max(0, last); j < out.length - 1; j++) {
    const before = out[j + 1]!;
    const after = enforceContinuity(level, segment(out[j]!), segment(before)).geometry;
    if (sameGeometry(after, before)) {
      if (options.heldBefore) break;
      continue;
    }
    out[j + 1] = after;
  }
  for (let j = Math.min(out.length - 1, first); j > 0; j--) {
    const before = out[j - 1]!;
    const after = enforceContinuityBackward(level, segment(before), segment(out[j]!)).geometry;
    if (sameGeometry(after, before)) {
      if (options.heldBefore) break;
      continue;
    }
    out[j - 1] = after;
  }
  return out;
}
