/** Exact polynomials in t, coefficients highest power first, as T = [t^3 t^2 t 1] orders them. */

import { Rational } from './rational.js';

/** p[0]·t^n + … + p[n]; [2, -3, 0, 1] is 2t^3 - 3t^2 + 1. */
export type Polynomial = readonly Rational[];

/** p(t) by Horner's rule. */
export function evaluatePolynomial(p: Polynomial, t: number): number {
  let value = 0;
  for (const coefficient of p) value = value * t + coefficient.toNumber();
  return value;
}

/** dp/dt; one coefficient shorter ([0] for a constant). */
export function derivativePolynomial(p: Polynomial): Polynomial {
  const degree = p.length - 1;
  if (degree < 1) return [Rational.ZERO];
  return p.slice(0, degree).map((coefficient, i) => coefficient.mul(Rational.of(degree - i)));
}

/** p with leading zeros to `length` coefficients, so powers line up from the constant term. */
function padded(p: Polynomial, length: number): Rational[] {
  return [...new Array<Rational>(Math.max(0, length - p.length)).fill(Rational.ZERO), ...p];
}

/** p + q. */
export function addPolynomial(p: Polynomial, q: Polynomial): Polynomial {
  const length = Math.max(p.length, q.length);
  const qPadded = padded(q, length);
  return padded(p, length).map((x, i) => x.add(qPadded[i] ?? Rational.ZERO));
}

/** s·p. */
export function scalePolynomial(p: Polynomial, s: Rational): Polynomial {
  return p.map((x) => x.mul(s));
}

/** p · q (highest-first indices add just like lowest-first ones). */
export function multiplyPolynomial(p: Polynomial, q: Polynomial): Polynomial {
  if (p.length === 0 || q.length === 0) return [];
  const product = new Array<Rational>(p.length + q.length - 1).fill(Rational.ZERO);
  p.forEach((x, i) =>
    q.forEach((y, j) => {
      product[i + j] = (product[i + j] ?? Rational.ZERO).add(x.mul(y));
    }),
  );
  return product;
}

/** p = q as polynomials (leading zeros don't matter). */
export function equalsPolynomial(p: Polynomial, q: Polynomial): boolean {
  const length = Math.max(p.length, q.length);
  const qPadded = padded(q, length);
  return padded(p, length).every((x, i) => qPadded[i]?.equals(x) === true);
}
