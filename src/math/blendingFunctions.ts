/** Blending functions B(t) = T(t) · M: the weights of the geometry rows in Q(t) = B(t) · G. */

import type { RationalMatrix } from './rational.js';
import { columnCount, entry } from './matrix.js';
import type { Matrix } from './matrix.js';
import type { Polynomial } from './polynomial.js';

/** B_j(t) = Σ_i T_i(t)·M[i][j]: column j of M is B_j's coefficients, highest power first. */
export function blendingPolynomials(
  m: RationalMatrix,
): readonly [Polynomial, Polynomial, Polynomial, Polynomial] {
  if (m.length !== 4 || columnCount(m) !== 4) throw new RangeError('a cubic basis matrix is 4×4');
  const column = (j: number): Polynomial => m.map((row) => row[j]).filter((x) => x !== undefined);
  return [column(0), column(1), column(2), column(3)];
}

function checkBasis(m: Matrix): number {
  if (m.length !== 4) throw new RangeError(`a cubic basis matrix has 4 rows, got ${m.length}`);
  return columnCount(m);
}

/** B(t) = T(t) · M by Horner per column; written into out when given (for a hot path). */
export function blendingValues(m: Matrix, t: number, out: number[] = []): number[] {
  const columns = checkBasis(m);
  out.length = columns;
  for (let j = 0; j < columns; j++) {
    out[j] = ((entry(m, 0, j) * t + entry(m, 1, j)) * t + entry(m, 2, j)) * t + entry(m, 3, j);
  }
  return out;
}

/** B'(t) = T'(t) · M = [3t^2 2t 1 0] · M: how fast each weight changes. */
export function blendingDerivativeValues(m: Matrix, t: number, out: number[] = []): number[] {
  const columns = checkBasis(m);
  out.length = columns;
  for (let j = 0; j < columns; j++) {
    out[j] = (3 * entry(m, 0, j) * t + 2 * entry(m, 1, j)) * t + entry(m, 2, j);
  }
  return out;
}

/** B''(t) = T''(t) · M = [6t 2 0 0] · M. */
export function blendingSecondDerivativeValues(m: Matrix, t: number, out: number[] = []): number[] {
  const columns = checkBasis(m);
  out.length = columns;
  for (let j = 0; j < columns; j++) out[j] = 6 * entry(m, 0, j) * t + 2 * entry(m, 1, j);
  return out;
}

/** A plot's worth of B(t): `values[j][i] = B_j(i / (samples − 1))`, and the range they span with [0, 1]. */
export interface BlendingSamples {
  readonly values: readonly Float64Array[];
  readonly min: number;
  readonly max: number;
}

/** Samples every blending function at `samples` evenly spaced t from 0 to 1. */
export function sampleBlending(m: Matrix, samples: number): BlendingSamples {
  if (!Number.isInteger(samples) || samples < 2) throw new RangeError('at least 2 samples');
  const columns = checkBasis(m);
  const values = Array.from({ length: columns }, () => new Float64Array(samples));
  let min = 0;
  let max = 1;
  const out: number[] = [];
  for (let i = 0; i < samples; i++) {
    blendingValues(m, i / (samples - 1), out);
    for (let j = 0; j < columns; j++) {
      const v = out[j]!;
      values[j]![i] = v;
      min = Math.min(min, v);
      max = Math.max(max, v);
    }
  }
  return { values, min, max };
}
