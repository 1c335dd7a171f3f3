/**
 * The geometry vector G as four rows, and as the matrix the products need: 4×2 in the plane
 * (columns x, y), 4×3 in space (columns x, y, z, as the lecture writes Q(t) = [x(t) y(t) z(t)]).
 * The plane's functions keep their names and their 2-column results; the space ones carry a 3.
 */

import type { Vec2 } from './vector.js';
import type { Vec3 } from './vector3.js';
import { entry } from './matrix.js';
import type { Matrix } from './matrix.js';

/** The rows of G in the basis's order (Hermite P1; P4; R1; R4, Bezier P1; P2; P3; P4). */
export type GeometryVector = readonly [Vec2, Vec2, Vec2, Vec2];

/** The same rows in space: x, y, z each. */
export type GeometryVector3 = readonly [Vec3, Vec3, Vec3, Vec3];

/** G as a 4×2 matrix, columns x and y (fresh arrays). */
export function geometryMatrix(g: GeometryVector): Matrix {
  return g.map((row) => [row[0], row[1]]);
}

/** G as a 4×3 matrix, columns x, y and z (fresh arrays). */
export function geometryMatrix3(g: GeometryVector3): Matrix {
  return g.map((row) => [row[0], row[1], row[2]]);
}

function checkRows(m: Matrix): void {
  if (m.length !== 4) throw new RangeError(`a geometry vector has 4 rows, got ${m.length}`);
}

/** The x, y columns of a 4-row matrix as a geometry vector (RangeError for any other shape). */
export function geometryFromMatrix(m: Matrix): GeometryVector {
  checkRows(m);
  const row = (i: number): Vec2 => [entry(m, i, 0), entry(m, i, 1)];
  return [row(0), row(1), row(2), row(3)];
}

/** The x, y, z columns of a 4-row matrix as a space geometry vector (RangeError otherwise). */
export function geometryFromMatrix3(m: Matrix): GeometryVector3 {
  checkRows(m);
  const row = (i: number): Vec3 => [entry(m, i, 0), entry(m, i, 1), entry(m, i, 2)];
  return [row(0), row(1), row(2), row(3)];
}

/** A plane geometry vector lifted into space: the same rows with z = 0 for every row. */
export function liftGeometry(g: GeometryVector): GeometryVector3 {
  const row = (r: Vec2): Vec3 => [r[0], r[1], 0];
  return [row(g[0]), row(g[1]), row(g[2]), row(g[3])];
}

/** A space geometry vector seen from above: the x, y of every row, z dropped (the top view). */
export function dropZ(g: GeometryVector3): GeometryVector {
  const row = (r: Vec3): Vec2 => [r[0], r[1]];
  return [row(g[0]), row(g[1]), row(g[2]), row(g[3])];
}

/** Whether g's rows have three coordinates (a space curve) rather than two. */
export function isSpaceGeometry(g: GeometryVector | GeometryVector3): g is GeometryVector3 {
  return g.every((row) => row.length === 3);
}
