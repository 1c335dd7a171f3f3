import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Rational } from '../../src/math';
import { MAX_SEED, generateExercise } from '../../src/practice';
import { RUNS } from '../math/support';
import { answersOf, exercise } from './support';

const seeds = fc.integer({ min: 0, max: MAX_SEED });
const r = (n: number, d = 1) => Rational.of(n, d);

/** The Hermite blending functions as ERRATA.md lists them, and their derivatives, written out. */
function hermiteWeights(t: Rational, derivative: 0 | 1): Rational[] {
  const [t2, t3] = [t.mul(t), t.mul(t).mul(t)];
  if (derivative === 0)
    return [
      r(2).mul(t3).sub(r(3).mul(t2)).add(r(1)), // 2t^3 - 3t^2 + 1
      r(-2).mul(t3).add(r(3).mul(t2)), // -2t^3 + 3t^2
      t3.sub(r(2).mul(t2)).add(t), // t^3 - 2t^2 + t
      t3.sub(t2), // t^3 - t^2
    ];
  return [
    r(6).mul(t2).sub(r(6).mul(t)),
    r(-6).mul(t2).add(r(6).mul(t)),
    r(3).mul(t2).sub(r(4).mul(t)).add(r(1)),
    r(3).mul(t2).sub(r(2).mul(t)),
  ];
}

describe('hermite-point', () => {
  it('seed 2: P1 (6,6), P4 (0,4), R1 (3,0), R4 (-1,0) at t = 1/2 (by hand)', () => {
    // weights 1/2, 1/2, 1/8, -1/8: x = 3 + 0 + 3/8 + 1/8, y = 3 + 2
    expect(answersOf(exercise('hermite-point', 2), 'Q')).toEqual([['7/2', '5']]);
  });

  it('seed 7: P1 (3,2), P4 (0,4), R1 (3,1), R4 (-3,-3) at t = 3/4 (by hand)', () => {
    // weights 10/64, 54/64, 3/64, -9/64: x = (30 + 9 + 27)/64, y = (20 + 216 + 3 + 27)/64
    expect(answersOf(exercise('hermite-point', 7), 'Q')).toEqual([['33/32', '133/32']]);
    expect(exercise('hermite-point', 7).live.params).toEqual({
      scene: 'hermite',
      g: '3,2;0,4;3,1;-3,-3',
      t: '0.75',
    });
  });

  it('Q(t) is the weighted sum with the lecture’s blending polynomials (1000 seeds)', () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const e = exercise('hermite-point', seed);
        if (e.data.kind !== 'hermite-point') throw new Error('kind');
        const { g, t } = e.data;
        const w = hermiteWeights(t, 0);
        const q = [0, 1].map((j) =>
          w.reduce((sum, wi, i) => sum.add(wi.mul(g[i]![j]!)), r(0)).toString(),
        );
        expect(answersOf(e, 'Q')).toEqual([q]);
        // Never an end, where the question is trivial; tangents are never zero.
        expect(t.isZero() || t.equals(r(1))).toBe(false);
        expect(g.slice(2).every((row) => row.some((x) => !x.isZero()))).toBe(true);
      }),
      RUNS,
    );
  });
});

describe('hermite-weights', () => {
  it('seed 7: the weights at t = 1/3 (by hand: 20/27, 7/27, 4/27, -2/27)', () => {
    expect(answersOf(exercise('hermite-weights', 7), 'B')).toEqual([
      ['20/27', '7/27', '4/27', '-2/27'],
    ]);
  });

  it('the velocity weights at t = 1/2 (by hand: 6t²-6t = -3/2, 3/2, 3t²-4t+1 = -1/4, 3t²-2t = -1/4)', () => {
    let seed = 0;
    for (; seed < 100; seed++) {
      const e = generateExercise('hermite-weights', seed);
      if (e.data.kind === 'hermite-weights' && e.data.derivative === 1 && e.data.t.equals(r(1, 2)))
        break;
    }
    expect(seed).toBeLessThan(100);
    expect(answersOf(exercise('hermite-weights', seed), 'B')).toEqual([
      ['-3/2', '3/2', '-1/4', '-1/4'],
    ]);
  });

  it('are the lecture’s polynomials (or their derivatives) at t (1000 seeds)', () => {
    const derivatives = new Set<number>();
    fc.assert(
      fc.property(seeds, (seed) => {
        const e = exercise('hermite-weights', seed);
        if (e.data.kind !== 'hermite-weights') throw new Error('kind');
        derivatives.add(e.data.derivative);
        expect(answersOf(e, 'B')).toEqual([
          hermiteWeights(e.data.t, e.data.derivative).map(String),
        ]);
      }),
      RUNS,
    );
    expect([...derivatives].sort()).toEqual([0, 1]);
  });
});
