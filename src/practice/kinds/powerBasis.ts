/**
 * power-basis: the cubic in the power basis. Given the coefficients C (rows a, b, c, d;
 * columns x, y) and t, find Q(t) = T·C and Q'(t) = T'·C.
 */

import type { Rational, RationalMatrix } from '../../math';
import type { Random } from '../random';
import type { Exercise } from '../types';
import { INTERIOR_T, R, allFriendly, integerMatrix, powerRow, rowTimes, rowsParam } from '../exact';
import { T_VALUES, urlNumber } from '../exact';
import { drawUntil, liveLabel } from '../draw';
import { answerTexOf, gridPart, row, xyLabel } from '../parts';
import {
  alignedTex,
  curveName,
  dotTex,
  matrixTex,
  numTex,
  powerRowName,
  rowTex,
  smallTex,
} from '../tex';

/** A parameter, the ends now and then (Q(0) = d and Q'(0) = c are worth seeing once). */
export function drawT(random: Random): Rational {
  return random.chance(1, 6)
    ? random.pick([T_VALUES[0], T_VALUES[6]] as Rational[])
    : random.pick(INTERIOR_T);
}

/** Coefficients within ±range: smaller for quarters, whose cubes have denominator 64. */
const RANGE: Readonly<Record<string, number>> = { '1': 6, '2': 5, '3': 4, '4': 3 };

function propose(random: Random): { c: RationalMatrix; t: Rational } | undefined {
  const t = drawT(random);
  const range = RANGE[t.den.toString()] ?? 3;
  const entries = Array.from({ length: 4 }, () => [
    random.int(-range, range),
    random.int(-range, range),
  ]);
  // A cubic: the t^3 row a is not zero.
  if (entries[0]?.[0] === 0 && entries[0]?.[1] === 0) return undefined;
  const c = integerMatrix(entries);
  const q = rowTimes(powerRow(0, t), c);
  const v = rowTimes(powerRow(1, t), c);
  return allFriendly([q, v]) ? { c, t } : undefined;
}

/** x = … and y = … : the row times each column of C. */
function columnLines(
  weights: readonly Rational[],
  c: RationalMatrix,
  result: readonly Rational[],
  prime: string,
  t: Rational,
) {
  return alignedTex(
    (['x', 'y'] as const).map((name, j) => [
      `${name}${prime}(${smallTex(t)})`,
      `${dotTex(
        weights,
        c.map((r) => r[j] ?? R(0)),
      )} = ${numTex(result[j] ?? R(0))}`,
    ]),
  );
}

export function powerBasisExercise(random: Random, seed: number): Exercise {
  const { c, t } = drawUntil(random, propose, () => ({
    c: integerMatrix([
      [2, 6],
      [-3, -9],
      [6, 0],
      [2, 4],
    ]),
    t: R(1, 2),
  }));
  const T = powerRow(0, t);
  const T1 = powerRow(1, t);
  const q = rowTimes(T, c);
  const v = rowTimes(T1, c);
  const parts = [
    gridPart({
      id: 'Q',
      prompt: 'The point on the curve:',
      lhsTex: `${curveName(0, t)} =`,
      columnLabels: ['x', 'y'],
      answers: row(q),
      label: xyLabel('Q(t)'),
    }),
    gridPart({
      id: "Q'",
      prompt: 'The velocity there:',
      lhsTex: `${curveName(1, t)} =`,
      columnLabels: ['x', 'y'],
      answers: row(v),
      label: xyLabel('Q′(t)'),
    }),
  ];
  return {
    kind: 'power-basis',
    seed,
    title: 'The cubic in the power basis',
    prompt: `The coefficients of a cubic are $\\mathbf{C}$ (rows $a, b, c, d$; columns $x, y$). Find the point $\\mathbf{Q}(t) = \\mathbf{T}\\cdot\\mathbf{C}$ and the velocity $\\mathbf{Q}'(t) = \\mathbf{T}'\\cdot\\mathbf{C}$ at $t = ${smallTex(t)}$.`,
    givens: [
      { name: 'C', tex: `\\mathbf{C} = ${matrixTex(c)}` },
      { name: 't', tex: `t = ${numTex(t)}` },
    ],
    parts,
    solution: {
      steps: [
        {
          text: `At $t = ${smallTex(t)}$ the power row $\\mathbf{T} = [t^3\\;\\; t^2\\;\\; t\\;\\; 1]$ is`,
          tex: `${powerRowName(0, t)} = ${rowTex(T)}`,
        },
        {
          text: 'Each coordinate of $\\mathbf{Q}(t) = \\mathbf{T}\\cdot\\mathbf{C}$ is this row times one column of $\\mathbf{C}$: $x(t) = a_x t^3 + b_x t^2 + c_x t + d_x$, and the same for $y$.',
          tex: columnLines(T, c, q, '', t),
        },
        {
          text: `Differentiating the row gives $\\mathbf{T}'(t) = [3t^2\\;\\; 2t\\;\\; 1\\;\\; 0]$; at $t = ${smallTex(t)}$`,
          tex: `${powerRowName(1, t)} = ${rowTex(T1)}`,
        },
        {
          text: "The velocity $\\mathbf{Q}'(t) = \\mathbf{T}'\\cdot\\mathbf{C}$, column by column:",
          tex: columnLines(T1, c, v, "'", t),
        },
      ],
      answerTex: answerTexOf(parts),
    },
    live: {
      scene: 'cubic',
      params: { scene: 'cubic', C: rowsParam(c), t: urlNumber(t) },
      label: liveLabel('cubic'),
    },
    data: { kind: 'power-basis', c, t },
  };
}
