import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  Rational,
  addPolynomial,
  derivativePolynomial,
  equalsPolynomial,
  evaluatePolynomial,
  formatPolynomial,
  multiplyPolynomial,
  scalePolynomial,
} from '../../src/math';
import type { Polynomial } from '../../src/math';
import { RUNS, parameter, smallRational } from './support';

const poly = (...coefficients: number[]): Polynomial => coefficients.map((c) => Rational.of(c));
const text = (p: Polynomial) => formatPolynomial(p);

describe('exact polynomials, highest power first', () => {
  it('evaluate by Horner: [2, -3, 0, 1] is 2t^3 - 3t^2 + 1', () => {
    const hermite1 = poly(2, -3, 0, 1);
    expect(evaluatePolynomial(hermite1, 0)).toBe(1);
    expect(evaluatePolynomial(hermite1, 1)).toBe(0);
    expect(evaluatePolynomial(hermite1, 0.5)).toBe(0.5);
    expect(evaluatePolynomial([], 3)).toBe(0);
  });

  it('differentiate, one coefficient shorter', () => {
    expect(text(derivativePolynomial(poly(2, -3, 0, 1)))).toBe('6t^2 - 6t');
    expect(text(derivativePolynomial(poly(7)))).toBe('0');
    expect(derivativePolynomial(poly(7))).toHaveLength(1);
  });

  it('add with the constant terms aligned, scale and multiply', () => {
    expect(text(addPolynomial(poly(1, 0, 0), poly(2, 3)))).toBe('t^2 + 2t + 3');
    expect(text(scalePolynomial(poly(1, -2), Rational.of(1, 2)))).toBe('(1/2)t - 1');
    const oneMinusT = poly(-1, 1);
    const cube = multiplyPolynomial(oneMinusT, multiplyPolynomial(oneMinusT, oneMinusT));
    expect(text(cube)).toBe('-t^3 + 3t^2 - 3t + 1');
    expect(multiplyPolynomial([], oneMinusT)).toEqual([]);
  });

  it('compare ignoring leading zeros', () => {
    expect(equalsPolynomial(poly(0, 0, 1, 2), poly(1, 2))).toBe(true);
    expect(equalsPolynomial(poly(1, 2), poly(1, 3))).toBe(false);
  });

  it('differentiate consistently with a central finite difference', () => {
    const anyPoly = fc.array(smallRational, { minLength: 1, maxLength: 6 });
    fc.assert(
      fc.property(anyPoly, parameter, (p, t) => {
        const h = 1e-5;
        const difference = (evaluatePolynomial(p, t + h) - evaluatePolynomial(p, t - h)) / (2 * h);
        const size = Math.max(1, ...p.map((c) => Math.abs(c.toNumber()))) * p.length ** 3;
        expect(Math.abs(evaluatePolynomial(derivativePolynomial(p), t) - difference)).toBeLessThan(
          1e-6 * size,
        );
      }),
      RUNS,
    );
  });

  it('multiply and add as functions of t do', () => {
    const anyPoly = fc.array(smallRational, { minLength: 1, maxLength: 5 });
    fc.assert(
      fc.property(anyPoly, anyPoly, parameter, (p, q, t) => {
        const [pt, qt] = [evaluatePolynomial(p, t), evaluatePolynomial(q, t)];
        const size = Math.max(1, Math.abs(pt), Math.abs(qt)) ** 2;
        expect(Math.abs(evaluatePolynomial(multiplyPolynomial(p, q), t) - pt * qt)).toBeLessThan(
          1e-9 * size,
        );
        expect(Math.abs(evaluatePolynomial(addPolynomial(p, q), t) - (pt + qt))).toBeLessThan(
          1e-9 * size,
        );
      }),
      RUNS,
    );
  });
});
