/**
 * hermite-point: Q(t) = T·M_h·G_h for a given G_h = [P1; P4; R1; R4] and t.
 * hermite-weights: the four Hermite blending weights B_h(t) = T(t)·M_h (or, now and then,
 * the weights of the velocity, T'(t)·M_h).
 */

import type { Rational, RationalMatrix } from '../../math';
import { basis, derivativePolynomial } from '../../math';
import type { Random } from '../random';
import type { Exercise } from '../types';
import {
  INTERIOR_T,
  R,
  allFriendly,
  integerMatrix,
  powerRow,
  rowTimes,
  rowsParam,
  urlNumber,
} from '../exact';
import { drawUntil, liveLabel } from '../draw';
import { answerTexOf, gridPart, row, xyLabel } from '../parts';
import {
  curveName,
  dotTex,
  labelColumnTex,
  labelTex,
  matrixTex,
  numTex,
  pointTex,
  powerRowName,
  rowTex,
  smallTex,
  weightedSumTex,
} from '../tex';
import { polynomialTex } from '../../tex/polynomialTex';

export const HERMITE_LABELS = ['P1', 'P4', 'R1', 'R4'] as const;

/** Coordinates of points within 0 … range, of tangents within ±range, by the denominator of t. */
const RANGE: Readonly<Record<string, number>> = { '2': 6, '3': 6, '4': 4 };

/** A Hermite geometry: two end points, two tangents that are not zero. */
export function drawHermiteGeometry(random: Random, range: number): RationalMatrix {
  const point = (): number[] => [random.int(0, range), random.int(0, range)];
  const tangent = (): number[] => {
    for (;;) {
      const v = [random.int(-range, range), random.int(-range, range)];
      if (v[0] !== 0 || v[1] !== 0) return v;
    }
  };
  return integerMatrix([point(), point(), tangent(), tangent()]);
}

/** T(t)·M_h·G_h, from the weights. */
export function hermiteWeights(derivative: 0 | 1, t: Rational): readonly Rational[] {
  return rowTimes(powerRow(derivative, t), basis('hermite').exact);
}

function proposePoint(random: Random): { g: RationalMatrix; t: Rational } | undefined {
  const t = random.pick(INTERIOR_T);
  const g = drawHermiteGeometry(random, RANGE[t.den.toString()] ?? 4);
  const q = rowTimes(hermiteWeights(0, t), g);
  return allFriendly([q]) ? { g, t } : undefined;
}

/** The G_h given: `\mathbf{G}_h = [P_1; P_4; R_1; R_4] = …`. */
export const hermiteGivenTex = (g: RationalMatrix): string =>
  `\\mathbf{G}_h = ${labelColumnTex(HERMITE_LABELS)} = ${matrixTex(g)}`;

export function hermitePointExercise(random: Random, seed: number): Exercise {
  const { g, t } = drawUntil(random, proposePoint, () => ({
    g: integerMatrix([
      [0, 0],
      [4, 0],
      [3, 6],
      [3, -6],
    ]),
    t: R(1, 2),
  }));
  const T = powerRow(0, t);
  const w = hermiteWeights(0, t);
  const q = rowTimes(w, g);
  const parts = [
    gridPart({
      id: 'Q',
      prompt: 'The point:',
      lhsTex: `${curveName(0, t)} =`,
      columnLabels: ['x', 'y'],
      answers: row(q),
      label: xyLabel('Q(t)'),
    }),
  ];
  const symbols = weightedSumTex(
    w.map((coefficient, i) => ({ coefficient, body: labelTex(HERMITE_LABELS[i]!) })),
  );
  const numbers = weightedSumTex(
    w.map((coefficient, i) => ({ coefficient, body: pointTex(g[i]!) })),
  );
  return {
    kind: 'hermite-point',
    seed,
    title: 'A point on a Hermite curve',
    prompt: `A Hermite segment has end points $P_1, P_4$ and end tangents $R_1, R_4$, given as $\\mathbf{G}_h$. Compute the point $\\mathbf{Q}(t) = \\mathbf{T}\\cdot\\mathbf{M}_h\\cdot\\mathbf{G}_h$ at $t = ${smallTex(t)}$.`,
    givens: [
      { name: 'G', tex: hermiteGivenTex(g) },
      { name: 't', tex: `t = ${numTex(t)}` },
    ],
    parts,
    solution: {
      steps: [
        {
          text: `The power row at $t = ${smallTex(t)}$:`,
          tex: `${powerRowName(0, t)} = ${rowTex(T)}`,
        },
        {
          text: 'Times $\\mathbf{M}_h$ it gives the Hermite blending functions at $t$ — the weight of each row of $\\mathbf{G}_h$:',
          tex: `${powerRowName(0, t)}\\cdot\\mathbf{M}_h = ${rowTex(T)}${matrixTex(basis('hermite').exact)} = ${rowTex(w)}`,
        },
        {
          text: 'The point is the weighted sum of the rows of $\\mathbf{G}_h$:',
          tex: `\\begin{aligned}${curveName(0, t)} &= ${symbols} \\\\ &= ${numbers} \\\\ &= ${pointTex(q)}\\end{aligned}`,
        },
      ],
      answerTex: answerTexOf(parts),
    },
    live: {
      scene: 'hermite',
      params: { scene: 'hermite', g: rowsParam(g), t: urlNumber(t) },
      label: liveLabel('hermite'),
    },
    data: { kind: 'hermite-point', g, t },
  };
}

export function hermiteWeightsExercise(random: Random, seed: number): Exercise {
  const t = random.pick(INTERIOR_T);
  const derivative = random.chance(1, 3) ? 1 : 0;
  const m = basis('hermite').exact;
  const T = powerRow(derivative, t);
  const w = hermiteWeights(derivative, t);
  const prime = derivative === 1 ? "'" : '';
  const parts = [
    gridPart({
      id: 'B',
      prompt: derivative === 1 ? "The weights of the velocity $\\mathbf{Q}'(t)$:" : 'The weights:',
      lhsTex: `\\mathbf{B}_h${prime}(${smallTex(t)}) = ${powerRowName(derivative, t)}\\cdot\\mathbf{M}_h =`,
      columnLabels: [...HERMITE_LABELS],
      answers: row(w),
      label: (_r, j) => `${derivative === 1 ? 'velocity ' : ''}weight of ${HERMITE_LABELS[j]}`,
    }),
  ];
  const columns = [0, 1, 2, 3].map((j) => m.map((r) => r[j]!));
  const polynomials = columns.map((p) => (derivative === 1 ? derivativePolynomial(p) : p));
  const name = (j: number): string => `B_${j + 1}${prime}`;
  const sumText =
    derivative === 1
      ? "The weights of $P_1$ and $P_4$ add up to 0: moving both end points by the same vector doesn't change the velocity."
      : 'Check: the weights of $P_1$ and $P_4$ add up to 1, so moving both end points by the same vector moves the whole curve with them.';
  return {
    kind: 'hermite-weights',
    seed,
    title:
      derivative === 1 ? 'The Hermite weights of the velocity' : 'The Hermite blending weights',
    prompt:
      derivative === 1
        ? `The velocity of a Hermite segment is $\\mathbf{Q}'(t) = \\mathbf{T}'(t)\\cdot\\mathbf{M}_h\\cdot\\mathbf{G}_h$: a weighted sum of $P_1, P_4, R_1, R_4$. Find the four weights $\\mathbf{T}'(t)\\cdot\\mathbf{M}_h$ at $t = ${smallTex(t)}$.`
        : `A point of a Hermite segment is the weighted sum $\\mathbf{Q}(t) = \\mathbf{B}_h(t)\\cdot\\mathbf{G}_h$ of $P_1, P_4, R_1, R_4$. Find the four blending weights $\\mathbf{B}_h(t) = \\mathbf{T}(t)\\cdot\\mathbf{M}_h$ at $t = ${smallTex(t)}$.`,
    givens: [
      { name: 'Mh', tex: `\\mathbf{M}_h = ${matrixTex(m)}` },
      { name: 't', tex: `t = ${numTex(t)}` },
    ],
    parts,
    solution: {
      steps: [
        {
          text: `The blending functions are $\\mathbf{T}(t)$ times the columns of $\\mathbf{M}_h$${derivative === 1 ? ', and the velocity takes their derivatives' : ''}:`,
          tex: polynomials.map((p, j) => `${name(j)}(t) = ${polynomialTex(p)}`).join(',\\quad '),
        },
        {
          text: `At $t = ${smallTex(t)}$ the row is`,
          tex: `${powerRowName(derivative, t)} = ${rowTex(T)}`,
        },
        {
          text: 'Each weight is this row times one column of $\\mathbf{M}_h$:',
          tex: `\\begin{aligned}${columns.map((col, j) => `${name(j)}(${smallTex(t)}) &= ${dotTex(T, col)} = ${numTex(w[j]!)}`).join(' \\\\ ')}\\end{aligned}`,
        },
        { text: sumText },
      ],
      answerTex: answerTexOf(parts),
    },
    live: {
      scene: 'blending',
      params: { scene: 'blending', t: urlNumber(t) },
      label: liveLabel('blending'),
    },
    data: { kind: 'hermite-weights', t, derivative },
  };
}
