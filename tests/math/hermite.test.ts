import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  acceleration,
  basisFromConstraints,
  coefficients,
  constraintMatrix,
  constraintName,
  equalsExact,
  evaluate,
  geometryMatrix,
  hermiteBasis,
  hermiteConstraints,
  rationalMatrix,
  toNumbers,
  velocity,
} from '../../src/math';
import { RUNS, asStrings, expectClose, geometry, sizeOf, tryToMutate, writable } from './support';

const M_H = rationalMatrix([
  [2, -2, 1, 1],
  [-3, 3, -2, -1],
  [0, 0, 1, 0],
  [1, 0, 0, 0],
]);

describe('the Hermite basis M_h', () => {
  it("is derived from Q(0), Q(1), Q'(0), Q'(1) — geometry order P1; P4; R1; R4", () => {
    expect(hermiteConstraints.map(constraintName)).toEqual(['Q(0)', 'Q(1)', "Q'(0)", "Q'(1)"]);
    expect(asStrings(constraintMatrix(hermiteConstraints))).toEqual([
      ['0', '0', '0', '1'],
      ['1', '1', '1', '1'],
      ['0', '0', '1', '0'],
      ['3', '2', '1', '0'],
    ]);
  });

  it('equals the lecture: [[2,-2,1,1],[-3,3,-2,-1],[0,0,1,0],[1,0,0,0]]', () => {
    expect(asStrings(hermiteBasis())).toEqual(asStrings(M_H));
    const derived = basisFromConstraints(hermiteConstraints);
    expect(derived.kind === 'inverse' && equalsExact(derived.inverse, M_H)).toBe(true);
  });

  it('is memoised and cannot be altered by a caller', () => {
    const first = hermiteBasis();
    expect(hermiteBasis()).toBe(first);
    tryToMutate(() => {
      (writable(first)[0] ?? [])[0] = 'garbage';
    });
    tryToMutate(() => {
      (hermiteConstraints as unknown[]).pop();
    });
    expect(asStrings(hermiteBasis())).toEqual(asStrings(M_H));
    expect(hermiteConstraints).toHaveLength(4);
  });

  it("interpolates: Q(0) = P1, Q(1) = P4, Q'(0) = R1, Q'(1) = R4", () => {
    const m = toNumbers(hermiteBasis());
    fc.assert(
      fc.property(geometry, (g) => {
        const [p1, p4, r1, r4] = g;
        const c = coefficients(m, geometryMatrix(g));
        const size = sizeOf(g);
        expectClose(evaluate(c, 0), p1, size);
        expectClose(evaluate(c, 1), p4, size);
        expectClose(velocity(c, 0), r1, size);
        expectClose(velocity(c, 1), r4, size);
        // Q''(0) = -6 P1 + 6 P4 - 4 R1 - 2 R4, from T''(0)·M_h = 2·(row b of M_h).
        const expected = [0, 1].map((j) => -6 * p1[j]! + 6 * p4[j]! - 4 * r1[j]! - 2 * r4[j]!);
        expectClose(acceleration(c, 0), expected, size * 20);
      }),
      RUNS,
    );
  });
});
