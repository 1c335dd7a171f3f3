/**
 * Continuity where two segments join: the first ends at Q_a(1), the second starts at Q_b(0).
 * C0: points coincide; G1: velocities also share a direction; C1: velocities coincide;
 * G2: curvatures also agree; C2: accelerations coincide too ("What's C2?").
 */

import { Rational } from './rational';
import { constraint, constraintRow } from './constraint';
import { invertExact, multiplyExact, toNumbers } from './rationalMatrix';
import { basis } from './basisMatrix';
import type { BasisId } from './basisMatrix';
import {
  blendingDerivativeValues,
  blendingSecondDerivativeValues,
  blendingValues,
} from './blendingFunctions';
import { geometryFromMatrix } from './geometryVector';
import type { GeometryVector } from './geometryVector';
import { entry, multiply } from './matrix';
import type { Matrix } from './matrix';
import { add, cross, distance, dot, length, scale, sub, vec2 } from './vector';
import type { Vec2 } from './vector';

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

/** One segment of a piecewise curve, in its own basis. */
export interface Segment {
  readonly basis: BasisId;
  readonly geometry: GeometryVector;
}

/** Which levels hold at the joint, and by how much the joint's values miss each other. */
export interface JointReport {
  readonly holds: Readonly<Record<ContinuityLevel, boolean>>;
  /** |Q_b(0) - Q_a(1)|. */
  readonly positionGap: number;
  /** |Q_b'(0) - Q_a'(1)|. */
  readonly velocityGap: number;
  /** |Q_b''(0) - Q_a''(1)|. */
  readonly accelerationGap: number;
  /** Radians in [0, π] between Q_a'(1) and Q_b'(0); 0 when either is the zero vector. */
  readonly angle: number;
}

// Each tolerance is relative to the size of the terms a joint value is summed from (see
// JointValues.sizes), so geometry of any size, in any basis, compares alike: the float noise
// in Σ w_r·G_r is a few ε times Σ |w_r|·|G_r|, however much the terms cancel.
/** Points closer than this (× size) coincide: float noise, not a visible gap. */
export const POSITION_TOLERANCE = 1e-9;
/** Velocities closer than this (× size) coincide; a velocity shorter than this is zero. */
export const VELOCITY_TOLERANCE = 1e-9;
/** Accelerations closer than this (× size) coincide. */
export const ACCELERATION_TOLERANCE = 1e-9;
/** Tangent directions within this many radians (plus their velocities' noise) are the same. */
export const ANGLE_TOLERANCE = 1e-7;
/** Curvatures agree within this relative difference (or this / size when nearly straight), plus noise. */
export const CURVATURE_TOLERANCE = 1e-6;
/** Enforcement treats a tangent shorter than this (× size) as having no direction to keep. */
export const DEGENERATE_SPEED = 1e-3;
/**
 * G2 keeps b's speed s only while the curvature it must match, κ·s², stays within this many
 * times the joint's own acceleration sizes; a sharp bend taken fast would blow b's geometry up
 * past float precision, so b then takes a's speed instead.
 */
export const MAX_G2_ACCELERATION_GROWTH = 1e3;

/** Q(t), Q'(t), Q''(t) of a segment, with the sizes their tolerances scale by. */
export interface JointValues {
  readonly position: Vec2;
  readonly velocity: Vec2;
  readonly acceleration: Vec2;
  /** For Q, Q', Q'': 1 + Σ_r |B_r^(k)(t)|·|G_r|, the scale of each value's float noise. */
  readonly sizes: readonly [number, number, number];
}

/** Q^(k)(t) = Σ_r B_r^(k)(t)·G_r, and its size 1 + Σ_r |B_r^(k)(t)|·|G_r|. */
function weighted(weights: readonly number[], geometry: GeometryVector): [Vec2, number] {
  let [x, y, size] = [0, 0, 1];
  geometry.forEach((row, r) => {
    const w = weights[r] ?? 0;
    x += w * row[0];
    y += w * row[1];
    size += Math.abs(w) * Math.max(Math.abs(row[0]), Math.abs(row[1]));
  });
  return [vec2(x, y), size];
}

/** Q(t), Q'(t), Q''(t) of a segment in its own basis, with their sizes. */
export function jointValues(segment: Segment, t: number): JointValues {
  const m = basis(segment.basis).matrix;
  const [position, positionSize] = weighted(blendingValues(m, t), segment.geometry);
  const [velocity, velocitySize] = weighted(blendingDerivativeValues(m, t), segment.geometry);
  const [acceleration, accelerationSize] = weighted(
    blendingSecondDerivativeValues(m, t),
    segment.geometry,
  );
  return {
    position,
    velocity,
    acceleration,
    sizes: [positionSize, velocitySize, accelerationSize],
  };
}

/** Signed curvature κ = (Q' × Q'') / |Q'|^3. */
function curvature(values: JointValues): number {
  return cross(values.velocity, values.acceleration) / length(values.velocity) ** 3;
}

/** Which of C0, G1, C1, G2, C2 hold where a ends and b begins. */
export function continuityAt(a: Segment, b: Segment): JointReport {
  const end = jointValues(a, 1);
  const start = jointValues(b, 0);
  const size = (k: 0 | 1 | 2) => Math.max(end.sizes[k], start.sizes[k]);
  const positionGap = distance(end.position, start.position);
  const velocityGap = distance(end.velocity, start.velocity);
  const accelerationGap = distance(end.acceleration, start.acceleration);
  const angle = Math.atan2(
    Math.abs(cross(end.velocity, start.velocity)),
    dot(end.velocity, start.velocity),
  );

  const speedEnd = length(end.velocity);
  const speedStart = length(start.velocity);
  const moving =
    speedEnd > VELOCITY_TOLERANCE * end.sizes[1] &&
    speedStart > VELOCITY_TOLERANCE * start.sizes[1];
  const positionsCoincide = positionGap <= POSITION_TOLERANCE * size(0);
  const velocitiesCoincide = velocityGap <= VELOCITY_TOLERANCE * size(1);
  const accelerationsCoincide = accelerationGap <= ACCELERATION_TOLERANCE * size(2);
  // A direction is only as good as its velocity: noise δv turns it by about δv/|v|.
  const angleNoise = (values: JointValues, speed: number) =>
    (VELOCITY_TOLERANCE * values.sizes[1]) / speed;
  const sameDirection =
    moving && angle <= ANGLE_TOLERANCE + angleNoise(end, speedEnd) + angleNoise(start, speedStart);
  const curvatureEnd = moving ? curvature(end) : 0;
  const curvatureStart = moving ? curvature(start) : 0;
  // κ = (Q' × Q'')/|Q'|^3 amplifies noise in Q'' by 1/|Q'|^2 and in Q' by about 3|Q''|/|Q'|^3.
  const curvatureNoise = (values: JointValues, speed: number) =>
    (ACCELERATION_TOLERANCE * values.sizes[2]) / speed ** 2 +
    (3 * length(values.acceleration) * VELOCITY_TOLERANCE * values.sizes[1]) / speed ** 3;
  const sameCurvature =
    sameDirection &&
    Math.abs(curvatureEnd - curvatureStart) <=
      CURVATURE_TOLERANCE *
        Math.max(Math.abs(curvatureEnd), Math.abs(curvatureStart), 1 / size(0)) +
        curvatureNoise(end, speedEnd) +
        curvatureNoise(start, speedStart);

  const C0 = positionsCoincide;
  const G1 = C0 && (velocitiesCoincide || sameDirection);
  const C1 = C0 && velocitiesCoincide;
  const C2 = C1 && accelerationsCoincide;
  const G2 = G1 && (C2 || sameCurvature);
  return {
    holds: Object.freeze({ C0, G1, C1, G2, C2 }),
    positionGap,
    velocityGap,
    accelerationGap,
    angle,
  };
}

/** How many joint values a level prescribes: position; + velocity; + acceleration. */
function conditionCount(level: ContinuityLevel): number {
  return level === 'C0' ? 1 : level === 'G1' || level === 'C1' ? 2 : 3;
}

/** For each basis, its rows from nearest the joint (t = 0) outwards: moved in this order. */
const JOINT_ROW_PREFERENCE: Readonly<Record<BasisId, readonly number[]>> = {
  hermite: [0, 2, 3, 1], // P1, R1, then R4 before P4 so the far end point stays put
  bezier: [0, 1, 2, 3], // P1, P2, P3, P4
  'catmull-rom': [1, 0, 2, 3], // P2 (the joint), P1 (only shapes the start), P3, P4
  bspline: [1, 0, 2, 3], // P2 (weight 4/6 at the joint), P1, P3, P4 (no influence at t = 0)
};

/** The k-element index subsets of 0..count-1 in lexicographic order. */
function subsets(count: number, k: number, start = 0): number[][] {
  if (k === 0) return [[]];
  const result: number[][] = [];
  for (let i = start; i <= count - k; i++) {
    for (const rest of subsets(count, k - 1, i + 1)) result.push([i, ...rest]);
  }
  return result;
}

interface Enforcement {
  /** The rows of b's geometry that move, in the order of `inverse`'s rows. */
  readonly rows: readonly number[];
  /** W^-1 where W[k][i] is the weight of rows[i] in Q_b^(k)(0). */
  readonly inverse: Matrix;
}

const enforcementMemo = new Map<string, Enforcement>();

/**
 * The fewest rows, nearest the joint first, that can set Q(0), … , Q^(k)(0): the first subset
 * (in preference order) whose weights T^(j)(0)·M form an invertible system.
 */
function enforcement(basisId: BasisId, conditions: number): Enforcement {
  const key = `${basisId}/${conditions}`;
  const memo = enforcementMemo.get(key);
  if (memo !== undefined) return memo;
  const m = basis(basisId).exact;
  const weights = ([0, 1, 2] as const)
    .slice(0, conditions)
    .map((k) => multiplyExact([constraintRow(constraint(k, Rational.ZERO))], m)[0] ?? []);
  const preference = JOINT_ROW_PREFERENCE[basisId];
  for (const subset of subsets(preference.length, conditions)) {
    const rows = subset.map((i) => preference[i] ?? 0);
    const system = weights.map((w) => rows.map((row) => w[row] ?? Rational.ZERO));
    const solved = invertExact(system);
    if (solved.kind === 'inverse') {
      const found = { rows: Object.freeze(rows), inverse: toNumbers(solved.inverse) };
      enforcementMemo.set(key, found);
      return found;
    }
  }
  throw new Error(`no rows of the ${basisId} geometry control Q^(${conditions - 1})(0)`);
}

/** The rows of b's geometry (0-based, basis order) that enforceContinuity moves for `level`. */
export function enforcedRows(level: ContinuityLevel, basisId: BasisId): readonly number[] {
  return enforcement(basisId, conditionCount(level)).rows;
}

/** The values Q_b(0), Q_b'(0), Q_b''(0) must take for `level` (as many as it prescribes). */
function jointTargets(level: ContinuityLevel, end: JointValues, start: JointValues): Vec2[] {
  const exact = [end.position, end.velocity, end.acceleration].slice(0, conditionCount(level));
  if (level === 'C0' || level === 'C1' || level === 'C2') return exact;
  const speedEnd = length(end.velocity);
  // Q_a'(1) ≈ 0 has no direction to follow: match it (and Q_a''(1)) outright; C1/C2 imply G1/G2.
  if (speedEnd <= DEGENERATE_SPEED * end.sizes[1]) return exact;
  const direction = scale(end.velocity, 1 / speedEnd);
  const speedStart = length(start.velocity);
  // b at rest has no speed of its own to keep: it borrows a's.
  let speed = speedStart > DEGENERATE_SPEED * start.sizes[1] ? speedStart : speedEnd;
  if (level === 'G1') return [end.position, scale(direction, speed)];
  // Equal curvature with Q_b' = λ·Q_a' needs the normal part of Q_b'' to be λ² times that of
  // Q_a''; the tangential part is free, so b keeps its own.
  const normalEnd = sub(end.acceleration, scale(direction, dot(end.acceleration, direction)));
  const tangentialStart = scale(direction, dot(start.acceleration, direction));
  const growthLimit = MAX_G2_ACCELERATION_GROWTH * Math.max(end.sizes[2], start.sizes[2]);
  if ((speed / speedEnd) ** 2 * length(normalEnd) > growthLimit) speed = speedEnd;
  const ratio = speed / speedEnd;
  const tangent = scale(direction, speed);
  return [end.position, tangent, add(scale(normalEnd, ratio * ratio), tangentialStart)];
}

/**
 * b (same basis) with the fewest geometry rows moved, nearest the joint first, so that `level`
 * and every level it implies hold where a ends; G1/G2 keep b's own speed unless it is ≈ 0.
 */
export function enforceContinuity(level: ContinuityLevel, a: Segment, b: Segment): Segment {
  const end = jointValues(a, 1);
  const start = jointValues(b, 0);
  const targets = jointTargets(level, end, start);
  const current = [start.position, start.velocity, start.acceleration];
  const misses: Matrix = targets.map((target, k) => sub(target, current[k] ?? target));
  const { rows, inverse } = enforcement(b.basis, targets.length);
  // W · ΔG_rows = misses: moving only these rows by ΔG closes every gap at once.
  const moves = multiply(inverse, misses);
  const geometry: Vec2[] = b.geometry.map((row) => vec2(row[0], row[1]));
  rows.forEach((row, i) => {
    const old = geometry[row] ?? vec2(0, 0);
    geometry[row] = add(old, vec2(entry(moves, i, 0), entry(moves, i, 1)));
  });
  return { basis: b.basis, geometry: geometryFromMatrix(geometry) };
}
