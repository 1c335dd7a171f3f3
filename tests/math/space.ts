/** Shared generators for the space-curve specs: rotations, rigid motions, planar cubics, a helix. */

import fc from 'fast-check';
import { defineCurve3 } from '../../src/math';
import type { GeometryVector, GeometryVector3, ParametricCurve3, Vec3 } from '../../src/math';
import { coordinate } from './support';

/** A rotation of space as a row-major 3×3 matrix (orthonormal, determinant +1). */
export type Rotation = readonly [Vec3, Vec3, Vec3];

/** Uniformly spread rotations: a unit quaternion from four coordinates away from zero. */
export const rotation: fc.Arbitrary<Rotation> = fc
  .tuple(...[0, 1, 2, 3].map(() => fc.double({ min: -1, max: 1, noNaN: true })))
  .filter((q) => Math.hypot(...q) > 0.1)
  .map((q) => {
    const n = Math.hypot(...q);
    const [w, x, y, z] = q.map((v) => v / n) as [number, number, number, number];
    return [
      [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
      [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
      [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ];
  });

export const translation: fc.Arbitrary<Vec3> = fc.tuple(coordinate, coordinate, coordinate);

/** R·v. */
export function rotate(r: Rotation, v: Vec3): Vec3 {
  const row = (i: 0 | 1 | 2) => r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2];
  return [row(0), row(1), row(2)];
}

/** Bezier geometry moved rigidly: every control point rotated, then translated. */
export function moveBezier(g: GeometryVector3, r: Rotation, shift: Vec3): GeometryVector3 {
  const move = (p: Vec3): Vec3 => {
    const q = rotate(r, p);
    return [q[0] + shift[0], q[1] + shift[1], q[2] + shift[2]];
  };
  return [move(g[0]), move(g[1]), move(g[2]), move(g[3])];
}

/** A plane Bezier G on z = 0. */
export function onGround(g: GeometryVector): GeometryVector3 {
  return [
    [g[0][0], g[0][1], 0],
    [g[1][0], g[1][1], 0],
    [g[2][0], g[2][1], 0],
    [g[3][0], g[3][1], 0],
  ];
}

/**
 * The helix (r cos t, r sin t, h t), given exactly by its derivatives: curvature r/(r² + h²),
 * torsion h/(r² + h²) (right-handed for h > 0).
 */
export function helix(r: number, h: number, start = -20, end = 20): ParametricCurve3 {
  return defineCurve3({
    start,
    end,
    scale: Math.max(Math.hypot(r, h), r),
    jet: (t) => {
      const [c, s] = [Math.cos(t), Math.sin(t)];
      return {
        point: [r * c, r * s, h * t],
        velocity: [-r * s, r * c, h],
        acceleration: [-r * c, -r * s, 0],
        jerk: [r * s, -r * c, 0],
      };
    },
  });
}
