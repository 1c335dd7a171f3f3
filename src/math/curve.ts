/** Evaluating Q(t) = T · C from the power-basis coefficients C = M · G (rows a, b, c, d). */

import { columnCount, entry, multiply } from './matrix.js';
import type { Matrix } from './matrix.js';

/** T(t) = [t^3, t^2, t, 1]. */
export function powers(t: number): readonly [number, number, number, number] {
  return [t * t * t, t * t, t, 1];
}

/** C = M · G: rows a, b, c, d, one column per coordinate (any number of them). */
export function coefficients(m: Matrix, g: Matrix): Matrix {
  return multiply(m, g);
}

/** The columns of C, checking it has the four rows a, b, c, d. */
function columnsOf(c: Matrix): number {
  if (c.length !== 4) throw new RangeError(`C has the 4 rows a, b, c, d, got ${c.length}`);
  return columnCount(c);
}

/** Q(t) = T(t) · C = ((a t + b) t + c) t + d, per column. */
export function evaluate(c: Matrix, t: number): number[] {
  const [a, b, cc, d] = rowsOf(c);
  const out = new Array<number>(a.length);
  // Horner, column by column; rows were checked once by rowsOf, not per entry.
  for (let j = 0; j < a.length; j++) out[j] = ((a[j]! * t + b[j]!) * t + cc[j]!) * t + d[j]!;
  return out;
}

/** Q'(t) = T'(t) · C = [3t^2 2t 1 0] · C = (3a t + 2b) t + c. */
export function velocity(c: Matrix, t: number): number[] {
  const [a, b, cc] = rowsOf(c);
  const out = new Array<number>(a.length);
  for (let j = 0; j < a.length; j++) out[j] = (3 * a[j]! * t + 2 * b[j]!) * t + cc[j]!;
  return out;
}

/** Q''(t) = T''(t) · C = [6t 2 0 0] · C = 6a t + 2b. */
export function acceleration(c: Matrix, t: number): number[] {
  const [a, b] = rowsOf(c);
  const out = new Array<number>(a.length);
  for (let j = 0; j < a.length; j++) out[j] = 6 * a[j]! * t + 2 * b[j]!;
  return out;
}

/** The four rows a, b, c, d of C, each of the same length (a ragged C is a bug: RangeError). */
function rowsOf(
  c: Matrix,
): readonly [readonly number[], readonly number[], readonly number[], readonly number[]] {
  const [a, b, cc, d] = c;
  if (c.length !== 4 || !a || !b || !cc || !d)
    throw new RangeError('C needs the four rows a, b, c, d');
  const n = a.length;
  if (b.length !== n || cc.length !== n || d.length !== n)
    throw new RangeError('matrix rows have different lengths');
  return [a, b, cc, d];
}

/**
 * Fills out with x0, y0, x1, y1, … : n = out.length / 2 samples of a 2D curve at t = i / (n - 1)
 * (one sample: t = 0). The drawing hot path: C is read into locals once, nothing is allocated.
 */
export function sampleCurve(c: Matrix, out: Float64Array): Float64Array {
  if (columnsOf(c) < 2)
    throw new RangeError('sampleCurve draws 2D curves: C needs x and y columns');
  if (out.length % 2 !== 0) throw new RangeError('out holds x, y pairs: its length must be even');
  const ax = entry(c, 0, 0);
  const ay = entry(c, 0, 1);
  const bx = entry(c, 1, 0);
  const by = entry(c, 1, 1);
  const cx = entry(c, 2, 0);
  const cy = entry(c, 2, 1);
  const dx = entry(c, 3, 0);
  const dy = entry(c, 3, 1);
  const n = out.length / 2;
  const last = Math.max(1, n - 1);
  for (let i = 0; i < n; i++) {
    const t = i / last;
    out[2 * i] = ((ax * t + bx) * t + cx) * t + dx;
    out[2 * i + 1] = ((ay * t + by) * t + cy) * t + dy;
  }
  return out;
}

/**
 * C packed for the hot path: a Float64Array of 4 · k numbers, row-major like C itself
 * (a0 … a(k-1), b0 …, c0 …, d0 …) for k coordinates. Pack once per change of C, then
 * evaluate as often as you like without touching the nested arrays again.
 */
export type PackedCoefficients = Float64Array;

/** C (rows a, b, c, d) packed into out (or a new array of the right length). */
export function packCoefficients(c: Matrix, out?: Float64Array): PackedCoefficients {
  const k = columnsOf(c);
  const packed = out ?? new Float64Array(4 * k);
  if (packed.length !== 4 * k)
    throw new RangeError(`packed C of ${k} coordinates has length ${4 * k}, got ${packed.length}`);
  for (let i = 0; i < 4; i++) for (let j = 0; j < k; j++) packed[i * k + j] = entry(c, i, j);
  return packed;
}

/**
 * Q(t) written into out[offset …] (one number per coordinate), by Horner on packed C; returns
 * out. The single-point hot path: no allocation, no checks beyond what the loop needs (a 2D
 * curve, the common case, is unrolled).
 */
export function evaluateInto<T extends { [i: number]: number }>(
  out: T,
  offset: number,
  coeffs: PackedCoefficients,
  t: number,
): T {
  const k = coeffs.length >> 2;
  if (k === 2) {
    out[offset] = ((coeffs[0]! * t + coeffs[2]!) * t + coeffs[4]!) * t + coeffs[6]!;
    out[offset + 1] = ((coeffs[1]! * t + coeffs[3]!) * t + coeffs[5]!) * t + coeffs[7]!;
    return out;
  }
  for (let j = 0; j < k; j++) {
    out[offset + j] =
      ((coeffs[j]! * t + coeffs[k + j]!) * t + coeffs[2 * k + j]!) * t + coeffs[3 * k + j]!;
  }
  return out;
}
