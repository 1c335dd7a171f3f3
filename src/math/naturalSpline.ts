/**
 * The loftsman's spline: the natural cubic spline through n points — C2 at every interior
 * point and Q'' = 0 at both ends, like a strip of wood that is free at its ends.
 */

import { hermiteBasis } from './hermite.js';
import { toNumbers } from './rationalMatrix.js';
import type { Matrix } from './matrix.js';
import type { Vec2 } from './vector.js';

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
 * each segment is then the Hermite curve P_i, P_{i+1}, D_i, D_{i+1}, C = M_h · G. Two points
 * give a line.
 *
 * A drag of one duck re-solves the whole strip every frame, so this is a hot path: the Thomas
 * algorithm of solveTridiagonal and the product M_h · G written out on flat arrays, with the
 * same operations in the same order (the results are identical to the readable forms).
 */
export function naturalSpline(points: readonly Vec2[]): Matrix[] {
  const n = points.length;
  if (n < 2) return [];
  const m = hermiteNumbers();
  // Forward elimination for x and y at once; sub = sup = 1, diag = 2 at the ends, 4 inside.
  const upper = new Float64Array(n);
  const dx = new Float64Array(n);
  const dy = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const next = points[Math.min(i + 1, n - 1)]!;
    const previous = points[Math.max(i - 1, 0)]!;
    const below = i > 0 ? 1 : 0;
    const pivot = (i === 0 || i === n - 1 ? 2 : 4) - below * (i > 0 ? upper[i - 1]! : 0);
    upper[i] = 1 / pivot;
    dx[i] = (3 * (next[0] - previous[0]) - below * (i > 0 ? dx[i - 1]! : 0)) / pivot;
    dy[i] = (3 * (next[1] - previous[1]) - below * (i > 0 ? dy[i - 1]! : 0)) / pivot;
  }
  for (let i = n - 2; i >= 0; i--) {
    dx[i] = dx[i]! - upper[i]! * dx[i + 1]!;
    dy[i] = dy[i]! - upper[i]! * dy[i + 1]!;
  }
  const out = new Array<Matrix>(n - 1);
  for (let i = 0; i < n - 1; i++) {
    const p = points[i]!;
    const q = points[i + 1]!;
    out[i] = hermitePiece(m, p[0], q[0], dx[i]!, dx[i + 1]!, p[1], q[1], dy[i]!, dy[i + 1]!);
  }
  return out;
}

let hermiteMemo: Float64Array | undefined;

/** M_h's 16 entries, row-major, as floats. */
function hermiteNumbers(): Float64Array {
  hermiteMemo ??= Float64Array.from(toNumbers(hermiteBasis()).flat());
  return hermiteMemo;
}

/** M_h · G for G = [P; Q; D0; D1], summed as `multiply` sums (from 0, k = 0 … 3). */
function hermitePiece(
  m: Float64Array,
  px: number,
  qx: number,
  d0x: number,
  d1x: number,
  py: number,
  qy: number,
  d0y: number,
  d1y: number,
): number[][] {
  const rows: number[][] = [];
  for (let r = 0; r < 16; r += 4) {
    const m0 = m[r]!;
    const m1 = m[r + 1]!;
    const m2 = m[r + 2]!;
    const m3 = m[r + 3]!;
    rows.push([
      0 + m0 * px + m1 * qx + m2 * d0x + m3 * d1x,
      0 + m0 * py + m1 * qy + m2 * d0y + m3 * d1y,
    ]);
  }
  return rows;
}
