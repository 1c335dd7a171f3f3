import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  BASIS_IDS,
  basis,
  bernsteinPolynomial,
  bezierBasis,
  blendingDerivativeValues,
  blendingPolynomials,
  blendingSecondDerivativeValues,
  blendingValues,
  derivativePolynomial,
  equalsPolynomial,
  evaluatePolynomial,
  formatPolynomial,
  hermiteBasis,
  sampleBlending,
  toNumbers,
} from '../../src/math';
import { RUNS, expectClose, parameter } from './support';

describe('blending functions B(t) = T(t) · M', () => {
  it('are, for Hermite, 2t^3-3t^2+1, -2t^3+3t^2, t^3-2t^2+t, t^3-t^2', () => {
    expect(blendingPolynomials(hermiteBasis()).map((p) => formatPolynomial(p))).toEqual([
      '2t^3 - 3t^2 + 1',
      '-2t^3 + 3t^2',
      't^3 - 2t^2 + t',
      't^3 - t^2',
    ]);
  });

  it('are, for Bezier, the Bernstein polynomials (1-t)^3, 3t(1-t)^2, 3t^2(1-t), t^3', () => {
    const bezier = blendingPolynomials(bezierBasis());
    bezier.forEach((p, i) => expect(equalsPolynomial(p, bernsteinPolynomial(3, i))).toBe(true));
    expect(bezier.map((p) => formatPolynomial(p))).toEqual([
      '-t^3 + 3t^2 - 3t + 1',
      '3t^3 - 6t^2 + 3t',
      '-3t^3 + 3t^2',
      't^3',
    ]);
  });

  it('are sampled for a plot at evenly spaced t, with the range they span together with [0, 1]', () => {
    const m = toNumbers(hermiteBasis());
    const { values, min, max } = sampleBlending(m, 5);
    expect(values.map((v) => [...v])).toEqual(
      [0, 1, 2, 3].map((j) => [0, 0.25, 0.5, 0.75, 1].map((t) => blendingValues(m, t)[j])),
    );
    // Hermite's tangent weights dip to -4/27 at t = 2/3 (between samples) and reach 4/27 at 1/3.
    expect(min).toBe(Math.min(...values.flatMap((v) => [...v])));
    expect(max).toBe(1);
    expect(min).toBeLessThan(0);
    const bspline = sampleBlending(basis('bspline').matrix, 3);
    expect([bspline.min, bspline.max]).toEqual([0, 1]);
    expect(() => sampleBlending(m, 1)).toThrow(RangeError);
  });

  it('weigh Hermite geometry at t = 1/2 by [1/2, 1/2, 1/8, -1/8]', () => {
    expect(blendingValues(toNumbers(hermiteBasis()), 0.5)).toEqual([0.5, 0.5, 0.125, -0.125]);
  });

  it('weigh Bezier points at t = 1/2 by [1/8, 3/8, 3/8, 1/8]', () => {
    expect(blendingValues(toNumbers(bezierBasis()), 0.5)).toEqual([0.125, 0.375, 0.375, 0.125]);
  });

  it('sum to 1 for every basis of points (partition of unity: Bezier, B-spline, Catmull-Rom)', () => {
    fc.assert(
      fc.property(
        fc.constantFrom('bezier', 'bspline', 'catmull-rom' as const),
        parameter,
        (id, t) => {
          const sum = blendingValues(basis(id).matrix, t).reduce((s, w) => s + w, 0);
          expect(Math.abs(sum - 1)).toBeLessThan(1e-12);
        },
      ),
      RUNS,
    );
  });

  it('have values equal to their polynomials, and derivatives equal to the derivatives', () => {
    fc.assert(
      fc.property(fc.constantFrom(...BASIS_IDS), parameter, (id, t) => {
        const b = basis(id);
        const polynomials = blendingPolynomials(b.exact);
        const at = (f: (p: (typeof polynomials)[number]) => number) => polynomials.map(f);
        expectClose(
          blendingValues(b.matrix, t),
          at((p) => evaluatePolynomial(p, t)),
        );
        expectClose(
          blendingDerivativeValues(b.matrix, t),
          at((p) => evaluatePolynomial(derivativePolynomial(p), t)),
        );
        expectClose(
          blendingSecondDerivativeValues(b.matrix, t),
          at((p) => evaluatePolynomial(derivativePolynomial(derivativePolynomial(p)), t)),
        );
      }),
      RUNS,
    );
  });

  it('write into a caller buffer when one is given (no allocation on the hot path)', () => {
    const out = [9, 9, 9, 9, 9, 9];
    const m = toNumbers(hermiteBasis());
    expect(blendingValues(m, 0, out)).toBe(out);
    expect(out).toEqual([1, 0, 0, 0]);
    expect(blendingDerivativeValues(m, 0, out)).toEqual([0, 0, 1, 0]);
    expect(blendingSecondDerivativeValues(m, 0, out)).toEqual([-6, 6, -4, -2]);
  });

  it('need a 4×4 basis matrix', () => {
    expect(() => blendingPolynomials(hermiteBasis().slice(1))).toThrow(RangeError);
    expect(() => blendingValues([[1]], 0)).toThrow(RangeError);
  });
});
