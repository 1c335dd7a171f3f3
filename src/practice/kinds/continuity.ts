/**
 * continuity: two Bezier segments joined where the first ends (Q1(1) = P4) and the second
 * begins (Q2(0) = P5). Either "which of C0, G1, C1, C2 hold?", or "place P6 (and P7) so that
 * the joint is C1 (C2)".
 *
 * The verdicts are exact: the geometry is integer, so Q, Q', Q'' at the joint are computed
 * as rationals (T^(k)·M_b·G) and compared for equality, and G1's "same direction" is
 * Q2'(0) = λ·Q1'(1) with λ > 0, i.e. a zero cross product and a positive dot product. (The
 * math core's continuityAt judges in floats with a tolerance, for dragged geometry; the
 * tests check it agrees on every exercise.)
 */

import type { Rational, RationalMatrix } from '../../math';
import { basis } from '../../math';
import type { Random } from '../random';
import type { Exercise, Part, Step } from '../types';
import { R, allFriendly, integerMatrix, powerRow, rowTimes, rowsParam, samePoint } from '../exact';
import { drawUntil, liveLabel } from '../draw';
import { answerTexOf, choicePart, gridPart, pointLabels, xyLabel } from '../parts';
import { labelColumnTex, levelTex, matrixTex, pointTex, smallTex } from '../tex';

/** The lecture's levels at a joint, weakest first. */
export const JOINT_LEVELS = ['C0', 'G1', 'C1', 'C2'] as const;
export type JointLevel = (typeof JOINT_LEVELS)[number];

/** Q^(k) of a Bezier segment at t, exactly. */
function derivativeAt(g: RationalMatrix, k: 0 | 1 | 2, t: Rational): readonly Rational[] {
  return rowTimes(rowTimes(powerRow(k, t), basis('bezier').exact), g);
}

export interface ExactJoint {
  /** Q1(1), Q1'(1), Q1''(1) and Q2(0), Q2'(0), Q2''(0). */
  readonly end: readonly (readonly Rational[])[];
  readonly start: readonly (readonly Rational[])[];
  readonly holds: Readonly<Record<JointLevel, boolean>>;
}

const cross = (a: readonly Rational[], b: readonly Rational[]): Rational =>
  a[0]!.mul(b[1]!).sub(a[1]!.mul(b[0]!));
const dot = (a: readonly Rational[], b: readonly Rational[]): Rational =>
  a[0]!.mul(b[0]!).add(a[1]!.mul(b[1]!));
const isZero = (a: readonly Rational[]): boolean => a.every((x) => x.isZero());

/** b = λ·a with λ > 0 (both non-zero). */
export function sameDirection(a: readonly Rational[], b: readonly Rational[]): boolean {
  return !isZero(a) && !isZero(b) && cross(a, b).isZero() && dot(a, b).sign() > 0;
}

/** Which of C0, G1, C1, C2 hold where `first` ends and `second` begins, exactly. */
export function exactJoint(first: RationalMatrix, second: RationalMatrix): ExactJoint {
  const ks = [0, 1, 2] as const;
  const end = ks.map((k) => derivativeAt(first, k, R(1)));
  const start = ks.map((k) => derivativeAt(second, k, R(0)));
  const equal = ks.map((k) => samePoint(end[k]!, start[k]!));
  const C0 = equal[0]!;
  const C1 = C0 && equal[1]!;
  const G1 = C0 && (equal[1]! || sameDirection(end[1]!, start[1]!));
  const C2 = C1 && equal[2]!;
  return { end, start, holds: { C0, G1, C1, C2 } };
}

const point = (random: Random, x0: number, x1: number, y0: number, y1: number): number[] => [
  random.int(x0, x1),
  random.int(y0, y1),
];

const gcd = (a: number, b: number): number => (b === 0 ? Math.abs(a) : gcd(b, a % b));

/** The strongest level the pattern asks to hold ('none': not even C0). */
type Pattern = 'none' | JointLevel;

/** P5 … P8 for a first segment and a wanted pattern of verdicts. */
function secondSegment(random: Random, first: number[][], pattern: Pattern): number[][] {
  const [, p2, p3, p4] = first as [number[], number[], number[], number[]];
  const d = [p4[0]! - p3[0]!, p4[1]! - p3[1]!];
  const p5 =
    pattern === 'none' ? [p4[0]! + random.nonZero(-2, 2), p4[1]! + random.int(-2, 2)] : [...p4];
  const free = (): number[] => point(random, p4[0]!, p4[0]! + 6, 0, 6);
  let p6: number[];
  if (pattern === 'none') {
    // Half the time the velocities match: C1 still fails, since it needs C0 first.
    p6 = random.chance(1, 2) ? [p5[0]! + d[0]!, p5[1]! + d[1]!] : free();
  } else if (pattern === 'C0') {
    // A reversed tangent (a cusp) now and then; otherwise any other direction.
    const v = random.chance(1, 3) ? [-d[0]!, -d[1]!] : [random.int(-3, 4), random.int(-3, 3)];
    p6 = [p5[0]! + v[0]!, p5[1]! + v[1]!];
  } else if (pattern === 'G1') {
    const g = gcd(d[0]!, d[1]!);
    const choices = Array.from({ length: 2 * g + 1 }, (_, k) => k + 1).filter((k) => k !== g);
    const k = random.pick(choices);
    p6 = [p5[0]! + (d[0]! / g) * k, p5[1]! + (d[1]! / g) * k];
  } else {
    p6 = [p5[0]! + d[0]!, p5[1]! + d[1]!];
  }
  // C2: P7 − 2P6 + P5 = P4 − 2P3 + P2.
  const forced = [0, 1].map((j) => p4[j]! - 2 * p3[j]! + p2[j]! + 2 * p6[j]! - p5[j]!);
  const p7 = pattern === 'C2' ? forced : free();
  return [p5, p6, p7, free()];
}

/** Keeps the picture readable: no coordinate beyond ±20. */
const small = (...segments: number[][][]): boolean =>
  segments.every((g) => g.every((p) => p.every((x) => Math.abs(x) <= 20)));

/** Segment 1, left of the joint, with P3 ≠ P4 so that it arrives with a direction. */
function drawFirst(random: Random): number[][] | undefined {
  const first = [
    point(random, 0, 2, 0, 6),
    point(random, 0, 4, 0, 6),
    point(random, 2, 5, 0, 6),
    point(random, 4, 6, 0, 6),
  ];
  const [p3, p4] = [first[2]!, first[3]!];
  return p3[0] === p4[0] && p3[1] === p4[1] ? undefined : first;
}

const PATTERN_HOLDS: Readonly<Record<Pattern, readonly JointLevel[]>> = {
  none: [],
  C0: ['C0'],
  G1: ['C0', 'G1'],
  C1: ['C0', 'G1', 'C1'],
  C2: ['C0', 'G1', 'C1', 'C2'],
};

function proposeLevels(
  random: Random,
): { first: RationalMatrix; second: RationalMatrix } | undefined {
  const pattern = random.pick(['none', 'C0', 'G1', 'C1', 'C2'] as const);
  const first = drawFirst(random);
  if (first === undefined) return undefined;
  const second = secondSegment(random, first, pattern);
  if (!small(first, second)) return undefined;
  const a = integerMatrix(first);
  const b = integerMatrix(second);
  const joint = exactJoint(a, b);
  // Velocities that vanish at the joint have no direction: leave them out of the question.
  if (isZero(joint.end[1]!) || isZero(joint.start[1]!)) return undefined;
  const holds = JOINT_LEVELS.filter((level) => joint.holds[level]);
  // The pattern's verdicts, exactly (a random P6 or P7 may happen to land on another).
  if (holds.join() !== PATTERN_HOLDS[pattern].join()) return undefined;
  return { first: a, second: b };
}

function proposePlace(
  random: Random,
): { level: 'C1' | 'C2'; first: RationalMatrix; second: RationalMatrix } | undefined {
  const level = random.pick(['C1', 'C2'] as const);
  const first = drawFirst(random);
  if (first === undefined) return undefined;
  const second = secondSegment(random, first, level);
  if (!small(first, second)) return undefined;
  const a = integerMatrix(first);
  const b = integerMatrix(second);
  // A C1 question whose free P7 happens to make the joint C2 would show more than it asks.
  if (level === 'C1' && exactJoint(a, b).holds.C2) return undefined;
  return allFriendly(a, b) ? { level, first: a, second: b } : undefined;
}

const FIRST = ['P1', 'P2', 'P3', 'P4'];
const SECOND = ['P5', 'P6', 'P7', 'P8'];

const segmentTex = (name: string, labels: readonly string[], g: RationalMatrix): string =>
  `\\mathbf{G}^{(${name})}_b = ${labelColumnTex(labels)} = ${matrixTex(g)}`;

const LEVEL_LABELS: Readonly<Record<JointLevel, string>> = {
  C0: '$C^0$: the points coincide',
  G1: '$G^1$: the points coincide, the velocities have the same direction',
  C1: '$C^1$: the points and the velocities coincide',
  C2: '$C^2$: the points, the velocities and the accelerations coincide',
};

const at = (g: RationalMatrix, i: number): readonly Rational[] => g[i] ?? [R(0), R(0)];

function velocityVerdict(joint: ExactJoint): string {
  const [a, b] = [joint.end[1]!, joint.start[1]!];
  const c0 = joint.holds.C0;
  if (samePoint(a, b))
    return c0
      ? 'They coincide: $C^1$ holds, and so does $G^1$.'
      : 'They coincide — but without $C^0$ neither $G^1$ nor $C^1$ holds.';
  if (sameDirection(a, b)) {
    const lambda = b[0]!.isZero() ? b[1]!.div(a[1]!) : b[0]!.div(a[0]!);
    return c0
      ? `$\\mathbf{Q}_2'(0) = ${smallTex(lambda)}\\,\\mathbf{Q}_1'(1)$: the same direction with another length, so $G^1$ holds and $C^1$ does not.`
      : `They have the same direction — but without $C^0$ neither $G^1$ nor $C^1$ holds.`;
  }
  if (cross(a, b).isZero())
    return 'They point in opposite directions (the path turns back on itself): neither $G^1$ nor $C^1$ holds.';
  return 'They point in different directions: neither $G^1$ nor $C^1$ holds.';
}

function accelerationVerdict(equal: boolean, c1: boolean): string {
  if (equal)
    return c1 ? 'They coincide too: $C^2$ holds.' : 'They coincide, but $C^2$ needs $C^1$ as well.';
  return c1 ? 'They differ: $C^2$ fails.' : 'They differ ($C^2$ fails in any case).';
}

function levelsSteps(
  first: RationalMatrix,
  second: RationalMatrix,
  joint: ExactJoint,
  holds: readonly JointLevel[],
): Step[] {
  const [e, s] = [joint.end, joint.start];
  const eq = (k: number): boolean => samePoint(e[k]!, s[k]!);
  const steps: Step[] = [
    {
      text: `Segment 1 ends at $\\mathbf{Q}_1(1) = P_4$ and segment 2 begins at $\\mathbf{Q}_2(0) = P_5$. ${eq(0) ? 'They coincide: $C^0$ holds.' : 'They differ: $C^0$ fails, and with it every other level (each includes $C^0$).'}`,
      tex: `P_4 = ${pointTex(at(first, 3))},\\quad P_5 = ${pointTex(at(second, 0))}`,
    },
    {
      text: `The velocities at the joint are $\\mathbf{Q}_1'(1) = 3(P_4 - P_3)$ and $\\mathbf{Q}_2'(0) = 3(P_6 - P_5)$. ${velocityVerdict(joint)}`,
      tex: `\\mathbf{Q}_1'(1) = 3\\,(${pointTex(at(first, 3))} - ${pointTex(at(first, 2))}) = ${pointTex(e[1]!)},\\quad \\mathbf{Q}_2'(0) = 3\\,(${pointTex(at(second, 1))} - ${pointTex(at(second, 0))}) = ${pointTex(s[1]!)}`,
    },
    {
      text: `The accelerations are $\\mathbf{Q}_1''(1) = 6(P_4 - 2P_3 + P_2)$ and $\\mathbf{Q}_2''(0) = 6(P_7 - 2P_6 + P_5)$. ${accelerationVerdict(eq(2), joint.holds.C1)}`,
      tex: `\\mathbf{Q}_1''(1) = ${pointTex(e[2]!)},\\quad \\mathbf{Q}_2''(0) = ${pointTex(s[2]!)}`,
    },
  ];
  steps.push({
    text:
      holds.length === 0
        ? 'So none of the levels holds at this joint.'
        : `So ${holds.map((l) => `$${levelTex(l)}$`).join(', ')} ${holds.length === 1 ? 'holds' : 'hold'}${
            holds.length < 4
              ? `, and ${JOINT_LEVELS.filter((l) => !holds.includes(l))
                  .map((l) => `$${levelTex(l)}$`)
                  .join(', ')} not`
              : ''
          }.`,
  });
  return steps;
}

function levelsExercise(first: RationalMatrix, second: RationalMatrix, seed: number): Exercise {
  const joint = exactJoint(first, second);
  const holds = JOINT_LEVELS.filter((level) => joint.holds[level]);
  const parts: Part[] = [
    choicePart({
      id: 'levels',
      prompt: 'Which levels of continuity hold at the joint? Choose every one that holds.',
      multiple: true,
      options: [
        ...JOINT_LEVELS.map((id) => ({ id, label: LEVEL_LABELS[id] })),
        { id: 'none', label: 'None of them', exclusive: true },
      ],
      answer: holds.length === 0 ? ['none'] : holds,
      answerTex: holds.length === 0 ? '\\text{none}' : holds.map(levelTex).join(',\\ '),
    }),
  ];
  return {
    kind: 'continuity',
    seed,
    title: 'Continuity at a joint',
    prompt:
      'Two Bezier segments, $P_1 \\ldots P_4$ and $P_5 \\ldots P_8$, are drawn one after the other: segment 1 ends where $t = 1$, segment 2 begins where $t = 0$. Which of $C^0$, $G^1$, $C^1$, $C^2$ hold where they meet?',
    givens: [
      { name: 'G1', tex: segmentTex('1', FIRST, first) },
      { name: 'G2', tex: segmentTex('2', SECOND, second) },
    ],
    parts,
    solution: { steps: levelsSteps(first, second, joint, holds), answerTex: answerTexOf(parts) },
    live: {
      scene: 'continuity',
      params: {
        scene: 'continuity',
        level: 'none',
        basis: 'bezier',
        g: `${rowsParam(first)}|${rowsParam(second)}`,
        t: '1',
      },
      label: liveLabel('continuity'),
    },
    data: { kind: 'continuity', question: 'levels', first, second },
  };
}

function placeExercise(
  level: 'C1' | 'C2',
  first: RationalMatrix,
  second: RationalMatrix,
  seed: number,
): Exercise {
  const [p2, p3, p4] = [at(first, 1), at(first, 2), at(first, 3)];
  const [p5, p6, p7] = [at(second, 0), at(second, 1), at(second, 2)];
  const names = level === 'C1' ? ['P6'] : ['P6', 'P7'];
  const answers = level === 'C1' ? [p6] : [p6, p7];
  const parts = [
    gridPart({
      id: 'P',
      prompt: level === 'C1' ? 'The point $P_6$:' : 'The points $P_6$ and $P_7$:',
      lhsTex: level === 'C1' ? 'P_6 =' : `${labelColumnTex(names)} =`,
      rowLabels: names,
      columnLabels: ['x', 'y'],
      answers,
      label: level === 'C1' ? xyLabel('P6') : pointLabels(names),
    }),
  ];
  const steps: Step[] = [
    {
      text: '$C^1$ needs $C^0$ — given: $P_5 = P_4$ — and equal velocities, $3(P_6 - P_5) = 3(P_4 - P_3)$:',
      tex: `P_6 = P_5 + (P_4 - P_3) = ${pointTex(p5)} + (${pointTex(p4)} - ${pointTex(p3)}) = ${pointTex(p6)}`,
    },
  ];
  if (level === 'C1') {
    steps.push({
      text: 'So $P_4$ is the midpoint of $P_3$ and $P_6$: the control polygon runs straight through the joint, with legs of equal length.',
    });
  } else {
    steps.push({
      text: '$C^2$ also needs equal accelerations, $6(P_7 - 2P_6 + P_5) = 6(P_4 - 2P_3 + P_2)$:',
      tex: `P_7 = P_2 - 2P_3 + P_4 + 2P_6 - P_5 = ${pointTex(p2)} - 2\\,${pointTex(p3)} + ${pointTex(p4)} + 2\\,${pointTex(p6)} - ${pointTex(p5)} = ${pointTex(p7)}`,
    });
  }
  return {
    kind: 'continuity',
    seed,
    title: level === 'C1' ? 'Making a joint C1' : 'Making a joint C2',
    prompt: `Segment 1 is the Bezier segment $P_1 \\ldots P_4$. Segment 2, $P_5 \\ldots P_8$, begins where it ends: $P_5 = P_4$. Place ${level === 'C1' ? '$P_6$ so that the joint is $C^1$' : '$P_6$ and $P_7$ so that the joint is $C^2$'}.`,
    givens: [
      { name: 'G1', tex: segmentTex('1', FIRST, first) },
      { name: 'P5', tex: `P_5 = P_4 = ${pointTex(p5)}` },
    ],
    parts,
    solution: { steps, answerTex: answerTexOf(parts) },
    live: {
      scene: 'continuity',
      params: {
        scene: 'continuity',
        level,
        basis: 'bezier',
        g: `${rowsParam(first)}|${rowsParam(second)}`,
        t: '1',
      },
      label: liveLabel('continuity'),
    },
    data: { kind: 'continuity', question: 'place', level, first, second },
  };
}

const FALLBACK_FIRST = integerMatrix([
  [0, 0],
  [1, 3],
  [4, 4],
  [5, 2],
]);

export function continuityExercise(random: Random, seed: number): Exercise {
  if (random.chance(2, 3)) {
    const { first, second } = drawUntil(random, proposeLevels, () => ({
      first: FALLBACK_FIRST,
      second: integerMatrix([
        [5, 2],
        [8, 4],
        [9, 0],
        [11, 1],
      ]),
    }));
    return levelsExercise(first, second, seed);
  }
  const { level, first, second } = drawUntil(random, proposePlace, () => ({
    level: 'C1' as const,
    first: FALLBACK_FIRST,
    second: integerMatrix([
      [5, 2],
      [6, 0],
      [9, 0],
      [11, 1],
    ]),
  }));
  return placeExercise(level, first, second, seed);
}
