import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Rational } from '../../src/math';
import { MAX_SEED } from '../../src/practice';
import { RUNS } from '../math/support';
import { answersOf, exercise } from './support';

const seeds = fc.integer({ min: 0, max: MAX_SEED });

describe('power-basis', () => {
  it('seed 7: C = [4 -4; -3 -4; -3 4; -3 1] at t = 1/3 (worked by hand)', () => {
    const e = exercise('power-basis', 7);
    // x = 4/27 - 3/9 - 3/3 - 3 = (4 - 9 - 27 - 81)/27; y = -4/27 - 4/9 + 4/3 + 1 = (-4 - 12 + 36 + 27)/27
    expect(answersOf(e, 'Q')).toEqual([['-113/27', '47/27']]);
    // x' = 3(1/9)4 + 2(1/3)(-3) - 3 = 4/3 - 2 - 3; y' = -4/3 - 8/3 + 4
    expect(answersOf(e, "Q'")).toEqual([['-11/3', '0']]);
    expect(e.live.params).toEqual({
      scene: 'cubic',
      C: '4,-4;-3,-4;-3,4;-3,1',
      t: '0.3333333333333333',
    });
  });

  it('seed 3: C = [2 1; -4 0; -2 -2; 2 3] at t = 2/3 (worked by hand)', () => {
    const e = exercise('power-basis', 3);
    // T = [8/27 4/9 2/3 1]: x = 16/27 - 48/27 - 36/27 + 54/27, y = 8/27 - 36/27 + 81/27
    expect(answersOf(e, 'Q')).toEqual([['-14/27', '53/27']]);
    // T' = [4/3 4/3 1 0]: x' = 8/3 - 16/3 - 2, y' = 4/3 - 2
    expect(answersOf(e, "Q'")).toEqual([['-14/3', '-2/3']]);
  });

  it('Q(t) and Q′(t) are each column of C evaluated by Horner’s rule, exactly (1000 seeds)', () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const e = exercise('power-basis', seed);
        if (e.data.kind !== 'power-basis') throw new Error('kind');
        const { c, t } = e.data;
        const column = (j: number) => c.map((row) => row[j] as Rational);
        const horner = ([a, b, cc, d]: Rational[]) =>
          a!.mul(t).add(b!).mul(t).add(cc!).mul(t).add(d!);
        const slope = ([a, b, cc]: Rational[]) =>
          Rational.of(3).mul(a!).mul(t).add(Rational.of(2).mul(b!)).mul(t).add(cc!);
        const [x, y] = [column(0), column(1)];
        expect(answersOf(e, 'Q')).toEqual([[horner(x).toString(), horner(y).toString()]]);
        expect(answersOf(e, "Q'")).toEqual([[slope(x).toString(), slope(y).toString()]]);
        // A cubic: the t^3 row is not zero.
        expect(c[0]!.some((v) => !v.isZero())).toBe(true);
      }),
      RUNS,
    );
  });
});
