/**
 * The Bernstein scene's formulas for the chosen B_{i,n} and its mirror B_{n-i,n}: its
 * definition, expanded, the symmetry B_{i,n}(t) = B_{n-i,n}(1 - t) with the numbers of t,
 * and where it peaks.
 */
import { bernstein, bernsteinPolynomial } from '../math/bernstein';
import { formatDecimal } from '../math/format';
import type { Rational } from '../math/rational';
import { colorTex } from './matrixTex';
import { rationalTex } from './number';
import { bernsteinTex, polynomialTex } from './polynomialTex';

/** B_{i,n}, the name of the i-th Bernstein polynomial of degree n. */
export function bernsteinName(n: number, i: number): string {
  return `B_{${i},${n}}`;
}

export interface BernsteinChoice {
  readonly n: number;
  /** The chosen function's index; its mirror is n - i. */
  readonly i: number;
  readonly t: number;
  /** Its largest value, B_{i,n}(i/n), exactly. */
  readonly max: Rational;
}

/** The formulas, each function's name in `color(k)` (the colour of B_{k,n}). */
export function bernsteinFormulas(
  { n, i, t, max }: BernsteinChoice,
  color: (k: number) => string,
): Record<'definition' | 'expanded' | 'symmetry' | 'symmetryAt' | 'maximum', string> {
  const j = n - i;
  const name = (k: number, arg: string): string =>
    colorTex(bernsteinName(n, k), color(k)) + `(${arg})`;
  // The exact peak where it is short enough to read; its decimal unless it is a whole number.
  const exact = max.toString().length <= 15 ? ` = ${rationalTex(max)}` : '';
  const approx = max.isInteger() ? '' : ` \\approx ${formatDecimal(max.toNumber())}`;
  return {
    definition: `${name(i, 't')} = \\binom{${n}}{${i}}\\, t^{${i}}(1-t)^{${j}} = ${bernsteinTex(n, i)}`,
    expanded: `\\phantom{${name(i, 't')}} = ${polynomialTex(bernsteinPolynomial(n, i))}`,
    symmetry: `${name(i, 't')} = ${name(j, '1-t')}`,
    symmetryAt: `${name(i, formatDecimal(t))} = ${formatDecimal(bernstein(n, i, t))} = ${name(j, formatDecimal(1 - t))}`,
    maximum: `\\max_{t} ${name(i, 't')} = ${name(i, `\\tfrac{${i}}{${n}}`)}${exact}${approx}`,
  };
}
