/**
 * bezier-hermite: R1 = 3(P2 − P1), R4 = 3(P4 − P3) from the Bezier points, or back, P2 and
 * P3 from G_h. de-casteljau: the three levels of de Casteljau's construction at t.
 */

import type { Rational, RationalMatrix } from '../../math';
import { basis, hermiteFromBezier, multiplyExact } from '../../math';
import type { Random } from '../random';
import type { Exercise } from '../types';
import {
  INTERIOR_T,
  R,
  addPoint,
  allFriendly,
  integerMatrix,
  lerpPoint,
  powerRow,
  rowTimes,
  rowsParam,
  scalePoint,
  subPoint,
  urlNumber,
} from '../exact';
import { drawUntil, liveLabel } from '../draw';
import { answerTexOf, gridPart, pointLabels, xyLabel } from '../parts';
import {
  alignedTex,
  curveName,
  labelColumnTex,
  labelTex,
  matrixTex,
  numTex,
  pointTex,
  smallTex,
  weightedSumTex,
} from '../tex';
import { drawHermiteGeometry, hermiteGivenTex } from './hermite';

export const BEZIER_LABELS = ['P1', 'P2', 'P3', 'P4'] as const;

/** Four control points with coordinates in 0 … range. */
export function drawBezierGeometry(random: Random, range: number): RationalMatrix {
  return integerMatrix(
    Array.from({ length: 4 }, () => [random.int(0, range), random.int(0, range)]),
  );
}

export const bezierGivenTex = (g: RationalMatrix): string =>
  `\\mathbf{G}_b = ${labelColumnTex(BEZIER_LABELS)} = ${matrixTex(g)}`;

const p = (g: RationalMatrix, i: number): readonly Rational[] => g[i] ?? [R(0), R(0)];

function toHermite(g: RationalMatrix, seed: number): Exercise {
  const r1 = scalePoint(subPoint(p(g, 1), p(g, 0)), R(3));
  const r4 = scalePoint(subPoint(p(g, 3), p(g, 2)), R(3));
  const parts = [
    gridPart({
      id: 'R',
      prompt: 'The Hermite tangents at the ends:',
      lhsTex: `${labelColumnTex(['R1', 'R4'])} =`,
      rowLabels: ['R1', 'R4'],
      columnLabels: ['x', 'y'],
      answers: [r1, r4],
      label: pointLabels(['R1', 'R4']),
    }),
  ];
  const line = (
    name: string,
    a: number,
    b: number,
    r: readonly Rational[],
  ): readonly [string, string] => [
    labelTex(name),
    `3\\,(${labelTex(BEZIER_LABELS[b]!)} - ${labelTex(BEZIER_LABELS[a]!)}) = 3\\,(${pointTex(p(g, b))} - ${pointTex(p(g, a))}) = 3\\,${pointTex(subPoint(p(g, b), p(g, a)))} = ${pointTex(r)}`,
  ];
  return {
    kind: 'bezier-hermite',
    seed,
    title: 'From Bezier points to Hermite tangents',
    prompt:
      'A Bezier segment is given by its control points $\\mathbf{G}_b$. Its inner points set the Hermite tangents at the ends indirectly. Find $R_1$ and $R_4$.',
    givens: [{ name: 'G', tex: bezierGivenTex(g) }],
    parts,
    solution: {
      steps: [
        {
          text: 'The tangents are three times the first and the last leg of the control polygon: $R_1 = 3(P_2 - P_1)$ and $R_4 = 3(P_4 - P_3)$. (The slide calls the second one $R_2$; it is the tangent at the end, $R_4$.)',
          tex: alignedTex([line('R1', 0, 1, r1), line('R4', 2, 3, r4)]),
        },
        {
          text: 'All of the Hermite geometry at once: $\\mathbf{G}_h = \\mathbf{M}_{hb}\\cdot\\mathbf{G}_b$ (the slide also calls this matrix $\\mathbf{M}_{bh}$).',
          tex: `\\mathbf{G}_h = ${matrixTex(hermiteFromBezier())}${matrixTex(g)} = ${matrixTex(multiplyExact(hermiteFromBezier(), g))}`,
        },
      ],
      answerTex: answerTexOf(parts),
    },
    live: {
      scene: 'bezier',
      params: { scene: 'bezier', g: rowsParam(g) },
      label: liveLabel('bezier'),
    },
    data: { kind: 'bezier-hermite', direction: 'to-hermite', g },
  };
}

function toBezier(g: RationalMatrix, seed: number): Exercise {
  const third = R(1, 3);
  const p2 = addPoint(p(g, 0), scalePoint(p(g, 2), third));
  const p3 = subPoint(p(g, 1), scalePoint(p(g, 3), third));
  const parts = [
    gridPart({
      id: 'P',
      prompt: 'The inner control points:',
      lhsTex: `${labelColumnTex(['P2', 'P3'])} =`,
      rowLabels: ['P2', 'P3'],
      columnLabels: ['x', 'y'],
      answers: [p2, p3],
      label: pointLabels(['P2', 'P3']),
    }),
  ];
  const gb = [p(g, 0), p2, p3, p(g, 1)];
  return {
    kind: 'bezier-hermite',
    seed,
    title: 'From Hermite tangents to Bezier points',
    prompt:
      'A Hermite segment is given by $\\mathbf{G}_h$. Find the inner control points $P_2$ and $P_3$ of the same curve written as a Bezier segment ($P_1$ and $P_4$ stay the end points).',
    givens: [{ name: 'Gh', tex: hermiteGivenTex(g) }],
    parts,
    solution: {
      steps: [
        {
          text: 'Solve $R_1 = 3(P_2 - P_1)$ for $P_2$ and $R_4 = 3(P_4 - P_3)$ for $P_3$:',
          tex: alignedTex([
            [
              'P_2',
              `P_1 + \\tfrac{1}{3} R_1 = ${pointTex(p(g, 0))} + \\tfrac{1}{3}\\,${pointTex(p(g, 2))} = ${pointTex(p2)}`,
            ],
            [
              'P_3',
              `P_4 - \\tfrac{1}{3} R_4 = ${pointTex(p(g, 1))} - \\tfrac{1}{3}\\,${pointTex(p(g, 3))} = ${pointTex(p3)}`,
            ],
          ]),
        },
        {
          text: 'So the same curve as a Bezier segment is',
          tex: `\\mathbf{G}_b = ${labelColumnTex(BEZIER_LABELS)} = ${matrixTex(gb)}`,
        },
      ],
      answerTex: answerTexOf(parts),
    },
    live: {
      scene: 'bezier',
      params: { scene: 'bezier', basis: 'hermite', g: rowsParam(g) },
      label: liveLabel('bezier'),
    },
    data: { kind: 'bezier-hermite', direction: 'to-bezier', g },
  };
}

export function bezierHermiteExercise(random: Random, seed: number): Exercise {
  return random.chance(1, 2)
    ? toHermite(drawBezierGeometry(random, 8), seed)
    : toBezier(drawHermiteGeometry(random, 8), seed);
}

/** levels[k] is level k + 1 of de Casteljau's construction (3, 2, 1 points), exactly. */
export function casteljauLevels(g: RationalMatrix, t: Rational): readonly RationalMatrix[] {
  const levels: RationalMatrix[] = [];
  let level: RationalMatrix = g;
  while (level.length > 1) {
    const previous = level;
    level = previous.slice(1).map((next, k) => lerpPoint(previous[k] ?? next, next, t));
    levels.push(level);
  }
  return levels;
}

/** P12, P23, P34; P123, P234; P1234. */
export function casteljauNames(level: number): string[] {
  return Array.from({ length: 4 - level }, (_, i) => {
    let digits = '';
    for (let k = i; k <= i + level; k++) digits += String(k + 1);
    return `P${digits}`;
  });
}

const RANGE: Readonly<Record<string, number>> = { '2': 8, '3': 6, '4': 4 };

function proposeCasteljau(random: Random): { g: RationalMatrix; t: Rational } | undefined {
  const t = random.pick(INTERIOR_T);
  const g = drawBezierGeometry(random, RANGE[t.den.toString()] ?? 4);
  return allFriendly(...casteljauLevels(g, t)) ? { g, t } : undefined;
}

export function deCasteljauExercise(random: Random, seed: number): Exercise {
  const { g, t } = drawUntil(random, proposeCasteljau, () => ({
    g: integerMatrix([
      [0, 0],
      [1, 3],
      [4, 3],
      [5, 0],
    ]),
    t: R(1, 2),
  }));
  const levels = casteljauLevels(g, t);
  const s = R(1).sub(t);
  const parts = levels.map((level, k) => {
    const names = casteljauNames(k + 1);
    const last = k === levels.length - 1;
    return gridPart({
      id: `level${k + 1}`,
      prompt: last ? 'Level 3, the point on the curve:' : `Level ${k + 1}:`,
      lhsTex: last ? `${curveName(0, t)} = ${labelTex(names[0]!)} =` : `${labelColumnTex(names)} =`,
      rowLabels: names,
      columnLabels: ['x', 'y'],
      answers: level,
      label: last ? xyLabel('Q(t)') : pointLabels(names),
    });
  });
  const steps = levels.map((level, k) => {
    const names = casteljauNames(k + 1);
    const above = k === 0 ? g : levels[k - 1]!;
    return {
      text:
        k === 0
          ? `Level 1: each point divides a leg of the control polygon in the ratio $t : (1 - t)$, $(1 - t)\\,A + t\\,B$ with $1 - t = ${smallTex(s)}$ and $t = ${smallTex(t)}$:`
          : `Level ${k + 1}: the same between neighbours of level ${k}:`,
      tex: alignedTex(
        level.map((point, i) => [
          labelTex(names[i]!),
          `${weightedSumTex([
            { coefficient: s, body: pointTex(above[i]!) },
            { coefficient: t, body: pointTex(above[i + 1]!) },
          ])} = ${pointTex(point)}`,
        ]),
      ),
    };
  });
  const weights = rowTimes(powerRow(0, t), basis('bezier').exact);
  steps.push({
    text: 'Check with the Bernstein weights $(1-t)^3,\\ 3t(1-t)^2,\\ 3t^2(1-t),\\ t^3$, i.e. $\\mathbf{T}\\cdot\\mathbf{M}_b$:',
    tex: `${curveName(0, t)} = ${weightedSumTex(weights.map((coefficient, i) => ({ coefficient, body: pointTex(g[i]!) })))} = ${pointTex(rowTimes(weights, g))}`,
  });
  return {
    kind: 'de-casteljau',
    seed,
    title: 'De Casteljau’s construction',
    prompt: `Construct the point of the Bezier segment $\\mathbf{G}_b$ at $t = ${smallTex(t)}$ by de Casteljau: three levels of points, each dividing the segments between the points above in the ratio $t : (1 - t)$.`,
    givens: [
      { name: 'G', tex: bezierGivenTex(g) },
      { name: 't', tex: `t = ${numTex(t)}` },
    ],
    parts,
    solution: { steps, answerTex: answerTexOf(parts) },
    live: {
      scene: 'bezier',
      params: { scene: 'bezier', g: rowsParam(g), t: urlNumber(t), casteljau: '1' },
      label: liveLabel('bezier'),
    },
    data: { kind: 'de-casteljau', g, t },
  };
}
