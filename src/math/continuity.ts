/**
 * Continuity where two segments join: the first ends at Q_a(1), the second starts at Q_b(0).
 * C0: points coincide; G1: velocities also share a direction; C1: velocities coincide;
 * G2: curvatures also agree; C2: accelerations coincide too ("What's C2?").
 *
 * ## One test, right by construction
 *
 * Every verdict is taken in the joint's own frame (jointFrame.ts): the two segments centred
 * on their centroid and divided by their extent about it, their size L. So a verdict does not
 * change when the chain is translated, rotated or uniformly scaled — the badges, the plots'
 * labels, the notes and the enforcement all ask this module, and so all agree.
 *
 * With τ = JOINT_TOLERANCE and, for the k-th derivative, its basis gain W_k = Σ_r |B_r^(k)|
 * (how much the basis amplifies an error in the geometry; W_0 = 1 for the points):
 *
 * - **C0**: |Q_b(0) − Q_a(1)| ≤ τ·W_0·L.
 * - **C1**: C0 and |Q_b'(0) − Q_a'(1)| ≤ τ·W_1·L.
 * - **C2**: C1 and |Q_b''(0) − Q_a''(1)| ≤ τ·W_2·L.
 * - **G1**: C0 and either C1's velocities coincide, or both sides move (|Q'| > τ·W_1·L) and
 *   their directions differ by at most τ + τ·W_1·L/|Q_a'| + τ·W_1·L/|Q_b'| radians (a
 *   direction is only as good as its velocity: an error δ in Q' turns it by δ/|Q'|).
 * - **G2**: G1 and either C2, or both sides move and their **signed** curvatures
 *   κ = (Q' × Q'')/|Q'|³ agree within τ·max(|κ_a|, |κ_b|, 1/L) plus what the errors τ·W·L
 *   in Q' and Q'' do to κ; curvatures of opposite sign never agree, unless the sign of one of
 *   them is lost in rounding (then it is as good as zero).
 *
 * Below the rounding: a chain more than about 10⁶ of its sizes from the origin (a curve a
 * millionth of a unit long drawn at x = 1000) carries more rounding in its coordinates than τ;
 * there τ gives way to 16 roundings of its largest coordinate (τ_eff = max(τ, 16·ε·(1 + |x|/L)),
 * JointFrame.rounding), since no gap below the rounding can be told from none. For every chain
 * within 10⁶ sizes of the origin τ_eff = τ, so nothing there depends on where the chain sits.
 *
 * Why τ = 10⁻⁸: a coordinate x carries a rounding of ε·|x| ≈ 1.1·10⁻¹⁶·|x|; for a chain 10⁶
 * of its own sizes away from the origin (the farthest the app's inputs reach for a chain of
 * size 1), that is 1.1·10⁻¹⁰·L, and a few operations make it a few 10⁻¹⁰·L: τ stays more
 * than ten times above it, so a joint the app made continuous is always judged continuous.
 * And 10⁻⁸·L is far below anything a screen can show (a pixel is about 10⁻³·L when the
 * chain fills the view), so a gap the test calls a gap is one the numbers can show.
 */

import { cross, dot, length, sub } from './vector.js';
import type { Vec2 } from './vector.js';
import type { JointFrame, ScaledSide, Segment } from './jointFrame.js';
import { jointFrame, scaledSide } from './jointFrame.js';
import type { GeometryVector } from './geometryVector.js';
import { basis } from './basisMatrix.js';
import {
  blendingDerivativeValues,
  blendingSecondDerivativeValues,
  blendingValues,
} from './blendingFunctions.js';
import { vec2 } from './vector.js';

export type { Segment } from './jointFrame.js';

/** The continuity levels, weakest first. */
export type ContinuityLevel = 'C0' | 'G1' | 'C1' | 'G2' | 'C2';

export const CONTINUITY_LEVELS: readonly ContinuityLevel[] = Object.freeze([
  'C0',
  'G1',
  'C1',
  'G2',
  'C2',
]);

const IMPLIED: Readonly<Record<ContinuityLevel, readonly ContinuityLevel[]>> = {
  C0: Object.freeze(['C0']),
  G1: Object.freeze(['C0', 'G1']),
  C1: Object.freeze(['C0', 'G1', 'C1']),
  G2: Object.freeze(['C0', 'G1', 'G2']),
  C2: CONTINUITY_LEVELS,
};

/** The levels that `level` implies, itself included, weakest first (G2 does not imply C1). */
export function impliedLevels(level: ContinuityLevel): readonly ContinuityLevel[] {
  return IMPLIED[level];
}

/** τ: gaps up to this many times the joint's size (times the basis gain) are no gaps. */
export const JOINT_TOLERANCE = 1e-8;

/** τ_eff in roundings of the largest coordinate, for chains far beyond 10⁶ sizes away. */
const ROUNDING_FLOOR = 16;

/** τ_eff for the joint's frame: τ, or the coordinates' own rounding where that is larger. */
export function effectiveTolerance(frame: JointFrame): number {
  return Math.max(JOINT_TOLERANCE, ROUNDING_FLOOR * frame.rounding);
}

/** Which levels hold at the joint, and by how much the joint's values miss each other. */
export interface JointReport {
  readonly holds: Readonly<Record<ContinuityLevel, boolean>>;
  /** |Q_b(0) - Q_a(1)| (world units). */
  readonly positionGap: number;
  /** |Q_b'(0) - Q_a'(1)|. */
  readonly velocityGap: number;
  /** |Q_b''(0) - Q_a''(1)|. */
  readonly accelerationGap: number;
  /** Radians in [0, π] between Q_a'(1) and Q_b'(0); 0 when either is the zero vector. */
  readonly angle: number;
  /** For Q, Q', Q'': do the two sides' values coincide (each within its tolerance)? */
  readonly coincide: readonly [boolean, boolean, boolean];
  /** Does each side move at the joint (|Q'| above its tolerance)? [end of a, start of b]. */
  readonly moving: readonly [boolean, boolean];
  /** The joint's size L (world units), which every tolerance is relative to. */
  readonly size: number;
}

/** The largest gaps in Q, Q', Q'' (world units) that still count as none where a meets b. */
export function jointTolerances(a: Segment, b: Segment): readonly [number, number, number] {
  const frame = jointFrame(a, b);
  const [end, start] = [scaledSide(a, 1, frame), scaledSide(b, 0, frame)];
  const tolerance = (k: 0 | 1 | 2): number =>
    effectiveTolerance(frame) * Math.max(end.gain[k], start.gain[k]) * frame.size;
  return [tolerance(0), tolerance(1), tolerance(2)];
}

/** Q' above its tolerance τ: the side has a direction (normalised units, as ScaledSide). */
export function isMoving(side: ScaledSide, tau = JOINT_TOLERANCE): boolean {
  return length(side.values[1]) > tau * side.gain[1];
}

/** Signed curvature κ = (Q' × Q'')/|Q'|³ (normalised units: κ·L). */
function curvature(side: ScaledSide): number {
  return cross(side.values[1], side.values[2]) / length(side.values[1]) ** 3;
}

/** What the tolerances τ·W in Q' and Q'' can do to κ: δQ''/|Q'|² + 3|Q''|·δQ'/|Q'|³. */
function curvatureSlack(side: ScaledSide, tau: number): number {
  const speed = length(side.values[1]);
  return (
    (tau * side.gain[2]) / speed ** 2 +
    (3 * length(side.values[2]) * tau * side.gain[1]) / speed ** 3
  );
}

/** The sign of κ, or 0 when rounding alone could have made it (the cross product is noise). */
function curvatureSign(side: ScaledSide, rounding: number): number {
  const [v, a] = [side.values[1], side.values[2]];
  const c = cross(v, a);
  // 8 roundings of each of the four rows, through the gains, into Q' and Q''.
  const dv = 8 * side.gain[1] * rounding;
  const da = 8 * side.gain[2] * rounding;
  const noise = length(v) * da + length(a) * dv + dv * da;
  return Math.abs(c) > noise ? Math.sign(c) : 0;
}

function sameCurvature(end: ScaledSide, start: ScaledSide, frame: JointFrame): boolean {
  const [ka, kb] = [curvature(end), curvature(start)];
  if (curvatureSign(end, frame.rounding) * curvatureSign(start, frame.rounding) < 0) return false;
  const tau = effectiveTolerance(frame);
  const slack =
    tau * Math.max(Math.abs(ka), Math.abs(kb), 1) +
    curvatureSlack(end, tau) +
    curvatureSlack(start, tau);
  return Math.abs(ka - kb) <= slack;
}

/** Which of C0, G1, C1, G2, C2 hold where a ends and b begins. */
export function continuityAt(a: Segment, b: Segment): JointReport {
  const frame = jointFrame(a, b);
  return judgeJoint(frame, scaledSide(a, 1, frame), scaledSide(b, 0, frame));
}

/** The verdicts on a joint from both sides' values in its frame (continuityAt, enforcement). */
export function judgeJoint(frame: JointFrame, end: ScaledSide, start: ScaledSide): JointReport {
  const tau = effectiveTolerance(frame);
  const gap = (k: 0 | 1 | 2): number => length(sub(start.values[k], end.values[k]));
  const gaps = [gap(0), gap(1), gap(2)] as const;
  const within = (k: 0 | 1 | 2): boolean => gaps[k] <= tau * Math.max(end.gain[k], start.gain[k]);
  const coincide = [within(0), within(1), within(2)] as const;
  const [ve, vs] = [end.values[1], start.values[1]];
  const angle = Math.atan2(Math.abs(cross(ve, vs)), dot(ve, vs));
  const moving = [isMoving(end, tau), isMoving(start, tau)] as const;
  const turn = (side: ScaledSide): number => (tau * side.gain[1]) / length(side.values[1]);
  const sameDirection = moving[0] && moving[1] && angle <= tau + turn(end) + turn(start);

  const C0 = coincide[0];
  const G1 = C0 && (coincide[1] || sameDirection);
  const C1 = C0 && coincide[1];
  const C2 = C1 && coincide[2];
  const G2 = G1 && (C2 || (sameDirection && sameCurvature(end, start, frame)));
  return {
    holds: Object.freeze({ C0, G1, C1, G2, C2 }),
    positionGap: gaps[0] * frame.size,
    velocityGap: gaps[1] * frame.size,
    accelerationGap: gaps[2] * frame.size,
    angle,
    coincide,
    moving,
    size: frame.size,
  };
}

/** Q(t), Q'(t), Q''(t) of a segment, in world units. */
export interface JointValues {
  readonly position: Vec2;
  readonly velocity: Vec2;
  readonly acceleration: Vec2;
}

/** Σ_r w_r·G_r. */
function combine(weights: readonly number[], geometry: GeometryVector): Vec2 {
  let [x, y] = [0, 0];
  geometry.forEach((row, r) => {
    x += (weights[r] ?? 0) * row[0];
    y += (weights[r] ?? 0) * row[1];
  });
  return vec2(x, y);
}

/** Q(t), Q'(t), Q''(t) of a segment in its own basis (for tables; verdicts use continuityAt). */
export function jointValues(segment: Segment, t: number): JointValues {
  const m = basis(segment.basis).matrix;
  return {
    position: combine(blendingValues(m, t), segment.geometry),
    velocity: combine(blendingDerivativeValues(m, t), segment.geometry),
    acceleration: combine(blendingSecondDerivativeValues(m, t), segment.geometry),
  };
}
