/**
 * Arc length s(t) = ∫ |Q'(u)| du from the start of a curve, and the arc-length
 * reparametrisation: a table of s at evenly spaced t, and t(s) by inverting it.
 *
 * ## Tolerance
 *
 * `arcLength` integrates the speed by adaptive Gauss–Legendre quadrature: 5 points on each
 * piece, and a piece is accepted when its value and the sum over its two halves agree within
 * its share of `tolerance × length` (the halves' sum is kept, which is far more accurate than
 * the check). ARC_LENGTH_TOLERANCE = 10⁻¹⁰ relative to the length: a curve 10⁴ px long on a
 * screen is then right to a millionth of a pixel. The speed of a cubic, the root of a quartic,
 * is smooth except where it touches 0 (a cusp, or a segment turning back on itself: |Q'| has a
 * kink there) or nearly does (a sharp turn); such a kink can fool the halves check, so the
 * integral is first cut at the curve's `breaks` (a cubic's minima and maxima of |Q'|), and on
 * each side the kink is an end, where the refinement converges. At most 4000 halvings per
 * integral (a cusp needs about two per halving of the piece; no cubic comes near).
 *
 * ## The reparametrisation
 *
 * `arcLengthTable` samples s(t) at `intervals` + 1 evenly spaced t (each interval integrated to
 * the tolerance), so s(t) and t(s) need one short integral each:
 * - `lengthAt(table, t)` is the table's s at the interval's start plus the integral from there;
 * - `parameterAt(table, s)` finds the interval by binary search, then t in it by bisection on
 *   that s(t), each step integrating from the bracket's lower end. Bisection decides by
 *   comparisons alone, so t(s) is monotone (s₁ < s₂ gives t(s₁) ≤ t(s₂)) even where rounding
 *   is not, and exact at the ends: t(0) = start, t(length) = end (start for a curve of length
 *   0), and t(s(t_k)) = t_k at every sample where the speed is not zero.
 * Queries outside [0, length] are clamped to the ends (and NaN reads as 0). A query costs about
 * 50 bisection steps of one 5-point rule each: measured 13–24 µs once warm (the default
 * flight path, a loaded 2-core machine), 0.2–0.6 ms to build that path's four tables.
 */

import type { CurveDomain } from './parametricCurve.js';

/** Relative tolerance of every arc length: |error| ≤ ARC_LENGTH_TOLERANCE × length. */
export const ARC_LENGTH_TOLERANCE = 1e-10;

/** Intervals of an arc-length table unless asked otherwise. */
export const ARC_LENGTH_TABLE_INTERVALS = 32;

const NODES = [0, -0.5384693101056831, 0.5384693101056831, -0.906179845938664, 0.906179845938664];
const WEIGHTS = [
  0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
  0.2369268850561891,
];

/** 5-point Gauss–Legendre: exact for polynomials of degree 9. */
function gauss(f: (t: number) => number, a: number, b: number): number {
  const mid = (a + b) / 2;
  const half = (b - a) / 2;
  let sum = 0;
  for (let i = 0; i < 5; i++) sum += WEIGHTS[i]! * f(mid + half * NODES[i]!);
  return sum * half;
}

/** How many halvings one integral may spend in all: a cusp needs about 2 per level. */
const BUDGET = 4000;

/**
 * The piece [a, b] with its 5-point value `whole`, refined until its halves agree with it
 * within `target` (or with each other to the rounding), within the shared budget.
 */
function refine(
  f: (t: number) => number,
  a: number,
  b: number,
  whole: number,
  target: number,
  budget: { left: number },
): number {
  const mid = (a + b) / 2;
  const left = gauss(f, a, mid);
  const right = gauss(f, mid, b);
  const halves = left + right;
  const gap = Math.abs(halves - whole);
  budget.left -= 1;
  // Done when within the target, at the rounding of the sum itself (a difference that no
  // split can reduce), when the budget is spent, or when the piece cannot be halved further.
  const rounding = 64 * Number.EPSILON * halves + Number.MIN_VALUE * 1024;
  if (gap <= target || gap <= rounding || budget.left <= 0) return halves;
  if (mid <= a || mid >= b) return halves;
  return refine(f, a, mid, left, target / 2, budget) + refine(f, mid, b, right, target / 2, budget);
}

/**
 * ∫_a^b |Q'| (a ≤ b) within tolerance × the integral: the curve's breaks inside (a, b) cut it
 * first, each part is cut into `pieces`, each piece refined as it needs. Also says whether
 * anything beyond one 5-point rule per piece was needed (false: the interval is smooth).
 */
function integrateCounting(
  curve: CurveDomain,
  a: number,
  b: number,
  tolerance: number,
  pieces: number,
): [value: number, refined: boolean] {
  const f = (t: number) => curve.speed(t);
  if (pieces === 1 && !breakInside(curve, a, b)) return integrateSmooth(f, a, b, tolerance);
  const cuts = [a, ...(curve.breaks ?? []).filter((t) => t > a && t < b), b];
  const edges = [a];
  for (let j = 1; j < cuts.length; j++) {
    const [lo, hi] = [cuts[j - 1]!, cuts[j]!];
    for (let i = 1; i <= pieces; i++) edges.push(i === pieces ? hi : lo + ((hi - lo) * i) / pieces);
  }
  const count = edges.length - 1;
  const coarse = edges.slice(1).map((e, i) => gauss(f, edges[i]!, e));
  const total = coarse.reduce((x, y) => x + y, 0);
  const target = (Math.max(tolerance, Number.EPSILON) * total) / count;
  if (!(target > 0) || !Number.isFinite(total)) return [total, cuts.length > 2];
  const budget = { left: BUDGET };
  const value = coarse.reduce(
    (sum, g, i) => sum + refine(f, edges[i]!, edges[i + 1]!, g, target, budget),
    0,
  );
  return [value, cuts.length > 2 || budget.left < BUDGET - count];
}

/** Whether one of the curve's breaks lies inside (a, b). */
function breakInside(curve: CurveDomain, a: number, b: number): boolean {
  const breaks = curve.breaks ?? [];
  for (let i = 0; i < breaks.length; i++) if (breaks[i]! > a && breaks[i]! < b) return true;
  return false;
}

/**
 * integrateCounting of one piece with no break inside, without its lists: the same sums in the
 * same order (a table of a path being dragged integrates 32 such pieces a segment every frame).
 */
function integrateSmooth(
  f: (t: number) => number,
  a: number,
  b: number,
  tolerance: number,
): [value: number, refined: boolean] {
  const whole = gauss(f, a, b);
  // As the list's reduce from 0 adds it.
  const total = 0 + whole;
  const target = Math.max(tolerance, Number.EPSILON) * total;
  if (!(target > 0) || !Number.isFinite(total)) return [total, false];
  const budget = { left: BUDGET };
  const value = 0 + refine(f, a, b, whole, target, budget);
  return [value, budget.left < BUDGET - 1];
}

function integrate(
  curve: CurveDomain,
  a: number,
  b: number,
  tolerance: number,
  pieces: number,
): number {
  return integrateCounting(curve, a, b, tolerance, pieces)[0];
}

/**
 * ∫ |Q'(t)| dt from `from` to `to` (by default the whole curve), within `tolerance` × the length.
 * Signed by the direction of the interval: from > to gives minus the length from to to from.
 */
export function arcLength(
  curve: CurveDomain,
  from = curve.start,
  to = curve.end,
  tolerance = ARC_LENGTH_TOLERANCE,
): number {
  if (from === to) return 0;
  if (from > to) return -arcLength(curve, to, from, tolerance);
  return integrate(curve, from, to, tolerance, 8);
}

/** s(t) sampled at evenly spaced t: parameters[k] = t_k, lengths[k] = s(t_k). */
export interface ArcLengthTable {
  readonly curve: CurveDomain;
  readonly tolerance: number;
  /** t_0 = start < t_1 < … < t_N = end. */
  readonly parameters: Float64Array;
  /** s(t_k): 0 = lengths[0] ≤ lengths[1] ≤ … ≤ lengths[N] = length. */
  readonly lengths: Float64Array;
  /** The curve's whole arc length. */
  readonly length: number;
  /**
   * smooth[k] = 1 where one 5-point rule met the tolerance over interval k: on any part of it
   * one rule does too (its error shrinks with the 11th power of the width), so the queries
   * there need no checking.
   */
  readonly smooth: Uint8Array;
}

/** The table of s(t) over the whole curve, `intervals` evenly spaced pieces. */
export function arcLengthTable(
  curve: CurveDomain,
  intervals = ARC_LENGTH_TABLE_INTERVALS,
  tolerance = ARC_LENGTH_TOLERANCE,
): ArcLengthTable {
  if (!Number.isInteger(intervals) || intervals < 1)
    throw new RangeError(`an arc-length table needs a whole number of intervals: ${intervals}`);
  const { start, end } = curve;
  const parameters = new Float64Array(intervals + 1);
  const lengths = new Float64Array(intervals + 1);
  const smooth = new Uint8Array(intervals);
  for (let k = 0; k <= intervals; k++) {
    parameters[k] = k === intervals ? end : start + ((end - start) * k) / intervals;
  }
  for (let k = 0; k < intervals; k++) {
    const [piece, refined] = integrateCounting(
      curve,
      parameters[k]!,
      parameters[k + 1]!,
      tolerance,
      1,
    );
    lengths[k + 1] = lengths[k]! + piece;
    smooth[k] = refined ? 0 : 1;
  }
  return { curve, tolerance, parameters, lengths, length: lengths[intervals]!, smooth };
}

/** The interval k of the table with t_k ≤ t ≤ t_(k+1), t inside [start, end]. */
function intervalOf(table: ArcLengthTable, t: number): number {
  const { parameters } = table;
  const n = parameters.length - 1;
  const span = parameters[n]! - parameters[0]!;
  let k =
    span > 0 ? Math.min(n - 1, Math.max(0, Math.floor(((t - parameters[0]!) / span) * n))) : 0;
  // The division may round across a sample; step back or on to the interval holding t.
  while (k > 0 && t < parameters[k]!) k--;
  while (k < n - 1 && t >= parameters[k + 1]!) k++;
  return k;
}

/** The arc length from a to b, both inside the table's interval k. */
function pieceLength(table: ArcLengthTable, k: number, a: number, b: number): number {
  if (b <= a) return 0;
  const { curve } = table;
  return table.smooth[k]
    ? gauss((u) => curve.speed(u), a, b)
    : integrate(curve, a, b, table.tolerance, 1);
}

/** s(t): the arc length from the start to t (t clamped to the curve's domain). */
export function lengthAt(table: ArcLengthTable, t: number): number {
  const { parameters, lengths } = table;
  const n = parameters.length - 1;
  if (!(t > parameters[0]!)) return 0;
  if (t >= parameters[n]!) return table.length;
  const k = intervalOf(table, t);
  return lengths[k]! + pieceLength(table, k, parameters[k]!, t);
}

/** t(s): the parameter at arc length s from the start (s clamped to [0, length]). */
export function parameterAt(table: ArcLengthTable, s: number): number {
  const { parameters, lengths } = table;
  const n = parameters.length - 1;
  if (!(s > 0)) return parameters[0]!;
  if (s >= table.length) return parameters[n]!;
  // The last interval k whose start s(t_k) is at most s.
  let lo = 0;
  let hi = n - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (lengths[mid]! <= s) lo = mid;
    else hi = mid - 1;
  }
  const k = lo;
  let a = parameters[k]!;
  let b = parameters[k + 1]!;
  let sa = lengths[k]!;
  // Bisection by comparisons only: monotone in s by construction (see the top of the file).
  // s at the lower end is carried along, so each step integrates only from there to mid.
  for (let i = 0; i < 64; i++) {
    const mid = (a + b) / 2;
    if (mid <= a || mid >= b) break;
    // Compared with what is left of s, not added to s(a): a piece below half an ulp of s
    // would vanish in the sum and carry a past the sample it should stop at.
    const piece = pieceLength(table, k, a, mid);
    if (piece <= s - sa) [a, sa] = [mid, sa + piece];
    else b = mid;
  }
  return a;
}
