/**
 * Exact values for exercises: the parameters t a student can work with by hand, the bound
 * that keeps every number hand-friendly, rows and points of rationals, and their URL form.
 */

import { Rational, constraint, constraintRow, multiplyExact } from '../math';
import type { DerivativeOrder, GeometryVector, RationalMatrix } from '../math';

/** r = n/d. */
export const R = (n: number | bigint, d: number | bigint = 1): Rational => Rational.of(n, d);

/** The parameters exercises use: 0, 1/4, 1/3, 1/2, 2/3, 3/4, 1. */
export const T_VALUES: readonly Rational[] = Object.freeze([
  R(0),
  R(1, 4),
  R(1, 3),
  R(1, 2),
  R(2, 3),
  R(3, 4),
  R(1),
]);

/** The same without the ends, where most questions are trivial. */
export const INTERIOR_T: readonly Rational[] = Object.freeze(T_VALUES.slice(1, -1));

/**
 * Hand-friendly: every given and every answer of every exercise has |numerator| ≤ 200 and a
 * denominator ≤ 216 (= 6³: halves, thirds and quarters cubed fit) made of 2s, 3s and 5s only
 * — what the lecture's t values produce, and the fifths of B_{i,5}'s peaks; a basis matrix
 * with 13ths is refused.
 */
export const FRIENDLY = Object.freeze({
  maxNumerator: 200n,
  maxDenominator: 216n,
  primes: Object.freeze([2n, 3n, 5n]),
});

/** d has no prime factors but 2, 3 and 5. */
function isSmooth(d: bigint): boolean {
  let rest = d;
  for (const p of FRIENDLY.primes) while (rest % p === 0n) rest /= p;
  return rest === 1n;
}

/** r is within FRIENDLY. */
export function isFriendly(r: Rational): boolean {
  const num = r.num < 0n ? -r.num : r.num;
  return num <= FRIENDLY.maxNumerator && r.den <= FRIENDLY.maxDenominator && isSmooth(r.den);
}

/** Every entry of every matrix is within FRIENDLY. */
export function allFriendly(...matrices: readonly (readonly (readonly Rational[])[])[]): boolean {
  return matrices.every((m) => m.every((row) => row.every(isFriendly)));
}

/** T(t), T'(t) or T''(t) exactly. */
export function powerRow(derivative: DerivativeOrder, t: Rational): readonly Rational[] {
  return constraintRow(constraint(derivative, t));
}

/** row · m, exactly (a 1×n row times an n×k matrix). */
export function rowTimes(row: readonly Rational[], m: RationalMatrix): readonly Rational[] {
  return multiplyExact([row], m)[0] ?? [];
}

/** An integer matrix as rationals. */
export function integerMatrix(rows: readonly (readonly number[])[]): RationalMatrix {
  return rows.map((row) => row.map((x) => R(x)));
}

/** A 4×2 exact matrix as the geometry vector the scenes draw (floats; exact for integers). */
export function geometryOf(m: RationalMatrix): GeometryVector {
  const row = (i: number): readonly [number, number] => [
    m[i]?.[0]?.toNumber() ?? 0,
    m[i]?.[1]?.toNumber() ?? 0,
  ];
  return [row(0), row(1), row(2), row(3)];
}

/**
 * A number as a scene's URL writes it: integers and terminating decimals exactly ("0.25"),
 * 1/3 as the shortest decimal that reads back as the same double ("0.3333333333333333"),
 * which is what the scenes' own urlText writes for it. -0 is "0".
 */
export function urlNumber(r: Rational): string {
  const x = r.toNumber();
  return x === 0 ? '0' : String(x);
}

/** Rows `x,y` joined by `;`: the scenes' `g=` (and the cubic scene's `C=`). */
export function rowsParam(m: RationalMatrix): string {
  return m.map((row) => row.map(urlNumber).join(',')).join(';');
}

/** The same two numbers, a point. */
export function samePoint(a: readonly Rational[], b: readonly Rational[]): boolean {
  return a.length === b.length && a.every((x, i) => b[i]?.equals(x) === true);
}

/** a + b for points (rows of two rationals). */
export const addPoint = (a: readonly Rational[], b: readonly Rational[]): readonly Rational[] =>
  a.map((x, i) => x.add(b[i] ?? R(0)));

/** a − b. */
export const subPoint = (a: readonly Rational[], b: readonly Rational[]): readonly Rational[] =>
  a.map((x, i) => x.sub(b[i] ?? R(0)));

/** s·a. */
export const scalePoint = (a: readonly Rational[], s: Rational): readonly Rational[] =>
  a.map((x) => x.mul(s));

/** (1 − t)·a + t·b: one step of de Casteljau's construction, exactly. */
export const lerpPoint = (
  a: readonly Rational[],
  b: readonly Rational[],
  t: Rational,
): readonly Rational[] => addPoint(scalePoint(a, R(1).sub(t)), scalePoint(b, t));
