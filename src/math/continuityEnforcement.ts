/**
 * Making a level hold: b (same basis) with the fewest geometry rows moved, nearest the joint
 * first, so that the level and every level it implies hold where a ends. The targets are
 * worked out in the joint's frame (jointFrame.ts), the same frame continuityAt judges in, so
 * what this writes is judged continuous wherever the chain sits and however large it is.
 */
import { basis } from './basisMatrix.js';
import type { BasisId } from './basisMatrix.js';
import { constraint, constraintRow } from './constraint.js';
import type { ContinuityLevel } from './continuity.js';
import {
  continuityAt,
  effectiveTolerance,
  impliedLevels,
  jointValues,
  judgeJoint,
} from './continuity.js';
import {
  blendingDerivativeValues,
  blendingSecondDerivativeValues,
  blendingValues,
} from './blendingFunctions.js';
import { geometryFromMatrix } from './geometryVector.js';
import type { JointFrame, ScaledSide, Segment } from './jointFrame.js';
import { jointFrame, scaledSide } from './jointFrame.js';
import { entry, multiply } from './matrix.js';
import type { Matrix } from './matrix.js';
import { Rational } from './rational.js';
import { invertExact, multiplyExact, toNumbers } from './rationalMatrix.js';
import { add, dot, length, scale, sub, vec2 } from './vector.js';
import type { Vec2 } from './vector.js';

/**
 * A tangent shorter than this many tolerances (τ·W_1·L) gives b no direction to follow and no
 * speed to keep: b then matches a outright. A thousand times the test's own threshold, so a
 * tangent enforcement writes is never judged at the edge of "moving".
 */
export const DIRECTIONLESS_SPEED = 1e3;

/**
 * G2 keeps b's speed s only while the curvature it must match, κ·s², stays within this many
 * times the joint's own acceleration gain; a sharp bend taken fast would blow b's geometry up
 * past float precision, so b then takes a's speed instead.
 */
export const MAX_G2_ACCELERATION_GROWTH = 1e3;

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

/** Q' too short to follow or keep (see DIRECTIONLESS_SPEED); judged in the joint's frame. */
const directionless = (side: ScaledSide, frame: JointFrame): boolean =>
  length(side.values[1]) <= DIRECTIONLESS_SPEED * effectiveTolerance(frame) * side.gain[1];

/** One side's Q, Q', Q'' in world units and in the joint's frame. */
interface Side {
  readonly world: readonly [Vec2, Vec2, Vec2];
  readonly scaled: ScaledSide;
}

function side(segment: Segment, t: number, frame: JointFrame): Side {
  const v = jointValues(segment, t);
  return { world: [v.position, v.velocity, v.acceleration], scaled: scaledSide(segment, t, frame) };
}

/**
 * The values Q_b(0), Q_b'(0), Q_b''(0) must take for `level` (as many as it prescribes), in
 * world units: a's own values where they are matched outright, so a copy is exact; the frame
 * only decides which tangents are too short to have a direction.
 */
function jointTargets(
  level: ContinuityLevel,
  end: Side,
  start: Side,
  frame: JointFrame,
  keepOwnSpeed = true,
): Vec2[] {
  const exact = end.world.slice(0, conditionCount(level));
  if (level === 'C0' || level === 'C1' || level === 'C2') return exact;
  // Q_a'(1) ≈ 0 has no direction to follow: match it (and Q_a''(1)) outright; C1/C2 imply G1/G2.
  if (directionless(end.scaled, frame)) return exact;
  const [position, velocityEnd, accelerationEnd] = end.world;
  const speedEnd = length(velocityEnd);
  const direction = scale(velocityEnd, 1 / speedEnd);
  // b at rest has no speed of its own to keep: it borrows a's.
  let speed =
    !keepOwnSpeed || directionless(start.scaled, frame) ? speedEnd : length(start.world[1]);
  if (level === 'G1') return [position, scale(direction, speed)];
  // Equal curvature with Q_b' = λ·Q_a' needs the normal part of Q_b'' to be λ² times that of
  // Q_a''; the tangential part is free, so b keeps its own.
  const normalEnd = sub(accelerationEnd, scale(direction, dot(accelerationEnd, direction)));
  const tangentialStart = scale(direction, dot(start.world[2], direction));
  const gain = Math.max(end.scaled.gain[2], start.scaled.gain[2]);
  const growthLimit = MAX_G2_ACCELERATION_GROWTH * gain * frame.size;
  if ((speed / speedEnd) ** 2 * length(normalEnd) > growthLimit) speed = speedEnd;
  const ratio = speed / speedEnd;
  const tangent = scale(direction, speed);
  return [position, tangent, add(scale(normalEnd, ratio * ratio), tangentialStart)];
}

/**
 * b (same basis) with the fewest geometry rows moved, nearest the joint first, so that `level`
 * and every level it implies hold where a ends; G1/G2 keep b's own speed unless it is ≈ 0.
 * b itself when they hold already.
 */
export function enforceContinuity(level: ContinuityLevel, a: Segment, b: Segment): Segment {
  const frame = jointFrame(a, b);
  const end = side(a, 1, frame);
  const start = side(b, 0, frame);
  // A joint that already holds is left exactly as it is (a chain's walk stops at it).
  const report = judgeJoint(frame, end.scaled, start.scaled);
  if (impliedLevels(level).every((implied) => report.holds[implied])) return b;
  const own = solveRows(b, jointTargets(level, end, start, frame));
  if (level !== 'G1' && level !== 'G2') return own;
  // Keeping b's own speed can bend it so hard that b outgrows a and a's tangent, judged
  // against the joint's new size, no longer counts as moving; then b takes a's speed.
  const held = continuityAt(a, own).holds;
  if (impliedLevels(level).every((implied) => held[implied])) return own;
  return solveRows(b, jointTargets(level, end, start, frame, false));
}

/** b with the rows `targets` prescribe solved for outright (see enforcement()). */
function solveRows(b: Segment, targets: Vec2[]): Segment {
  const { rows, inverse } = enforcement(b.basis, targets.length);
  // W · G_rows = targets − (what the rows that stay contribute): the moved rows are solved
  // for outright, not nudged by a difference, so a target of 0 from rows of 0 comes out 0.
  const m = basis(b.basis).matrix;
  const weights = [blendingValues(m, 0), blendingDerivativeValues(m, 0)];
  weights.push(blendingSecondDerivativeValues(m, 0));
  const moved = new Set(rows);
  const rest: Matrix = targets.map((target, k) => {
    let [x, y] = target;
    b.geometry.forEach((row, r) => {
      if (moved.has(r)) return;
      const w = weights[k]?.[r] ?? 0;
      x -= w * row[0];
      y -= w * row[1];
    });
    return [x, y];
  });
  const solved = multiply(inverse, rest);
  const geometry: Vec2[] = b.geometry.map((row) => vec2(row[0], row[1]));
  rows.forEach((row, i) => {
    geometry[row] = vec2(entry(solved, i, 0) || 0, entry(solved, i, 1) || 0);
  });
  return { basis: b.basis, geometry: geometryFromMatrix(geometry) };
}
