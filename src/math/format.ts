/** Numbers for display, as PRODUCT.md fixes them: exact fractions for bases, short decimals for geometry. */

import type { Rational } from './rational.js';
import type { Polynomial } from './polynomial.js';

/** At most 3 decimals, trailing zeros dropped, -0 as "0" ("2", "-0.5", "1.333"); "—" if not finite. */
export function formatDecimal(x: number): string {
  if (!Number.isFinite(x)) return '—';
  const text = x.toFixed(3);
  // From 1e21 on, toFixed writes an exponent ("1e+21"): nothing to trim.
  if (Math.abs(x) >= 1e21) return text;
  // Trailing zeros and then the point dropped by hand: every matrix cell, table entry and label
  // of a drag frame comes through here, and two regular expressions a call were the largest
  // self time of the lab's frame (npm run bench:profile).
  let end = text.length;
  while (text.charCodeAt(end - 1) === 48) end--; // '0'
  if (text.charCodeAt(end - 1) === 46) end--; // '.'
  // Anything that rounds to zero (-0, -0.0001) shows as a plain 0: a sign on nothing misleads.
  if (end === 2 && text.startsWith('-0')) return '0';
  return end === text.length ? text : text.slice(0, end);
}

/**
 * Like formatDecimal, but a number that is not zero never reads as 0: where 3 decimals would
 * round it away, as many decimals as show its first two significant digits ("0.0004",
 * "-0.0000012"). For sentences that compare a printed number with 0, so the sign they state
 * is one the reader can see. Plain decimals, never an exponent; "0" only for zero itself.
 */
export function formatShowingSign(x: number): string {
  const short = formatDecimal(x);
  if (short !== '0' || x === 0 || !Number.isFinite(x)) return short;
  // The first significant digit sits at 10^e; two of them need -e + 1 decimals (at most 20).
  const e = Math.floor(Math.log10(Math.abs(x)));
  const decimals = Math.min(20, Math.max(4, 1 - e));
  return x.toFixed(decimals).replace(/0+$/, '');
}

/**
 * The fewest decimals, at most `max`, that tell x from its neighbours at that precision:
 * formatDecimal's rule with a higher ceiling, for a value a sentence compares (a probe at
 * 2.0001 is not "(2, 0)").
 */
export function formatPrecise(x: number, max = 6): string {
  if (!Number.isFinite(x)) return '—';
  const text = x
    .toFixed(max)
    .replace(/(\.\d*?)0+$/, '$1')
    .replace(/\.$/, '');
  return /^-0$/.test(text) ? '0' : text;
}

/**
 * A point or vector as the page writes it, "(2, 3)": its first two coordinates, each by
 * `format` (formatDecimal unless told; formatPrecise where a sentence compares what it holds),
 * joined by `comma` (TeX puts a thin space there). A missing coordinate reads "—".
 */
export function formatPoint(
  p: ArrayLike<number>,
  format: (x: number) => string = formatDecimal,
  comma = ', ',
): string {
  return `(${format(p[0] ?? NaN)}${comma}${format(p[1] ?? NaN)})`;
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
