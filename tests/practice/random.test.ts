import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { MAX_SEED, Random, deriveSeed, hashString, isSeed, mix32 } from '../../src/practice/random';
import { RUNS } from '../math/support';

/** mulberry32 as it is usually published (Tommy Ettinger's, in floats), to check ours against. */
function reference(seed: number): () => number {
  let a = seed;
  return () => {
    let t = (a += 0x6d2b79f5);
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

describe('Random', () => {
  it('is mulberry32: the same stream as the published generator', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: MAX_SEED }), (seed) => {
        const ours = new Random(seed);
        const theirs = reference(seed);
        for (let i = 0; i < 20; i++) expect(ours.nextUint32() / 4294967296).toBe(theirs());
      }),
      RUNS,
    );
  });

  it('gives the same draws for the same seed, and other draws for another', () => {
    const draw = (seed: number) => {
      const r = new Random(seed);
      return Array.from({ length: 8 }, () => r.int(0, 1000));
    };
    expect(draw(7)).toEqual(draw(7));
    expect(draw(7)).not.toEqual(draw(8));
  });

  it('stays in range and reaches both ends', () => {
    const r = new Random(1);
    const seen = new Set<number>();
    for (let i = 0; i < 2000; i++) {
      const x = r.int(-3, 3);
      expect(x).toBeGreaterThanOrEqual(-3);
      expect(x).toBeLessThanOrEqual(3);
      seen.add(x);
    }
    expect([...seen].sort((a, b) => a - b)).toEqual([-3, -2, -1, 0, 1, 2, 3]);
    for (let i = 0; i < 200; i++) expect(r.nonZero(-1, 1)).not.toBe(0);
  });

  it('is close to uniform (7 values, 70,000 draws, each within 5% of 10,000)', () => {
    const r = new Random(12345);
    const counts = new Array<number>(7).fill(0);
    for (let i = 0; i < 70_000; i++) counts[r.below(7)]!++;
    for (const c of counts) expect(Math.abs(c - 10_000)).toBeLessThan(500);
  });

  it('shuffles into a permutation and refuses empty picks and bad ranges', () => {
    const r = new Random(3);
    expect(
      r
        .shuffle([1, 2, 3, 4, 5])
        .slice()
        .sort((a, b) => a - b),
    ).toEqual([1, 2, 3, 4, 5]);
    expect(() => r.pick([])).toThrow(RangeError);
    expect(() => r.below(0)).toThrow(RangeError);
  });

  it('salts each kind differently, and derives unrelated item seeds', () => {
    expect(hashString('power-basis')).not.toBe(hashString('hermite-point'));
    expect(Random.forExercise('a', 7).nextUint32()).not.toBe(
      Random.forExercise('b', 7).nextUint32(),
    );
    const items = Array.from({ length: 10 }, (_, i) => deriveSeed(7, i));
    expect(new Set(items).size).toBe(10);
    items.forEach((s) => expect(isSeed(s)).toBe(true));
    expect(mix32(0)).toBe(0); // the finaliser fixes 0; deriveSeed never feeds it a bare 0 index
    expect(deriveSeed(0, 0)).not.toBe(0);
  });

  it('knows what a seed is', () => {
    expect(isSeed(0)).toBe(true);
    expect(isSeed(MAX_SEED)).toBe(true);
    expect(isSeed(MAX_SEED + 1)).toBe(false);
    expect(isSeed(-1)).toBe(false);
    expect(isSeed(1.5)).toBe(false);
    expect(isSeed(Number.NaN)).toBe(false);
  });
});
