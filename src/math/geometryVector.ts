/** The geometry vector G as four 2D rows, and as the 4×2 matrix the products need. */

import type { Vec2 } from './vector.js';
import { entry } from './matrix.js';
import type { Matrix } from './matrix.js';

/** The rows of G in the basis's order (Hermite P1; P4; R1; R4, Bezier P1; P2; P3; P4). */
export type GeometryVector = readonly [Vec2, Vec2, Vec2, Vec2];

/** G as a 4×2 matrix, columns x and y (fresh arrays). */
export function geometryMatrix(g: GeometryVector): Matrix {
  return g.map((row) => [row[0], row[1]]);
}

/** The x, y columns of a 4-row matrix as a geometry vector (RangeError for any other shape). */
export function geometryFromMatrix(m: Matrix): GeometryVector {
  if (m.length !== 4) throw new RangeError(`a geometry vector has 4 rows, got ${m.length}`);
  const row = (i: number): Vec2 => [entry(m, i, 0), entry(m, i, 1)];
  return [row(0), row(1), row(2), row(3)];
}
