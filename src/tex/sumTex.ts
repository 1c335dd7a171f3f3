/**
 * Q(t) = B(t)·G written out as the weighted sum with live numbers, as the blending scene
 * typesets it: Q(0.3) = 0.784·P1 + 0.216·P4 + 0.147·R1 − 0.063·R4 = [x y], the weighted rows
 * as vectors, and what this family's weights always do.
 */
import { basis } from '../math/basisMatrix';
import { formatDecimal } from '../math/format';
import { weightedSum } from '../math/weightedSum';
import type { Colors, CurveAt } from './curveTex';
import type { TexEquation } from './latex';
import { bmatrix, colorTex } from './matrixTex';
import { bold, labelTex } from './names';
import { decimalTex, pointTex } from './number';

export interface WeightedSumTex {
  /** The terms alone, signs pulled out of the weights, each in its row's colour. */
  readonly sum: string;
  /** `Q(t) = ` the terms ` =`, the line's left-hand side. */
  readonly terms: string;
  /** `= ` each weighted row as a vector, in its colour. */
  readonly vectors: string;
  /** Q(t) as the row [x y] the sum adds up to. */
  readonly point: string;
  /** What the weights always do: Hermite's point weights sum to 1, Bezier's are convex. */
  readonly property: string;
}

/** What the weights always do, with their numbers at t. */
function propertyTex(id: CurveAt['basis'], weights: readonly number[]): string {
  const w = weights.map(formatDecimal);
  if (id === 'hermite') {
    return (
      `B_1 + B_2 = ${w[0]} + ${w[1]} = ${formatDecimal(weights[0]! + weights[1]!)}` +
      `\\text{ for the points;}\\quad B_4 = ${w[3]} \\le 0\\text{ for } \\mathbf{R}_4`
    );
  }
  const sum = weights[0]! + weights[1]! + weights[2]! + weights[3]!;
  return (
    `B_1 + B_2 + B_3 + B_4 = ${formatDecimal(sum)}` +
    `\\text{ and every } B_i \\ge 0\\text{: a convex combination}`
  );
}

/** The weighted sum of a Hermite or Bezier curve at its t, each term in `colors[j]`. */
export function weightedSumTex(s: CurveAt, colors: Colors): WeightedSumTex {
  const b = basis(s.basis);
  const { weights, terms, partial } = weightedSum(b.matrix, s.geometry, s.t);
  const parts = weights.map((w, j) => {
    const shown = formatDecimal(Math.abs(w));
    const body = colorTex(`${shown}\\,${labelTex(b.labels[j as 0])}`, colors[j]);
    const negative = formatDecimal(w).startsWith('-');
    if (j === 0) return negative ? `-${body}` : body;
    return `${negative ? '-' : '+'} ${body}`;
  });
  const vectors = terms.map((v, j) => colorTex(pointTex(v), colors[j])).join(' + ');
  const end = partial[4];
  return {
    sum: parts.join(' '),
    terms: `\\mathbf{Q}(${formatDecimal(s.t)}) = ${parts.join(' ')} =`,
    vectors: `= ${vectors}`,
    point: bmatrix([[decimalTex(end[0]), decimalTex(end[1])]]),
    property: propertyTex(s.basis, weights),
  };
}

/** Q(t) for the TeX export: its value, and the weighted sum it equals. */
export function sumEquation(s: CurveAt, colors: Colors): TexEquation {
  const { sum, point } = weightedSumTex(s, colors);
  return { symbol: `${bold('Q')}(${formatDecimal(s.t)})`, relation: sum, tex: point };
}
