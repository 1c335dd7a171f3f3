/**
 * TeX for exercises and worked solutions, built on the app's helpers (src/tex): matrices as
 * `bmatrix` of exact fractions (`\frac{1}{3}`), arguments and factors as `\tfrac` so a line of
 * arithmetic stays one line high, points as (x, y).
 */

import type { Rational, RationalMatrix } from '../math';
import { bmatrix } from '../tex/matrixTex';
import { rationalTex } from '../tex/number';
import { exactCells } from '../tex/curveTex';

/** A number in a matrix or a result: `3`, `-\frac{3}{2}`. */
export const numTex = (r: Rational): string => rationalTex(r);

/** A number inside a line of arithmetic or an argument: `\tfrac{1}{3}`. */
export const smallTex = (r: Rational): string => rationalTex(r, 'tfrac');

/** A factor in a product: negative numbers in parentheses, `(-\tfrac{1}{2})`. */
export const factorTex = (r: Rational): string => (r.sign() < 0 ? `(${smallTex(r)})` : smallTex(r));

/** An exact matrix as the lecture writes it. */
export const matrixTex = (m: RationalMatrix): string => bmatrix(exactCells(m));

/** A 1×n row. */
export const rowTex = (row: readonly Rational[]): string => matrixTex([row]);

/** A point (x, y). */
export const pointTex = (p: readonly Rational[]): string =>
  `(${p.map((x) => smallTex(x)).join(',\\ ')})`;

/** A label such as P12 or R4 in TeX: `P_{12}`, `R_4`. */
export function labelTex(label: string): string {
  const match = /^([A-Za-z]+)(\d+)$/.exec(label);
  if (!match) return label;
  const [, name = '', digits = ''] = match;
  return digits.length === 1 ? `${name}_${digits}` : `${name}_{${digits}}`;
}

/** A column of labels, `\begin{bmatrix}P_1\\P_4\end{bmatrix}`. */
export const labelColumnTex = (labels: readonly string[]): string =>
  bmatrix(labels.map((label) => [labelTex(label)]));

/** `\mathbf{T}`, `\mathbf{T}'`, `\mathbf{T}''` at an argument. */
export function powerRowName(derivative: 0 | 1 | 2, t?: Rational): string {
  const name = `\\mathbf{T}${"'".repeat(derivative)}`;
  return t === undefined ? name : `${name}(${smallTex(t)})`;
}

/** `\mathbf{Q}`, `\mathbf{Q}'`, … at an argument. */
export function curveName(derivative: 0 | 1 | 2, t?: Rational | string): string {
  const name = `\\mathbf{Q}${"'".repeat(derivative)}`;
  if (t === undefined) return name;
  return `${name}(${typeof t === 'string' ? t : smallTex(t)})`;
}

/**
 * A sum of terms coefficient·body with the signs between them: `\tfrac{2}{3}\,(0,\ 0) -
 * \tfrac{1}{3}\,(3,\ 6)`. Terms with a zero coefficient are left out; a coefficient of 1 is
 * not written. "0" for an empty sum.
 */
export function weightedSumTex(
  terms: readonly { readonly coefficient: Rational; readonly body: string }[],
  separator = '\\,',
): string {
  const parts: string[] = [];
  for (const { coefficient, body } of terms) {
    if (coefficient.isZero()) continue;
    const negative = coefficient.sign() < 0;
    const magnitude = negative ? coefficient.neg() : coefficient;
    const isOne = magnitude.num === 1n && magnitude.den === 1n;
    const term = isOne ? body : `${smallTex(magnitude)}${separator}${body}`;
    if (parts.length === 0) parts.push(negative ? `-${term}` : term);
    else parts.push(negative ? `- ${term}` : `+ ${term}`);
  }
  return parts.length === 0 ? '0' : parts.join(' ');
}

/** `w_1\cdot v_1 + w_2\cdot v_2 + …` for a row times a column, zero weights left out. */
export function dotTex(weights: readonly Rational[], values: readonly Rational[]): string {
  const terms = weights
    .map((w, i) => ({ w, v: values[i] }))
    .filter(
      (term): term is { w: Rational; v: Rational } => term.v !== undefined && !term.w.isZero(),
    )
    .map(({ w, v }) => `${factorTex(w)}\\cdot ${factorTex(v)}`);
  return terms.length === 0 ? '0' : terms.join(' + ');
}

/** Lines `left &= right` in an aligned block (one line: no block). */
export function alignedTex(lines: readonly (readonly [string, string])[]): string {
  if (lines.length === 1) return `${lines[0]?.[0] ?? ''} = ${lines[0]?.[1] ?? ''}`;
  return `\\begin{aligned}${lines.map(([l, r]) => `${l} &= ${r}`).join(' \\\\ ')}\\end{aligned}`;
}

/** A continuity level as the lecture writes it: C^0, G^1, C^1, C^2. */
export function levelTex(level: string): string {
  const match = /^([CG])(\d)$/.exec(level);
  return match ? `${match[1] ?? ''}^${match[2] ?? ''}` : `\\text{${level}}`;
}
