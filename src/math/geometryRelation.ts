/**
 * Relations between geometry vectors, as the lecture writes R1 = 3(P2 - P1): each Hermite row
 * is an exact combination Σ c_k·G_k of another basis's rows, and stacking four such
 * relations gives the conversion matrix (G_h = M_hb · G_b).
 */

import { Rational } from './rational.js';
import type { RationalMatrix } from './rational.js';

/** The coefficients c_1..c_4 of one relation Σ c_k·G_k. */
export type GeometryRelation = readonly Rational[];

function unit(k: number): GeometryRelation {
  return [0, 1, 2, 3].map((j) => (j === k ? Rational.ONE : Rational.ZERO));
}

/** The four rows G_1..G_4 themselves, to be combined: `const [p1, p2, p3, p4] = geometryRows()`. */
export function geometryRows(): readonly [
  GeometryRelation,
  GeometryRelation,
  GeometryRelation,
  GeometryRelation,
] {
  return [unit(0), unit(1), unit(2), unit(3)];
}

/** x + y + … */
export function plus(...terms: readonly GeometryRelation[]): GeometryRelation {
  return [0, 1, 2, 3].map((k) =>
    terms.reduce((sum, term) => sum.add(term[k] ?? Rational.ZERO), Rational.ZERO),
  );
}

/** x - y. */
export function minus(x: GeometryRelation, y: GeometryRelation): GeometryRelation {
  return plus(x, times(-1, y));
}

/** s·x, with s an integer or a Rational (e.g. 1/6). */
export function times(s: number | Rational, x: GeometryRelation): GeometryRelation {
  const factor = s instanceof Rational ? s : Rational.of(s);
  return x.map((c) => c.mul(factor));
}

/** The matrix whose rows are the four relations, in the target geometry's order. */
export function relationMatrix(
  relations: readonly [GeometryRelation, GeometryRelation, GeometryRelation, GeometryRelation],
): RationalMatrix {
  return relations.map((relation) => [...relation]);
}
