/**
 * matching: drag the handles until the curve matches a target drawn faintly, in any basis.
 * Nothing is typed: the score is the largest distance between the two curves (as point
 * sets, sampled densely), passed when it is within a few percent of the target's size.
 */

import type { BasisId, GeometryVector, RationalMatrix } from '../../math';
import {
  BASIS_IDS,
  basis,
  blendingValues,
  coefficients,
  formatDecimal,
  geometryMatrix,
  sampleCurve,
} from '../../math';
import type { Random } from '../random';
import type { Exercise, MatchPart } from '../types';
import { geometryOf, integerMatrix, rowsParam } from '../exact';
import { drawUntil, liveLabel } from '../draw';
import { labelColumnTex, matrixTex } from '../tex';

/** Samples along each curve for the score: 200 pieces, finer than any screen shows. */
export const MATCH_SAMPLES = 201;

/** The pass threshold, as a fraction of the target's size (its bounding box's diagonal). */
export const MATCH_TOLERANCE = 0.03;

/** Q(t) at MATCH_SAMPLES evenly spaced t, as x0, y0, x1, y1, … */
export function sampleMatchCurve(
  basisId: BasisId,
  g: GeometryVector,
  samples = MATCH_SAMPLES,
): Float64Array {
  return sampleCurve(
    coefficients(basis(basisId).matrix, geometryMatrix(g)),
    new Float64Array(2 * samples),
  );
}

/** Distance from (px, py) to the segment (ax, ay)–(bx, by). */
function segmentDistance(
  px: number,
  py: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
): number {
  const dx = bx - ax;
  const dy = by - ay;
  const lengthSquared = dx * dx + dy * dy;
  const s =
    lengthSquared === 0
      ? 0
      : Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / lengthSquared));
  return Math.hypot(px - (ax + s * dx), py - (ay + s * dy));
}

const gcd = (a: number, b: number): number => (b === 0 ? a : gcd(b, a % b));

/** A step through 0 … n − 1 that visits every index once, about n·0.618 (golden ratio). */
function coprimeStride(n: number): number {
  let stride = Math.max(1, Math.round(n * 0.618));
  while (gcd(stride, n) !== 1) stride++;
  return stride;
}

/**
 * The sample of `from` farthest from the polyline `to`, and its distance: max over samples of
 * the min over segments. A sample with some segment nearer than the largest distance found so
 * far cannot raise it, so its scan stops there; scanning outwards from the segment at the same t
 * (where a nearly matched curve is nearest) makes most scans stop after a few segments.
 */
function farthest(from: Float64Array, to: Float64Array): { index: number; distance: number } {
  let best = { index: 0, distance: -1 };
  const segments = to.length / 2 - 1;
  const distanceTo = (px: number, py: number, j: number): number =>
    segments < 1
      ? Math.hypot(px - to[0]!, py - to[1]!)
      : segmentDistance(px, py, to[2 * j]!, to[2 * j + 1]!, to[2 * j + 2]!, to[2 * j + 3]!);
  const count = from.length / 2;
  const stride = coprimeStride(count);
  for (let k = 0; k < count; k++) {
    // A scrambled order: the largest distance is then found early, and more scans stop short.
    const i = (k * stride) % count;
    const [px, py] = [from[2 * i]!, from[2 * i + 1]!];
    // Outwards from the segment at the same t: near, near − 1, near + 1, near − 2, …
    const near = Math.min(i, Math.max(0, segments - 1));
    let nearest = distanceTo(px, py, near);
    for (let step = 1; step < 2 * segments && nearest > best.distance; step++) {
      const j = near + (step % 2 === 1 ? -(step + 1) / 2 : step / 2);
      if (j >= 0 && j < segments) nearest = Math.min(nearest, distanceTo(px, py, j));
    }
    if (nearest > best.distance) best = { index: i, distance: nearest };
  }
  return { index: best.index, distance: Math.max(0, best.distance) };
}

export interface MatchScore {
  /** The largest distance between the curves (symmetric: from either curve to the other). */
  readonly distance: number;
  readonly threshold: number;
  readonly passed: boolean;
  /** Where it is largest: the t of the farthest sample (on either curve). */
  readonly worstT: number;
}

/** How far the curve of `g` is from the target. */
export function scoreMatch(part: MatchPart, g: GeometryVector): MatchScore {
  const target = sampleMatchCurve(part.basis, part.target);
  const mine = sampleMatchCurve(part.basis, g);
  const a = farthest(target, mine);
  const b = farthest(mine, target);
  const worst = a.distance >= b.distance ? a : b;
  const distance = Math.max(a.distance, b.distance);
  return {
    distance,
    threshold: part.threshold,
    passed: Number.isFinite(distance) && distance <= part.threshold,
    worstT: worst.index / (MATCH_SAMPLES - 1),
  };
}

/** A hint for the current curve: where the curves are furthest apart, and which handle to move. */
export function matchHint(part: MatchPart, g: GeometryVector): string {
  const score = scoreMatch(part, g);
  if (score.passed) {
    return `It matches: the curves are at most ${formatDecimal(score.distance)} apart (within ${formatDecimal(score.threshold)}).`;
  }
  // The row whose error weighs most at the worst t: |B_j(t)|·|G_j − target_j|.
  const weights = blendingValues(basis(part.basis).matrix, score.worstT);
  let row = 0;
  let most = -1;
  g.forEach((p, j) => {
    const q = part.target[j as 0];
    const effect = Math.abs(weights[j] ?? 0) * Math.hypot(p[0] - q[0], p[1] - q[1]);
    if (effect > most) [row, most] = [j, effect];
  });
  const label = basis(part.basis).labels[row as 0];
  return `The curves are furthest apart near t = ${formatDecimal(score.worstT)} (${formatDecimal(score.distance)} apart; within ${formatDecimal(score.threshold)} passes). Try moving ${label}.`;
}

/** The segment's name in a sentence, after "a" or "your". */
const NAMES: Readonly<Record<BasisId, string>> = {
  hermite: 'Hermite segment',
  bezier: 'Bezier segment',
  'catmull-rom': 'Catmull-Rom segment',
  bspline: 'uniform B-spline segment',
};

const HINTS: Readonly<Record<BasisId, string>> = {
  hermite:
    'Put $P_1$ and $P_4$ on the ends of the target first. Then $R_1$ and $R_4$: each sets the direction the curve leaves or arrives in, and the longer it is, the further the curve follows it.',
  bezier:
    'The curve starts at $P_1$ and ends at $P_4$: put those on the ends of the target first. $P_2$ and $P_3$ pull the curve towards them; it passes through neither.',
  'catmull-rom':
    'A Catmull-Rom segment runs from $P_2$ to $P_3$: put those on the ends of the target first. $P_1$ and $P_4$ only set the tangents there, $(P_3 - P_1)/2$ at the start and $(P_4 - P_2)/2$ at the end.',
  bspline:
    'A B-spline segment passes through none of its points: it starts at $(P_1 + 4P_2 + P_3)/6$ and ends at $(P_2 + 4P_3 + P_4)/6$. Move $P_2$ and $P_3$ to move the ends, $P_1$ and $P_4$ to bend them.',
};

/** The target's size: the diagonal of its curve's bounding box. */
function curveSize(basisId: BasisId, g: GeometryVector): number {
  const s = sampleMatchCurve(basisId, g);
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let i = 0; i < s.length; i += 2) {
    [x0, x1] = [Math.min(x0, s[i]!), Math.max(x1, s[i]!)];
    [y0, y1] = [Math.min(y0, s[i + 1]!), Math.max(y1, s[i + 1]!)];
  }
  return Math.hypot(x1 - x0, y1 - y0);
}

/** The pass threshold for a target (world units). */
export function matchThreshold(basisId: BasisId, target: GeometryVector): number {
  return Math.max(0.05, MATCH_TOLERANCE * curveSize(basisId, target));
}

function drawTarget(random: Random, basisId: BasisId): number[][] {
  const point = (): number[] => [random.int(0, 8), random.int(0, 8)];
  const tangent = (): number[] => [random.nonZero(-9, 9), random.int(-9, 9)];
  return basisId === 'hermite'
    ? [point(), point(), tangent(), tangent()]
    : [point(), point(), point(), point()];
}

interface Proposal {
  readonly basis: BasisId;
  readonly target: RationalMatrix;
  readonly start: RationalMatrix;
}

function propose(random: Random): Proposal | undefined {
  const basisId = random.pick(BASIS_IDS);
  const target = drawTarget(random, basisId);
  const targetG = geometryOf(integerMatrix(target));
  if (curveSize(basisId, targetG) < 4) return undefined;
  // Every handle moved off the target by a few units (tangents by more), at least two of them.
  const moved = target.map((p, j) => {
    const reach = basisId === 'hermite' && j >= 2 ? 4 : 3;
    return [p[0]! + random.int(-reach, reach), p[1]! + random.int(-reach, reach)];
  });
  const changed = moved.filter((p, j) => p[0] !== target[j]![0] || p[1] !== target[j]![1]).length;
  if (changed < 2) return undefined;
  const part = {
    basis: basisId,
    target: targetG,
    threshold: matchThreshold(basisId, targetG),
  } as MatchPart;
  const start = integerMatrix(moved);
  if (scoreMatch(part, geometryOf(start)).distance < 5 * part.threshold) return undefined;
  return { basis: basisId, target: integerMatrix(target), start };
}

export function matchingExercise(random: Random, seed: number): Exercise {
  const {
    basis: basisId,
    target,
    start,
  } = drawUntil(random, propose, () => ({
    basis: 'bezier' as const,
    target: integerMatrix([
      [0, 0],
      [1, 3],
      [4, 3],
      [5, 0],
    ]),
    start: integerMatrix([
      [0, 1],
      [2, 1],
      [3, 1],
      [5, 1],
    ]),
  }));
  const b = basis(basisId);
  const targetG = geometryOf(target);
  const gTex = `\\mathbf{G}_{${b.symbol}} = ${labelColumnTex(b.labels)} = ${matrixTex(target)}`;
  const part: MatchPart = {
    kind: 'match',
    id: 'match',
    prompt: `Drag the handles until your ${NAMES[basisId]} lies on the faint target curve.`,
    basis: basisId,
    target: targetG,
    start: geometryOf(start),
    threshold: matchThreshold(basisId, targetG),
    hint: HINTS[basisId],
    answerTex: gTex,
  };
  return {
    kind: 'matching',
    seed,
    title: `Match the curve (${b.name})`,
    prompt: `A ${NAMES[basisId]} is drawn faintly. Move the handles of your own ${NAMES[basisId]} until the two curves coincide: it passes when they are nowhere more than ${formatDecimal(part.threshold)} apart.`,
    givens: [],
    parts: [part],
    solution: {
      steps: [
        { text: HINTS[basisId] },
        { text: `The target's geometry vector — put each handle there:`, tex: gTex },
      ],
      answerTex: gTex,
    },
    live: {
      scene: 'lab',
      params: { scene: 'lab', basis: basisId, g: rowsParam(target), t: '0.5' },
      label: liveLabel('lab'),
    },
    data: { kind: 'matching', basis: basisId, target, start },
  };
}
