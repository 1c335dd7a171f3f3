import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  basis,
  bernstein,
  bernsteinCurvePoint,
  bernsteinPolynomial,
  bezierBasis,
  binomial,
  coefficients,
  deCasteljau,
  elevateDegree,
  evaluate,
  evaluatePolynomial,
  formatPolynomial,
  geometryMatrix,
  geometryMatrix3,
  splitBezier,
  toNumbers,
} from '../../src/math';
import type { GeometryVector, GeometryVector3, Vec2 } from '../../src/math';
import { RUNS, expectClose, geometry, geometry3, parameter, point, sizeOf } from './support';

const degree = fc.integer({ min: 1, max: 12 });
const controlPolygon = fc.array(point, { minLength: 1, maxLength: 13 });

describe('Bernstein polynomials B_{i,n}(t) = C(n,i) t^i (1-t)^(n-i)', () => {
  it('use binomial coefficients', () => {
    expect([0, 1, 2, 3, 4].map((k) => binomial(4, k))).toEqual([1, 4, 6, 4, 1]);
    expect(binomial(3, -1)).toBe(0);
    expect(binomial(3, 4)).toBe(0);
    expect(binomial(60, 30)).toBe(118264581564861424);
    expect(() => binomial(-1, 0)).toThrow(RangeError);
    expect(() => binomial(2.5, 1)).toThrow(RangeError);
  });

  it('are, for n = 3, (1-t)^3, 3t(1-t)^2, 3t^2(1-t), t^3 in the power basis', () => {
    expect([0, 1, 2, 3].map((i) => formatPolynomial(bernsteinPolynomial(3, i)))).toEqual([
      '-t^3 + 3t^2 - 3t + 1',
      '3t^3 - 6t^2 + 3t',
      '-3t^3 + 3t^2',
      't^3',
    ]);
    expect(bernsteinPolynomial(5, 2)).toHaveLength(6);
    expect([0, 1, 2, 3].map((i) => bernstein(3, i, 0.5))).toEqual([1 / 8, 3 / 8, 3 / 8, 1 / 8]);
    expect(bernstein(3, 4, 0.5)).toBe(0);
    expect(bernstein(0, 0, 0.3)).toBe(1);
  });

  it('form a partition of unity for every degree 1..12', () => {
    fc.assert(
      fc.property(degree, parameter, (n, t) => {
        let sum = 0;
        for (let i = 0; i <= n; i++) sum += bernstein(n, i, t);
        expect(Math.abs(sum - 1)).toBeLessThan(1e-12);
      }),
      RUNS,
    );
  });

  it('are non-negative, symmetric (B_{i,n}(t) = B_{n-i,n}(1-t)) and peak at t = i/n', () => {
    fc.assert(
      fc.property(degree, parameter, (n, t) => {
        for (let i = 0; i <= n; i++) {
          const value = bernstein(n, i, t);
          expect(value).toBeGreaterThanOrEqual(0);
          expect(Math.abs(value - bernstein(n, n - i, 1 - t))).toBeLessThan(1e-12);
          expect(value).toBeLessThanOrEqual(bernstein(n, i, i / n) + 1e-15);
        }
      }),
      RUNS,
    );
  });

  it('in the power basis evaluate to the same values', () => {
    fc.assert(
      fc.property(degree, parameter, (n, t) => {
        for (let i = 0; i <= n; i++) {
          const fromPolynomial = evaluatePolynomial(bernsteinPolynomial(n, i), t);
          expect(Math.abs(fromPolynomial - bernstein(n, i, t))).toBeLessThan(1e-9);
        }
      }),
      RUNS,
    );
  });
});

describe("de Casteljau's construction", () => {
  it('returns every level, from the control polygon down to [Q(t)]', () => {
    const polygon: Vec2[] = [
      [0, 0],
      [0, 4],
      [4, 4],
      [4, 0],
    ];
    const levels = deCasteljau(polygon, 0.5);
    expect(levels.map((level) => level.length)).toEqual([4, 3, 2, 1]);
    expect(levels[1]).toEqual([
      [0, 2],
      [2, 4],
      [4, 2],
    ]);
    expect(levels[3]).toEqual([[2, 3]]);
    expect(deCasteljau([[1, 2]], 0.3)).toEqual([[[1, 2]]]);
    expect(() => deCasteljau([], 0)).toThrow(RangeError);
    expect(() => bernsteinCurvePoint([], 0)).toThrow(RangeError);
    expect(() => elevateDegree([])).toThrow(RangeError);
  });

  it('never hands out the control points themselves (even at t = 0)', () => {
    const polygon: Vec2[] = [
      [0, 0],
      [1, 1],
    ];
    const levels = deCasteljau(polygon, 0);
    expect(levels[0]?.[0]).not.toBe(polygon[0]);
    (levels[0]![0] as unknown as number[])[0] = 99;
    expect(polygon[0]).toEqual([0, 0]);
    expect(deCasteljau(polygon, 0)[1]).toEqual([[0, 0]]);
  });

  it('equals T · M_b · G_b for cubics', () => {
    const m = toNumbers(bezierBasis());
    fc.assert(
      fc.property(geometry, parameter, (g, t) => {
        const levels = deCasteljau(g, t);
        const q = levels.at(-1)?.[0] ?? [Number.NaN, Number.NaN];
        expectClose(q, evaluate(coefficients(m, geometryMatrix(g)), t), sizeOf(g));
      }),
      RUNS,
    );
  });

  it('equals the Bernstein-weighted sum Σ B_{i,n}(t) P_i for any degree', () => {
    fc.assert(
      fc.property(controlPolygon, parameter, (points, t) => {
        const q = deCasteljau(points, t).at(-1)?.[0] ?? [Number.NaN, Number.NaN];
        expectClose(q, bernsteinCurvePoint(points, t), sizeOf(points) * points.length, 1e-10);
      }),
      RUNS,
    );
  });
});

describe('degree elevation', () => {
  it('adds a control point and keeps the curve', () => {
    expect(
      elevateDegree([
        [0, 0],
        [3, 3],
      ]),
    ).toEqual([
      [0, 0],
      [1.5, 1.5],
      [3, 3],
    ]);
    fc.assert(
      fc.property(controlPolygon, parameter, (points, t) => {
        const elevated = elevateDegree(points);
        expect(elevated).toHaveLength(points.length + 1);
        expectClose(elevated[0] ?? [], points[0] ?? [], 1, 0); // the end points stay exactly
        expectClose(elevated.at(-1) ?? [], points.at(-1) ?? [], 1, 0);
        expectClose(
          bernsteinCurvePoint(elevated, t),
          bernsteinCurvePoint(points, t),
          sizeOf(points) * points.length,
          1e-10,
        );
      }),
      RUNS,
    );
  });
});

describe("splitting a cubic Bezier segment at t (de Casteljau's construction)", () => {
  it('gives two segments tracing Q on [0, t] and [t, 1], meeting exactly at Q(t), in the plane', () => {
    fc.assert(
      fc.property(geometry, parameter, parameter, (g, t, u) => {
        const [left, right] = splitBezier(g, t);
        const q = (rows: GeometryVector, at: number) =>
          evaluate(coefficients(basis('bezier').matrix, geometryMatrix(rows)), at);
        const size = sizeOf(g) * 20;
        expectClose(q(left, u), q(g, t * u), size);
        expectClose(q(right, u), q(g, t + (1 - t) * u), size);
        expect(left[3]).toEqual(right[0]);
        expect(left[0]).toEqual(g[0]);
        expect(right[3]).toEqual(g[3]);
        expect(left.every((row) => row.length === 2)).toBe(true);
      }),
      RUNS,
    );
  });

  it('and in space, every row keeping x, y and z', () => {
    fc.assert(
      fc.property(geometry3, parameter, parameter, (g, t, u) => {
        const [left, right] = splitBezier(g, t);
        const q = (rows: GeometryVector3, at: number) =>
          evaluate(coefficients(basis('bezier').matrix, geometryMatrix3(rows)), at);
        const size = sizeOf(g) * 20;
        expectClose(q(left, u), q(g, t * u), size);
        expectClose(q(right, u), q(g, t + (1 - t) * u), size);
        expect(left[3]).toEqual(right[0]);
        expect([...left, ...right].every((row) => row.length === 3)).toBe(true);
      }),
      RUNS,
    );
  });
});
