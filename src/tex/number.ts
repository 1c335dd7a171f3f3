/** TeX for the numbers the matrices show (PRODUCT.md: exact fractions, or decimals to 3 places). */
import type { Rational } from '../math/rational';
import { formatDecimal, formatPoint } from '../math/format';

/** An exact rational as TeX: `3`, `-\frac{3}{2}`; `\tfrac` keeps matrix rows compact. */
export function rationalTex(r: Rational, style: 'frac' | 'tfrac' = 'frac'): string {
  if (r.den === 1n) return r.num.toString();
  const sign = r.num < 0n ? '-' : '';
  const num = r.num < 0n ? -r.num : r.num;
  return `${sign}\\${style}{${num}}{${r.den}}`;
}

/** A geometry-derived number as TeX, rounded for display (`1.333`, `-0.5`, `0`). */
export function decimalTex(x: number): string {
  return formatDecimal(x);
}

/** A point or vector in a formula, "(2,\\,3)": formatPoint with a thin space after the comma. */
export function pointTex(p: ArrayLike<number>): string {
  return formatPoint(p, decimalTex, ',\\,');
}
