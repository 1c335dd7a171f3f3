import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  blendingValues,
  catmullRomBasis,
  coefficients,
  equalsExact,
  evaluate,
  geometryMatrix,
  hermiteBasis,
  hermiteFromCatmullRom,
  multiplyExact,
  scale,
  sub,
  toNumbers,
  velocity,
} from '../../src/math';
import { RUNS, asStrings, exactRows, expectClose, geometry, parameter, sizeOf } from './support';

describe('Catmull-Rom through the Hermite geometry', () => {
  it('converts G_cr to G_h = [P2, P3, (P3-P1)/2, (P4-P2)/2]', () => {
    expect(asStrings(hermiteFromCatmullRom())).toEqual([
      ['0', '1', '0', '0'],
      ['0', '0', '1', '0'],
      ['-1/2', '0', '1/2', '0'],
      ['0', '-1/2', '0', '1/2'],
    ]);
  });

  it('has M_cr = M_h · M_hcr = 1/2·[[-1,3,-3,1],[2,-5,4,-1],[-1,0,1,0],[0,2,0,0]]', () => {
    expect(asStrings(catmullRomBasis())).toEqual(
      asStrings(
        exactRows([
          ['-1/2', '3/2', '-3/2', '1/2'],
          ['1', '-5/2', '2', '-1/2'],
          ['-1/2', '0', '1/2', '0'],
          ['0', '1', '0', '0'],
        ]),
      ),
    );
    expect(
      equalsExact(multiplyExact(hermiteBasis(), hermiteFromCatmullRom()), catmullRomBasis()),
    ).toBe(true);
  });

  it("passes through P2 and P3 with the neighbours' chords as tangents", () => {
    const m = toNumbers(catmullRomBasis());
    fc.assert(
      fc.property(geometry, (g) => {
        const [p1, p2, p3, p4] = g;
        const c = coefficients(m, geometryMatrix(g));
        const size = sizeOf(g);
        expectClose(evaluate(c, 0), p2, size);
        expectClose(evaluate(c, 1), p3, size);
        expectClose(velocity(c, 0), scale(sub(p3, p1), 0.5), size);
        expectClose(velocity(c, 1), scale(sub(p4, p2), 0.5), size);
      }),
      RUNS,
    );
  });

  it('has blending functions summing to 1 (a translated polygon gives a translated curve)', () => {
    const m = toNumbers(catmullRomBasis());
    fc.assert(
      fc.property(parameter, (t) => {
        const sum = blendingValues(m, t).reduce((s, w) => s + w, 0);
        expect(sum).toBeCloseTo(1, 12);
      }),
      RUNS,
    );
  });
});
