import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Rational, bernsteinPolynomial } from '../../src/math';
import { MAX_SEED } from '../../src/practice';
import { RUNS } from '../math/support';
import { answersOf, exercise } from './support';

const seeds = fc.integer({ min: 0, max: MAX_SEED });
const r = (n: number, d = 1) => Rational.of(n, d);

/** p(t) exactly by Horner (coefficients highest power first). */
const evaluate = (p: readonly Rational[], t: Rational) =>
  p.reduce((sum, c) => sum.mul(t).add(c), r(0));

describe('bernstein', () => {
  it('seed 42: B_{4,5}(1/2) = 5·(1/2)^4·(1/2) = 5/32, largest at 4/5 (by hand)', () => {
    const e = exercise('bernstein', 42);
    expect(answersOf(e, 'value')).toEqual([['5/32']]);
    expect(answersOf(e, 'peak')).toEqual([['4/5']]);
    expect(e.live.params).toEqual({ scene: 'bernstein', n: '5', t: '0.5', i: '4' });
  });

  it('seed 7: B_{2,5}(1/2) = 10·(1/2)^2·(1/2)^3 = 10/32 = 5/16, largest at 2/5 (by hand)', () => {
    const e = exercise('bernstein', 7);
    expect(answersOf(e, 'value')).toEqual([['5/16']]);
    expect(answersOf(e, 'peak')).toEqual([['2/5']]);
  });

  it('seed 100: B_{2,2}(1/3) = (1/3)^2 = 1/9, largest at the end, t = 1 (by hand)', () => {
    const e = exercise('bernstein', 100);
    expect(answersOf(e, 'value')).toEqual([['1/9']]);
    expect(answersOf(e, 'peak')).toEqual([['1']]);
  });

  it('the value is the power-basis polynomial at t, and the peak beats every other t on a fine grid (1000 seeds)', () => {
    const degrees = new Set<number>();
    fc.assert(
      fc.property(seeds, (seed) => {
        const e = exercise('bernstein', seed);
        if (e.data.kind !== 'bernstein') throw new Error('kind');
        const { n, i, t } = e.data;
        degrees.add(n);
        expect(n).toBeGreaterThanOrEqual(2);
        expect(n).toBeLessThanOrEqual(5);
        const p = bernsteinPolynomial(n, i);
        expect(answersOf(e, 'value')).toEqual([[evaluate(p, t).toString()]]);
        const peak = Rational.parse(answersOf(e, 'peak')[0]![0]!)!;
        const top = evaluate(p, peak);
        // One maximum: strictly above every other grid point of [0, 1] (steps of 1/60).
        for (let k = 0; k <= 60; k++) {
          const s = r(k, 60);
          if (!s.equals(peak)) expect(evaluate(p, s).compare(top)).toBe(-1);
        }
      }),
      RUNS,
    );
    expect([...degrees].sort()).toEqual([2, 3, 4, 5]);
  });
});
