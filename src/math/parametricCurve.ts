/**
 * Curves given by their derivatives: what arc length, the Frenet frame, curvature and torsion
 * need of a curve, and nothing more. A cubic segment Q(t) = T·C is one such curve; so is any
 * curve whose derivatives are known in closed form (a helix, which no cubic is exactly), so the
 * differential geometry can be checked against closed forms and a cubic checked through the
 * same door.
 *
 * Conventions:
 * - The parameter t runs over [start, end]; a cubic segment's is [0, 1].
 * - The jet at t is Q(t), Q'(t), Q''(t), Q'''(t) (point, velocity, acceleration, jerk).
 * - `scale` is a length typical of |Q'|, |Q''| and |Q'''| on [start, end]: what "the speed is
 *   zero" or "the curve is straight here" is measured against (frenet.ts). It must not depend
 *   on where the curve sits (no translation in it), so the verdicts do not either.
 */

import type { Matrix } from './matrix.js';
import { columnCount } from './matrix.js';
import type { Vec2 } from './vector.js';
import type { Vec3 } from './vector3.js';
import { basis } from './basisMatrix.js';
import type { BasisId } from './basisMatrix.js';
import { coefficients } from './curve.js';
import { geometryMatrix, geometryMatrix3 } from './geometryVector.js';
import type { GeometryVector, GeometryVector3 } from './geometryVector.js';

/** Q(t) and its first three derivatives at one t. */
export interface Jet<V> {
  /** Q(t). */
  readonly point: V;
  /** Q'(t). */
  readonly velocity: V;
  /** Q''(t). */
  readonly acceleration: V;
  /** Q'''(t). */
  readonly jerk: V;
}

export type Jet2 = Jet<Vec2>;
export type Jet3 = Jet<Vec3>;

/** What arc length needs: a parameter interval, a scale, and the speed |Q'(t)|. */
export interface CurveDomain {
  readonly start: number;
  readonly end: number;
  /** A length typical of |Q'|, |Q''|, |Q'''| on the domain, independent of translation. */
  readonly scale: number;
  /** |Q'(t)|. */
  speed(t: number): number;
  /**
   * Parameters inside the domain, in order, where the speed may bend sharply or touch 0 (a
   * cusp): arc length integrates up to each and on from it. A cubic gives the minima and
   * maxima of its speed; a curve given by its jet may give none.
   */
  readonly breaks?: readonly number[];
}

/** A plane curve by its derivatives. */
export interface ParametricCurve2 extends CurveDomain {
  jet(t: number): Jet2;
}

/** A space curve by its derivatives. */
export interface ParametricCurve3 extends CurveDomain {
  jet(t: number): Jet3;
}

/** What a caller writes to define a curve by its derivatives (the speed follows from them). */
export interface CurveDefinition<V> {
  readonly start: number;
  readonly end: number;
  readonly scale: number;
  jet(t: number): Jet<V>;
}

/** A curve from its jet; its speed is |Q'(t)| in however many coordinates it has. */
function defineCurve<V extends readonly number[]>(definition: CurveDefinition<V>) {
  const { start, end, scale, jet } = definition;
  return { start, end, scale, jet, speed: (t: number) => Math.hypot(...jet(t).velocity) };
}

/** A space curve from its jet, e.g. the helix (r cos t, r sin t, h t) with scale √(r² + h²). */
export function defineCurve3(definition: CurveDefinition<Vec3>): ParametricCurve3 {
  return defineCurve(definition);
}

/** A plane curve from its jet. */
export function defineCurve2(definition: CurveDefinition<Vec2>): ParametricCurve2 {
  return defineCurve(definition);
}

/** The rows a, b, c of C as numbers per column, and the scale of the cubic they make. */
function cubicParts(c: Matrix, columns: number) {
  if (c.length !== 4) throw new RangeError(`C has the 4 rows a, b, c, d, got ${c.length}`);
  if (columnCount(c) !== columns)
    throw new RangeError(`C needs ${columns} columns, got ${columnCount(c)}`);
  const [a, b, cc, d] = [c[0]!, c[1]!, c[2]!, c[3]!];
  const norm = (row: readonly number[]) => Math.hypot(...row);
  const [na, nb, nc] = [norm(a), norm(b), norm(cc)];
  // Bounds of |Q'|, |Q''|, |Q'''| on [0, 1]; rows a, b, c only, so translation leaves it alone.
  const scale = Math.max(3 * na + 2 * nb + nc, 6 * na + 2 * nb);
  return { a, b, c: cc, d, scale };
}

/** p(t) for number coefficients, highest power first. */
function horner(p: readonly number[], t: number): number {
  let value = 0;
  // Indexed, not for…of: the bisection calls this hundreds of times a curve.
  for (let i = 0; i < p.length; i++) value = value * t + p[i]!;
  return value;
}

/**
 * The t in (lo, hi) where p (highest power first) changes sign, in order, each to the last bit
 * by bisection: p is monotone between the places where p' changes sign, so each stretch holds
 * at most one. No formula, so no cancellation in it; any degree.
 */
function signChanges(p: readonly number[], lo: number, hi: number): number[] {
  const first = p.findIndex((c) => c !== 0);
  if (first < 0 || first >= p.length - 1) return [];
  const q = p.slice(first);
  const n = q.length - 1;
  const derivative = q.slice(0, n).map((c, i) => c * (n - i));
  const edges = [lo, ...signChanges(derivative, lo, hi), hi];
  const roots: number[] = [];
  for (let j = 1; j < edges.length; j++) {
    let [a, b] = [edges[j - 1]!, edges[j]!];
    const fa = horner(q, a);
    if (!(fa * horner(q, b) < 0)) continue;
    for (let i = 0; i < 200; i++) {
      const mid = (a + b) / 2;
      if (mid <= a || mid >= b) break;
      if (horner(q, mid) * fa > 0) a = mid;
      else b = mid;
    }
    // A sign change closer to an end than the floats can tell is no break inside.
    if (a > lo && a < hi) roots.push(a);
  }
  return roots;
}

/**
 * Where |Q'|² = |3a t² + 2b t + c|² has a minimum or maximum on (0, 1): the sign changes of
 * Q'·Q'' = 18|a|² t³ + 18 a·b t² + (4|b|² + 6 a·c) t + 2 b·c. Between them the speed is
 * monotone and smooth (at a cusp |Q'| has a kink, at a sharp turn nearly one), so arc length
 * integrates up to them and on from them.
 */
function speedBreaks(a: readonly number[], b: readonly number[], c: readonly number[]): number[] {
  const dot = (u: readonly number[], v: readonly number[]) =>
    u.reduce((sum, x, i) => sum + x * (v[i] ?? 0), 0);
  return signChanges(
    [18 * dot(a, a), 18 * dot(a, b), 4 * dot(b, b) + 6 * dot(a, c), 2 * dot(b, c)],
    0,
    1,
  );
}

/** √(x² + y² + z²), by hypot only where the squares would under- or overflow (it is slow). */
function norm3(x: number, y: number, z: number): number {
  const r = Math.sqrt(x * x + y * y + z * z);
  return r > 1e-150 && r < 1e150 ? r : Math.hypot(x, y, z);
}

/** Q^(k)(t) of one column by Horner. */
function columnJet(a: number, b: number, c: number, d: number, t: number) {
  return {
    point: ((a * t + b) * t + c) * t + d,
    velocity: (3 * a * t + 2 * b) * t + c,
    acceleration: 6 * a * t + 2 * b,
    jerk: 6 * a,
  };
}

/** The space cubic Q(t) = T·C, t in [0, 1], for a C of 4 rows and 3 columns (x, y, z). */
export function cubicCurve3(c: Matrix): ParametricCurve3 {
  const p = cubicParts(c, 3);
  const [a0, a1, a2] = [p.a[0]!, p.a[1]!, p.a[2]!];
  const [b0, b1, b2] = [p.b[0]!, p.b[1]!, p.b[2]!];
  const [c0, c1, c2] = [p.c[0]!, p.c[1]!, p.c[2]!];
  const [d0, d1, d2] = [p.d[0]!, p.d[1]!, p.d[2]!];
  // columnJet's Horner written out per coordinate: the same numbers without an object a column
  // (a drag of a path asks hundreds of jets a frame).
  const jet = (t: number): Jet3 => ({
    point: [
      ((a0 * t + b0) * t + c0) * t + d0,
      ((a1 * t + b1) * t + c1) * t + d1,
      ((a2 * t + b2) * t + c2) * t + d2,
    ],
    velocity: [
      (3 * a0 * t + 2 * b0) * t + c0,
      (3 * a1 * t + 2 * b1) * t + c1,
      (3 * a2 * t + 2 * b2) * t + c2,
    ],
    acceleration: [6 * a0 * t + 2 * b0, 6 * a1 * t + 2 * b1, 6 * a2 * t + 2 * b2],
    jerk: [6 * a0, 6 * a1, 6 * a2],
  });
  const [a, b, cc] = [p.a, p.b, p.c];
  const speed = (t: number): number =>
    norm3(
      (3 * a[0]! * t + 2 * b[0]!) * t + cc[0]!,
      (3 * a[1]! * t + 2 * b[1]!) * t + cc[1]!,
      (3 * a[2]! * t + 2 * b[2]!) * t + cc[2]!,
    );
  return { start: 0, end: 1, scale: p.scale, jet, speed, breaks: speedBreaks(a, b, cc) };
}

/** The plane cubic Q(t) = T·C, t in [0, 1], for a C of 4 rows and 2 columns (x, y). */
export function cubicCurve2(c: Matrix): ParametricCurve2 {
  const p = cubicParts(c, 2);
  const jet = (t: number): Jet2 => {
    const x = columnJet(p.a[0]!, p.b[0]!, p.c[0]!, p.d[0]!, t);
    const y = columnJet(p.a[1]!, p.b[1]!, p.c[1]!, p.d[1]!, t);
    return {
      point: [x.point, y.point],
      velocity: [x.velocity, y.velocity],
      acceleration: [x.acceleration, y.acceleration],
      jerk: [x.jerk, y.jerk],
    };
  };
  const [a, b, cc] = [p.a, p.b, p.c];
  const speed = (t: number): number =>
    norm3((3 * a[0]! * t + 2 * b[0]!) * t + cc[0]!, (3 * a[1]! * t + 2 * b[1]!) * t + cc[1]!, 0);
  return { start: 0, end: 1, scale: p.scale, jet, speed, breaks: speedBreaks(a, b, cc) };
}

/** The segment T·M·G of a basis and a space geometry vector, as a curve. */
export function segmentCurve3(id: BasisId, g: GeometryVector3): ParametricCurve3 {
  return cubicCurve3(coefficients(basis(id).matrix, geometryMatrix3(g)));
}

/** The segment T·M·G of a basis and a plane geometry vector, as a curve. */
export function segmentCurve2(id: BasisId, g: GeometryVector): ParametricCurve2 {
  return cubicCurve2(coefficients(basis(id).matrix, geometryMatrix(g)));
}
