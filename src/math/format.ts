/** Numbers for display, as PRODUCT.md fixes them: exact fractions for bases, short decimals for geometry. */

import type { Rational } from './rational';
import type { Polynomial } from './polynomial';

/** At most 3 decimals, trailing zeros dropped, -0 as "0" ("2", "-0.5", "1.333"); "—" if not finite. */
export function formatDecimal(x: number): string {
  if (!Number.isFinite(x)) return '—';
  const text = x
    .toFixed(3)
    .replace(/(\.\d*?)0+$/, '$1')
    .replace(/\.$/, '');
  // Anything that rounds to zero (-0, -0.0001) shows as a plain 0: a sign on nothing misleads.
  return /^-0$/.test(text) ? '0' : text;
}

/** "3/2", "-1", "0". */
export function formatRational(r: Rational): string {
  return r.toString();
}

/** A polynomial in t as plain text, highest power first: "2t^3 - 3t^2 + 1", "(1/6)t^3"; "0" if zero. */
export function formatPolynomial(p: Polynomial, variable = 't'): string {
  const terms: string[] = [];
  p.forEach((coefficient, i) => {
    if (coefficient.isZero()) return;
    const power = p.length - 1 - i;
    const magnitude = coefficient.sign() < 0 ? coefficient.neg() : coefficient;
    const monomial = power === 0 ? '' : power === 1 ? variable : `${variable}^${power}`;
    const factor = magnitude.isInteger() ? magnitude.toString() : `(${magnitude.toString()})`;
    const body =
      monomial === '' ? magnitude.toString() : factor === '1' ? monomial : factor + monomial;
    const sign = coefficient.sign() < 0 ? '-' : '+';
    terms.push(terms.length === 0 ? (sign === '-' ? `-${body}` : body) : `${sign} ${body}`);
  });
  return terms.length === 0 ? '0' : terms.join(' ');
}
