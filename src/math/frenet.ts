/**
 * The Frenet frame, curvature and torsion of a curve given by its derivatives (parametricCurve.ts):
 * a cubic segment, or any curve with a known jet.
 *
 * In space, with Q', Q'', Q''' at t:
 * - tangent T = Q'/|Q'|; binormal B = (Q' × Q'')/|Q' × Q''|; normal N = B × T (so T, N, B is
 *   right-handed and N points to the side the curve bends towards);
 * - curvature κ = |Q' × Q''|/|Q'|³ (never negative); torsion τ = (Q' × Q'')·Q'''/|Q' × Q''|²
 *   (positive when the curve leaves its osculating plane towards B, as a right-handed helix).
 *
 * In the plane the frame is signed: N is T turned a quarter turn counter-clockwise, and
 * κ = (Q' × Q'')/|Q'|³ is positive where the curve turns left (counter-clockwise), negative where
 * it turns right. N is defined wherever T is (also at an inflection, where κ = 0); the centre of
 * curvature is Q + N/κ for κ ≠ 0.
 *
 * ## Where something is undefined, and why (never NaN)
 *
 * Every value that can fail is a `Defined<T>`: either `{ defined: true, value }` or
 * `{ defined: false, reason }`, and `UNDEFINED_WHY[reason]` says why in a sentence the UI can
 * show. With S the curve's scale (a length typical of its derivatives) and ε = FRENET_TOLERANCE:
 * - **'zero-speed'**: |Q'| ≤ ε·S. The curve stops (a cusp, or a point that does not move): no
 *   tangent, normal, binormal, curvature or torsion.
 * - **'zero-curvature'**: |Q'| > ε·S but the part of Q'' across the direction of motion,
 *   |Q' × Q''|/|Q'|, is ≤ ε·S. The curve is straight here (a line, an inflection): the tangent
 *   and the curvature are defined (κ is then about 0, as computed), the normal, binormal and
 *   torsion are not. (In the plane only the sign of κ loses its meaning; N stays defined.)
 *
 * Why ε = 10⁻⁹: a derivative computed from geometry of size S carries a rounding of a few
 * 10⁻¹⁶·S, so 10⁻⁹·S is far above it and a truly straight or stopped point is always caught;
 * and it is far below what a screen shows (a curve filling the view is about 10³ pixels of
 * size S), so nothing that looks curved is called straight. Measuring against S, which is the
 * curve's own size, keeps the verdicts unchanged by translation, rotation and uniform scaling.
 */

import type { Jet2, Jet3, ParametricCurve2, ParametricCurve3 } from './parametricCurve.js';
import type { Vec2 } from './vector.js';
import type { Vec3 } from './vector3.js';
import { cross3, dot3, length3, unit3 } from './vector3.js';

/** Relative to the curve's scale: below it a speed is zero, or a curve straight. */
export const FRENET_TOLERANCE = 1e-9;

/** Why a value of the frame does not exist at a point. */
export type UndefinedReason = 'zero-speed' | 'zero-curvature';

/** A sentence for each reason, for a tooltip or a note beside the frame. */
export const UNDEFINED_WHY: Readonly<Record<UndefinedReason, string>> = Object.freeze({
  'zero-speed':
    "Q'(t) = 0: the curve stops here, so it has no direction: no tangent, normal, curvature or torsion.",
  'zero-curvature':
    "Q'(t) × Q''(t) = 0: the curve is straight here (curvature 0), so it has no normal, binormal or torsion.",
});

/** A value where it exists, or why it does not. */
export type Defined<T> =
  | { readonly defined: true; readonly value: T }
  | { readonly defined: false; readonly reason: UndefinedReason };

const value = <T>(v: T): Defined<T> => ({ defined: true, value: v });
const missing = <T>(reason: UndefinedReason): Defined<T> => ({ defined: false, reason });

/** The value, or `fallback` where it is undefined (for code that only needs a number). */
export function definedOr<T>(d: Defined<T>, fallback: T): T {
  return d.defined ? d.value : fallback;
}

/** The Frenet frame of a space curve at one t, with what is undefined there marked so. */
export interface FrenetFrame3 {
  readonly point: Vec3;
  /** |Q'(t)|, world units per unit of t. */
  readonly speed: number;
  readonly tangent: Defined<Vec3>;
  readonly normal: Defined<Vec3>;
  readonly binormal: Defined<Vec3>;
  /** κ ≥ 0, 1 / world units. */
  readonly curvature: Defined<number>;
  /** τ, 1 / world units. */
  readonly torsion: Defined<number>;
}

/** The signed Frenet frame of a plane curve at one t. */
export interface FrenetFrame2 {
  readonly point: Vec2;
  readonly speed: number;
  readonly tangent: Defined<Vec2>;
  /** T turned a quarter turn counter-clockwise (defined wherever T is). */
  readonly normal: Defined<Vec2>;
  /** Signed: positive turning left. */
  readonly curvature: Defined<number>;
}

/**
 * The scale to measure against: the curve's own, or (a definition without a usable one) the
 * largest of |Q'|, |Q''|, |Q'''| here; 0 only for a jet that is all zeros.
 */
function usableScale(scale: number, vectors: readonly (readonly number[])[]): number {
  if (scale > 0 && Number.isFinite(scale)) return scale;
  const largest = Math.max(...vectors.map((v) => Math.hypot(...v)));
  return Number.isFinite(largest) ? largest : 0;
}

const stopped = (point: Vec3, speed: number): FrenetFrame3 => {
  const none = missing<never>('zero-speed');
  return {
    point,
    speed,
    tangent: none,
    normal: none,
    binormal: none,
    curvature: none,
    torsion: none,
  };
};

/**
 * B = (Q' × Q'')/|Q' × Q''|, with what rounding left of T taken out again: near a straight
 * stretch the cross product cancels, and its few wrong bits would tilt B off T by up to about
 * 1e-12; the frame is then orthonormal to rounding wherever it is defined.
 */
function binormalAcross(cross: Vec3, tangent: Vec3): Vec3 | undefined {
  const b = unit3(cross);
  if (b === undefined) return undefined;
  const along = dot3(b, tangent);
  return unit3([b[0] - along * tangent[0], b[1] - along * tangent[1], b[2] - along * tangent[2]]);
}

/** The frame from a jet; `scale` is the curve's scale S (see the top of this file). */
export function frenetFromJet3(jet: Jet3, scale: number): FrenetFrame3 {
  const speed = length3(jet.velocity);
  const size = usableScale(scale, [jet.velocity, jet.acceleration, jet.jerk]);
  if (!(size > 0)) return stopped(jet.point, speed);
  // Worked out for the curve divided by its size (derivatives about 1), then scaled back:
  // nothing under- or overflows on the way, however small or large the curve.
  const unit = (v: Vec3): Vec3 => [v[0] / size, v[1] / size, v[2] / size];
  const [v, a, j] = [unit(jet.velocity), unit(jet.acceleration), unit(jet.jerk)];
  const sp = length3(v);
  const tangent = unit3(v);
  if (!(sp > FRENET_TOLERANCE) || tangent === undefined) return stopped(jet.point, speed);
  const b = cross3(v, a);
  // |Q' × Q''|/|Q'| is |Q''| across the motion.
  const across = length3(b) / sp;
  const kappa = across / sp / sp / size;
  // A curve so small that its curvature exceeds every number is, to floats, a point.
  if (!Number.isFinite(kappa)) return stopped(jet.point, speed);
  const curvature = value(kappa);
  const binormal = binormalAcross(b, tangent);
  if (!(across > FRENET_TOLERANCE) || binormal === undefined) {
    const none = missing<never>('zero-curvature');
    const t = value(tangent);
    return {
      point: jet.point,
      speed,
      tangent: t,
      normal: none,
      binormal: none,
      curvature,
      torsion: none,
    };
  }
  // τ = (Q' × Q'')·Q'''/|Q' × Q''|² = B·Q'''/|Q' × Q''|.
  const torsion = dot3(binormal, j) / length3(b) / size;
  return {
    point: jet.point,
    speed,
    tangent: value(tangent),
    normal: value(cross3(binormal, tangent)),
    binormal: value(binormal),
    curvature,
    torsion: value(torsion),
  };
}

/** The signed plane frame from a jet. */
export function frenetFromJet2(jet: Jet2, scale: number): FrenetFrame2 {
  const speed = Math.hypot(jet.velocity[0], jet.velocity[1]);
  const size = usableScale(scale, [jet.velocity, jet.acceleration]);
  const none = missing<never>('zero-speed');
  const stop: FrenetFrame2 = {
    point: jet.point,
    speed,
    tangent: none,
    normal: none,
    curvature: none,
  };
  if (!(size > 0)) return stop;
  const [vx, vy] = [jet.velocity[0] / size, jet.velocity[1] / size];
  const sp = Math.hypot(vx, vy);
  if (!(sp > FRENET_TOLERANCE)) return stop;
  const tangent: Vec2 = [vx / sp, vy / sp];
  const [ax, ay] = [jet.acceleration[0] / size, jet.acceleration[1] / size];
  // Q' × Q'' = |Q'|·(T × Q''): the signed part of Q'' across the motion, times the speed.
  const kappa = (tangent[0] * ay - tangent[1] * ax) / sp / sp / size;
  if (!Number.isFinite(kappa)) return stop;
  return {
    point: jet.point,
    speed,
    tangent: value(tangent),
    normal: value<Vec2>([-tangent[1], tangent[0]]),
    curvature: value(kappa),
  };
}

/** The Frenet frame of a space curve at t. */
export function frenetFrame3(curve: ParametricCurve3, t: number): FrenetFrame3 {
  return frenetFromJet3(curve.jet(t), curve.scale);
}

/** The signed Frenet frame of a plane curve at t. */
export function frenetFrame2(curve: ParametricCurve2, t: number): FrenetFrame2 {
  return frenetFromJet2(curve.jet(t), curve.scale);
}

/** κ(t) = |Q' × Q''|/|Q'|³ of a space curve. */
export function curvature3(curve: ParametricCurve3, t: number): Defined<number> {
  return frenetFrame3(curve, t).curvature;
}

/** τ(t) = (Q' × Q'')·Q'''/|Q' × Q''|² of a space curve. */
export function torsion3(curve: ParametricCurve3, t: number): Defined<number> {
  return frenetFrame3(curve, t).torsion;
}

/** Signed κ(t) = (Q' × Q'')/|Q'|³ of a plane curve. */
export function curvature2(curve: ParametricCurve2, t: number): Defined<number> {
  return frenetFrame2(curve, t).curvature;
}

/**
 * An orientation for a glyph riding a space curve that never flips and exists wherever the
 * tangent does (unlike N, which is undefined on straight parts and turns over at an
 * inflection): forward along the tangent, `right` level with the ground (perpendicular to
 * `up`), and `top` the upward direction perpendicular to forward. With the tangent along `up`
 * itself, the coordinate axis least along the tangent stands in for `up`. Right-handed:
 * right × forward = top. Undefined only for a zero forward or zero up.
 */
export function uprightFrame(
  forward: Vec3,
  up: Vec3 = [0, 0, 1],
): { readonly forward: Vec3; readonly right: Vec3; readonly top: Vec3 } | undefined {
  const f = unit3(forward);
  const u = unit3(up);
  if (f === undefined || u === undefined) return undefined;
  let right = unit3(cross3(f, u));
  if (right === undefined || length3(cross3(f, u)) <= FRENET_TOLERANCE) {
    const least = [0, 1, 2].reduce((i, j) => (Math.abs(f[j]!) < Math.abs(f[i]!) ? j : i));
    const axis: Vec3 = [least === 0 ? 1 : 0, least === 1 ? 1 : 0, least === 2 ? 1 : 0];
    right = unit3(cross3(f, axis))!;
  }
  return { forward: f, right, top: cross3(right, f) };
}
