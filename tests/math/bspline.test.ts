import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  Rational,
  add,
  blendingValues,
  bsplineBasis,
  coefficients,
  equalsExact,
  evaluate,
  geometryMatrix,
  hermiteBasis,
  hermiteFromBSpline,
  multiplyExact,
  scale,
  sub,
  toNumbers,
  velocity,
} from '../../src/math';
import { RUNS, asStrings, expectClose, geometry, parameter, sizeOf } from './support';

describe('the uniform cubic B-spline through the Hermite geometry', () => {
  it('has the golden M_bs = 1/6·[[-1,3,-3,1],[3,-6,3,0],[-3,0,3,0],[1,4,1,0]]', () => {
    const sixth = (rows: number[][]) => rows.map((row) => row.map((x) => Rational.of(x, 6)));
    expect(asStrings(bsplineBasis())).toEqual(
      asStrings(
        sixth([
          [-1, 3, -3, 1],
          [3, -6, 3, 0],
          [-3, 0, 3, 0],
          [1, 4, 1, 0],
        ]),
      ),
    );
    expect(equalsExact(multiplyExact(hermiteBasis(), hermiteFromBSpline()), bsplineBasis())).toBe(
      true,
    );
  });

  it("starts at (P1 + 4P2 + P3)/6 with Q'(0) = (P3 - P1)/2, ends at (P2 + 4P3 + P4)/6 with Q'(1) = (P4 - P2)/2", () => {
    const m = toNumbers(bsplineBasis());
    fc.assert(
      fc.property(geometry, (g) => {
        const [p1, p2, p3, p4] = g;
        const c = coefficients(m, geometryMatrix(g));
        const size = sizeOf(g);
        expectClose(evaluate(c, 0), scale(add(add(p1, scale(p2, 4)), p3), 1 / 6), size);
        expectClose(evaluate(c, 1), scale(add(add(p2, scale(p3, 4)), p4), 1 / 6), size);
        expectClose(velocity(c, 0), scale(sub(p3, p1), 0.5), size);
        expectClose(velocity(c, 1), scale(sub(p4, p2), 0.5), size);
      }),
      RUNS,
    );
  });

  it('has non-negative blending functions that sum to 1 (partition of unity)', () => {
    const m = toNumbers(bsplineBasis());
    fc.assert(
      fc.property(parameter, (t) => {
        const weights = blendingValues(m, t);
        for (const w of weights) expect(w).toBeGreaterThanOrEqual(-1e-15);
        expect(weights.reduce((s, w) => s + w, 0)).toBeCloseTo(1, 12);
      }),
      RUNS,
    );
  });
});
