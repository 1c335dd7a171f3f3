/**
 * Q(t) = B(t) · G read as a weighted sum, Σ_j B_j(t) G_j: the four weighted rows
 * and their running sums, so a view can build the point tip to tail from the origin.
 */

import { blendingValues } from './blendingFunctions.js';
import type { Matrix } from './matrix.js';
import type { GeometryVector } from './geometryVector.js';
import type { Vec2 } from './vector.js';

export interface WeightedSum {
  /** B_j(t), one per row of G. */
  readonly weights: readonly [number, number, number, number];
  /** B_j(t) · G_j: each row scaled by its weight (a point row and a tangent row alike). */
  readonly terms: readonly [Vec2, Vec2, Vec2, Vec2];
  /** partial[k] = Σ_{j<k} terms[j]: partial[0] is the origin, partial[4] is Q(t). */
  readonly partial: readonly [Vec2, Vec2, Vec2, Vec2, Vec2];
}

/** The weighted sum of G's rows with the weights B(t) = T(t) · M. */
export function weightedSum(m: Matrix, g: GeometryVector, t: number): WeightedSum {
  const w = blendingValues(m, t);
  const weight = (j: number): number => w[j] ?? 0;
  const term = (j: 0 | 1 | 2 | 3): Vec2 => [weight(j) * g[j][0], weight(j) * g[j][1]];
  const terms = [term(0), term(1), term(2), term(3)] as const;
  const partial: Vec2[] = [[0, 0]];
  for (const [x, y] of terms) {
    const [px, py] = partial[partial.length - 1]!;
    partial.push([px + x, py + y]);
  }
  return {
    weights: [weight(0), weight(1), weight(2), weight(3)],
    terms,
    partial: partial as unknown as WeightedSum['partial'],
  };
}
