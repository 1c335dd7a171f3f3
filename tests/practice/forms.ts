/** Answers written every way a student may write them, and near misses (practice specs). */

import { Rational } from '../../src/math';

/** The decimal digits of |r| rounded to `places` (half up), written out by long division. */
export function roundedDecimal(r: Rational, places: number): string {
  const negative = r.num < 0n;
  const num = negative ? -r.num : r.num;
  let whole = num / r.den;
  let rest = num % r.den;
  const digits: number[] = [];
  for (let i = 0; i < places; i++) {
    rest *= 10n;
    digits.push(Number(rest / r.den));
    rest %= r.den;
  }
  // Round half up on the remainder left after the last digit.
  if (2n * rest >= r.den) {
    let i = digits.length - 1;
    while (i >= 0 && digits[i] === 9) digits[i--] = 0;
    if (i >= 0) digits[i]!++;
    else whole += 1n;
  }
  const text = places === 0 ? `${whole}` : `${whole}.${digits.join('')}`;
  const isZero = whole === 0n && digits.every((d) => d === 0);
  return negative && !isZero ? `-${text}` : text;
}

/** The exact decimal of a terminating r ("0.375"), or undefined. */
export function exactDecimal(r: Rational): string | undefined {
  let d = r.den;
  let places = 0;
  while (d % 10n === 0n) [d, places] = [d / 10n, places + 1];
  while (d % 2n === 0n || d % 5n === 0n) {
    d = d % 2n === 0n ? d / 2n : d / 5n;
    places++;
  }
  if (d !== 1n) return undefined;
  // Enough places to be exact: at most the larger power of 2 or 5 in the denominator.
  return roundedDecimal(r, Math.max(places, 1));
}

/** Every way a student may correctly write r (reduced or not, signs anywhere, decimals as allowed). */
export function equivalentForms(r: Rational): string[] {
  const n = r.num;
  const d = r.den;
  const abs = n < 0n ? -n : n;
  const forms = [
    `${n}/${d}`,
    `${2n * n}/${2n * d}`,
    `${3n * n}/${3n * d}`,
    ` ${n}/${d} `,
    `${n} / ${d}`,
  ];
  if (n < 0n)
    forms.push(
      `${abs}/-${d}`,
      `\u2212${abs}/${d}`,
      `- ${abs}/${d}`,
      `\u2212${abs}/${d}`.replace('/', ' / '),
    );
  else forms.push(`+${n}/${d}`, `-${n}/-${d}`, `${n}/${d}\u00a0`);
  if (d === 1n) forms.push(`${n}`, `${n}.0`, n < 0n ? `\u2212${abs}` : `+${n}`);
  const exact = exactDecimal(r);
  if (exact !== undefined) {
    forms.push(exact, `${exact}0`, exact.replace('.', ','));
    if (abs < d && exact.includes('.')) forms.push(exact.replace(/^(-?)0\./, '$1.'));
  } else {
    for (let places = 3; places <= 8; places++) forms.push(roundedDecimal(r, places));
  }
  return forms;
}

/** Wrong entries close to r: off by one, by a little, a decimal too short or cut off. */
export function nearMisses(r: Rational): string[] {
  const misses = [
    r.add(Rational.ONE),
    r.sub(Rational.ONE),
    r.add(Rational.of(1, 1000)),
    r.neg().equals(r) ? r.add(Rational.of(1, 2)) : r.neg(),
  ].map((x) => x.toString());
  const exact = exactDecimal(r);
  if (exact === undefined) {
    misses.push(roundedDecimal(r, 2), roundedDecimal(r, 1));
    // Cut off instead of rounded, where that differs.
    const cut = roundedDecimal(
      r.sign() < 0 ? r.add(Rational.of(5, 10_000)) : r.sub(Rational.of(5, 10_000)),
      3,
    );
    if (cut !== roundedDecimal(r, 3)) misses.push(cut);
  } else if (exact.split('.')[1]!.length >= 2) {
    misses.push(roundedDecimal(r, exact.split('.')[1]!.length - 1));
  }
  return misses;
}
