/** Evaluating Q(t) = T · C from the power-basis coefficients C = M · G (rows a, b, c, d). */

import { columnCount, entry, freezeMatrix, multiply } from './matrix.js';
import type { Matrix } from './matrix.js';
import { Rational } from './rational.js';
import type { RationalMatrix } from './rational.js';
import { toNumbers } from './rationalMatrix.js';
import { basis } from './basisMatrix.js';
import type { Basis, BasisId } from './basisMatrix.js';

/** T(t) = [t^3, t^2, t, 1]. */
export function powers(t: number): readonly [number, number, number, number] {
  return [t * t * t, t * t, t, 1];
}

/**
 * M in any of the forms a caller holds it: a basis (`basis('hermite')`), its exact matrix
 * (`hermiteBasis()`) or plain numbers (`basis('hermite').matrix`). C = M · G is numbers either way.
 */
export type BasisMatrix = Basis | RationalMatrix | Matrix;

/** What x is, for a TypeError's message. */
function kindOf(x: unknown): string {
  if (x instanceof Rational) return `the Rational ${x.toString()}`;
  return typeof x === 'string' ? `the string "${x}"` : `${typeof x} ${String(x)}`;
}

/** M as numbers, whichever form it came in; a TypeError now rather than NaN in every point later. */
function numbersOf(m: BasisMatrix): Matrix {
  if (!Array.isArray(m)) {
    const matrix = (m as Partial<Basis> | null)?.matrix;
    if (Array.isArray(matrix)) return matrix;
    throw new TypeError(`M is a basis, a RationalMatrix or rows of numbers, got ${kindOf(m)}`);
  }
  const rows = m as readonly (readonly unknown[])[];
  if (rows.every((row) => Array.isArray(row) && row.every((x) => typeof x === 'number'))) {
    return rows as Matrix;
  }
  if (rows.every((row) => Array.isArray(row) && row.every((x) => x instanceof Rational))) {
    return toNumbers(rows as RationalMatrix);
  }
  const bad = rows.flat().find((x) => typeof x !== 'number' && !(x instanceof Rational));
  if (bad === undefined && rows.every(Array.isArray))
    throw new TypeError('M holds numbers or Rationals, not a mix of the two');
  throw new TypeError(`M holds numbers or Rationals, got ${kindOf(bad)}`);
}

/** G as numbers: one row per geometry element, each with the same coordinates, all finite. */
function geometryOf(g: Matrix, labels?: readonly string[]): Matrix {
  const rows = labels ? ` (${labels.join(', ')})` : '';
  if (!Array.isArray(g) || g.length !== 4) {
    const got = Array.isArray(g) ? `${g.length} rows` : kindOf(g);
    throw new RangeError(`G has 4 rows${rows}, got ${got}`);
  }
  g.forEach((row, i) => {
    if (!Array.isArray(row) || row.length === 0)
      throw new TypeError(`row ${i + 1} of G is a list of coordinates, got ${kindOf(row)}`);
    row.forEach((x, j) => {
      if (typeof x !== 'number')
        throw new TypeError(`G holds numbers: entry (${i + 1}, ${j + 1}) is ${kindOf(x)}`);
      if (!Number.isFinite(x))
        throw new RangeError(`G holds finite numbers: entry (${i + 1}, ${j + 1}) is ${x}`);
    });
  });
  columnCount(g);
  return g;
}

/**
 * C = M · G: rows a, b, c, d, one column per coordinate (any number of them). M may be a
 * basis, its exact matrix or numbers; G and C are numbers.
 */
export function coefficients(m: BasisMatrix, g: Matrix): Matrix {
  return multiply(numbersOf(m), g);
}

/** A cubic segment Q(t) = T(t) · M · G, ready to evaluate: what `curve(basis, G)` returns. */
export interface Curve {
  /** The basis, when the curve was given one (or its id). */
  readonly basis: Basis | undefined;
  /** M as numbers. */
  readonly M: Matrix;
  /** G: one row per geometry element (Hermite P1; P4; R1; R4), one column per coordinate. */
  readonly G: Matrix;
  /** C = M · G: rows a, b, c, d of Q(t) = a t³ + b t² + c t + d. */
  readonly C: Matrix;
  /** Q(t): the point at t (0 ≤ t ≤ 1 is the segment). */
  point(t: number): number[];
  /** Q'(t) = T'(t) · C. */
  velocity(t: number): number[];
  /** Q''(t) = T''(t) · C. */
  acceleration(t: number): number[];
}

/**
 * The curve Q(t) = T · M · G of a basis (`basis('hermite')`, or its id 'hermite', or any 4×4 M,
 * exact or numbers) and a geometry G of numbers, checked once here with messages that say what
 * is wrong: `curve(basis('hermite'), [[0, 0], [4, 0], [3, 6], [3, -6]]).point(0.5)`.
 */
export function curve(m: BasisMatrix | BasisId, g: Matrix): Curve {
  const given = typeof m === 'string' ? basis(m) : Array.isArray(m) ? undefined : (m as Basis);
  const M = freezeMatrix(numbersOf(given ?? (m as BasisMatrix)));
  if (M.length !== 4 || columnCount(M) !== 4)
    throw new RangeError(`M of a cubic is 4×4, got ${M.length}×${columnCount(M)}`);
  const G = freezeMatrix(geometryOf(g, given?.labels));
  const C = freezeMatrix(multiply(M, G));
  const at =
    (f: (c: Matrix, t: number) => number[]) =>
    (t: number): number[] => {
      if (typeof t !== 'number') throw new TypeError(`t is a number, got ${kindOf(t)}`);
      return f(C, t);
    };
  return Object.freeze({
    basis: given,
    M,
    G,
    C,
    point: at(evaluate),
    velocity: at(velocity),
    acceleration: at(acceleration),
  });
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

/** Q'''(t) = T'''(t) · C = [6 0 0 0] · C = 6a: the same at every t (torsion needs it). */
export function thirdDerivative(c: Matrix): number[] {
  const [a] = rowsOf(c);
  return a.map((x) => 6 * x);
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
