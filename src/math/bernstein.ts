/** Bernstein polynomials of any degree n and de Casteljau's construction (Bezier beyond cubics). */

import { Rational } from './rational.js';
import type { Polynomial } from './polynomial.js';
import { lerp, vec2 } from './vector.js';
import type { Vec2 } from './vector.js';
import type { GeometryVector, GeometryVector3 } from './geometryVector.js';

function checkDegree(n: number): void {
  if (!Number.isInteger(n) || n < 0) throw new RangeError(`degree must be a natural number: ${n}`);
}

/** C(n, k) exactly; 0 outside 0 ≤ k ≤ n. */
function binomialExact(n: number, k: number): bigint {
  if (!Number.isInteger(k) || k < 0 || k > n) return 0n;
  let result = 1n;
  // Multiply before dividing: every partial product C(n-k+i, i) is an integer.
  for (let i = 1; i <= Math.min(k, n - k); i++) result = (result * BigInt(n - i + 1)) / BigInt(i);
  return result;
}

/** C(n, k) = n! / (k! (n-k)!); 0 outside 0 ≤ k ≤ n. */
export function binomial(n: number, k: number): number {
  checkDegree(n);
  return Number(binomialExact(n, k));
}

/** B_{i,n}(t) = C(n, i) t^i (1 - t)^(n-i); 0 outside 0 ≤ i ≤ n. */
export function bernstein(n: number, i: number, t: number): number {
  checkDegree(n);
  if (!Number.isInteger(i) || i < 0 || i > n) return 0;
  return binomial(n, i) * t ** i * (1 - t) ** (n - i);
}

/** B_{i,n} in the power basis, highest power first, n + 1 coefficients (for printing). */
export function bernsteinPolynomial(n: number, i: number): Polynomial {
  checkDegree(n);
  const outer = binomialExact(n, i);
  // t^i (1-t)^(n-i) = Σ_k C(n-i, k-i) (-1)^(k-i) t^k for k = i..n; index n - k holds t^k.
  return Array.from({ length: n + 1 }, (_, index) => {
    const k = n - index;
    const sign = (k - i) % 2 === 0 ? 1n : -1n;
    return Rational.of(outer * binomialExact(n - i, k - i) * sign);
  });
}

function checkPoints(points: readonly Vec2[]): void {
  if (points.length === 0) throw new RangeError('a Bezier curve needs at least one control point');
}

/**
 * De Casteljau at t: levels[0] is (a copy of) the control polygon, each next level lerps
 * neighbours, the last level is [Q(t)] — every level is returned so a scene can draw them.
 */
export function deCasteljau(points: readonly Vec2[], t: number): readonly (readonly Vec2[])[] {
  checkPoints(points);
  let level: Vec2[] = points.map((p) => vec2(p[0], p[1]));
  const levels = [level];
  while (level.length > 1) {
    const previous = level;
    level = previous.slice(1).map((next, k) => lerp(previous[k] ?? next, next, t));
    levels.push(level);
  }
  return levels;
}

/** The same curve with one more control point: Q_i = (i/(n+1)) P_{i-1} + (1 - i/(n+1)) P_i. */
export function elevateDegree(points: readonly Vec2[]): Vec2[] {
  checkPoints(points);
  const n = points.length - 1;
  return Array.from({ length: n + 2 }, (_, i) => {
    const before = points[i - 1] ?? points[i] ?? [0, 0];
    const here = points[i] ?? before;
    return lerp(here, before, i / (n + 1));
  });
}

/** Q(t) = Σ_i B_{i,n}(t) P_i (the weighted sum, independent of de Casteljau's construction). */
export function bernsteinCurvePoint(points: readonly Vec2[], t: number): Vec2 {
  checkPoints(points);
  const n = points.length - 1;
  let x = 0;
  let y = 0;
  points.forEach((p, i) => {
    const weight = bernstein(n, i, t);
    x += weight * p[0];
    y += weight * p[1];
  });
  return [x, y];
}

/** (1 - t)·a + t·b for points of any dimension. */
function lerpN(a: readonly number[], b: readonly number[], t: number): number[] {
  const s = 1 - t;
  return a.map((x, i) => s * x + t * (b[i] ?? 0));
}

/**
 * De Casteljau's split of a cubic Bezier segment P1..P4 at t: the Bezier segments that trace
 * Q on [0, t] and on [t, 1], each over its own t in [0, 1]. They meet at Q(t), which both
 * share exactly; in the plane or in space alike.
 */
export function splitBezier(g: GeometryVector, t: number): [GeometryVector, GeometryVector];
export function splitBezier(g: GeometryVector3, t: number): [GeometryVector3, GeometryVector3];
export function splitBezier(
  g: GeometryVector | GeometryVector3,
  t: number,
): [GeometryVector, GeometryVector] | [GeometryVector3, GeometryVector3] {
  const [p1, p2, p3, p4] = g;
  const p12 = lerpN(p1, p2, t);
  const p23 = lerpN(p2, p3, t);
  const p34 = lerpN(p3, p4, t);
  const p123 = lerpN(p12, p23, t);
  const p234 = lerpN(p23, p34, t);
  const q = lerpN(p123, p234, t);
  const halves = [
    [[...p1], p12, p123, q],
    [[...q], p234, p34, [...p4]],
  ];
  // The rows have g's own dimension: lerpN keeps the length of its first point.
  return halves as unknown as [GeometryVector, GeometryVector] | [GeometryVector3, GeometryVector3];
}
