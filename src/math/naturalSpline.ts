/**
 * The loftsman's spline: the natural cubic spline through n points — C2 at every interior
 * point and Q'' = 0 at both ends, like a strip of wood that is free at its ends.
 */

import { hermiteBasis } from './hermite';
import { toNumbers } from './rationalMatrix';
import { coefficients } from './curve';
import type { Matrix } from './matrix';
import type { Vec2 } from './vector';

/**
 * x with A·x = rhs for tridiagonal A, by the Thomas algorithm. Row i reads
 * sub[i]·x[i-1] + diag[i]·x[i] + sup[i]·x[i+1] = rhs[i]; all arrays have length n
 * (sub[0] and sup[n-1] are ignored). RangeError on a zero pivot rather than NaN.
 */
export function solveTridiagonal(
  sub: readonly number[],
  diag: readonly number[],
  sup: readonly number[],
  rhs: readonly number[],
): number[] {
  const n = diag.length;
  if (sub.length !== n || sup.length !== n || rhs.length !== n) {
    throw new RangeError('sub, diag, sup and rhs must have the same length');
  }
  const upper = new Array<number>(n).fill(0); // sup after elimination, divided by the pivot
  const x = new Array<number>(n).fill(0); // first the eliminated rhs, then the solution
  for (let i = 0; i < n; i++) {
    const below = i > 0 ? (sub[i] ?? 0) : 0;
    const pivot = (diag[i] ?? 0) - below * (upper[i - 1] ?? 0);
    if (pivot === 0) throw new RangeError(`zero pivot in row ${i}: the system needs pivoting`);
    upper[i] = (sup[i] ?? 0) / pivot;
    x[i] = ((rhs[i] ?? 0) - below * (x[i - 1] ?? 0)) / pivot;
  }
  for (let i = n - 2; i >= 0; i--) x[i] = (x[i] ?? 0) - (upper[i] ?? 0) * (x[i + 1] ?? 0);
  return x;
}

/**
 * One power-basis C (4×2, rows a, b, c, d) per segment P_i → P_{i+1}, each with t ∈ [0, 1].
 * The tangents D_i solve D_{i-1} + 4D_i + D_{i+1} = 3(P_{i+1} - P_{i-1}) (C2 inside) with
 * 2D_0 + D_1 = 3(P_1 - P_0) and D_{n-2} + 2D_{n-1} = 3(P_{n-1} - P_{n-2}) (Q'' = 0 at the ends);
 * each segment is then the Hermite curve P_i, P_{i+1}, D_i, D_{i+1}. Two points give a line.
 */
export function naturalSpline(points: readonly Vec2[]): Matrix[] {
  const n = points.length;
  if (n < 2) return [];
  const m = toNumbers(hermiteBasis());
  const sub = points.map(() => 1);
  const sup = points.map(() => 1);
  const diag = points.map((_, i) => (i === 0 || i === n - 1 ? 2 : 4));
  const tangentsOf = (axis: 0 | 1) =>
    solveTridiagonal(
      sub,
      diag,
      sup,
      points.map((_, i) => {
        const next = points[Math.min(i + 1, n - 1)] ?? [0, 0];
        const previous = points[Math.max(i - 1, 0)] ?? [0, 0];
        return 3 * (next[axis] - previous[axis]);
      }),
    );
  const dx = tangentsOf(0);
  const dy = tangentsOf(1);
  return points.slice(0, n - 1).map((p, i) => {
    const q = points[i + 1] ?? p;
    return coefficients(m, [
      [p[0], p[1]],
      [q[0], q[1]],
      [dx[i] ?? 0, dy[i] ?? 0],
      [dx[i + 1] ?? 0, dy[i + 1] ?? 0],
    ]);
  });
}
