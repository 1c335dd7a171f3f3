import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { PracticeLocation } from '../../src/practice';
import {
  DEFAULT_LOCATION,
  MAX_SEED,
  exerciseAt,
  exerciseIdAt,
  generateExercise,
  givensKey,
  nextLocation,
  nextSeed,
  parseSeed,
  practiceParams,
  practiceSet,
  previousLocation,
  readPracticeLocation,
} from '../../src/practice';
import { KIND_IDS } from '../../src/practice';
import { RUNS } from '../math/support';

const read = (query: string) => readPracticeLocation(new URLSearchParams(query));

describe('the practice URL', () => {
  it('reads one exercise, a set item, and nothing as the default', () => {
    expect(read('kind=hermite-point&seed=7')).toEqual({
      location: { mode: 'single', kind: 'hermite-point', seed: 7 },
      messages: [],
    });
    expect(read('set=review&seed=7&item=4')).toEqual({
      location: { mode: 'set', set: 'review', seed: 7, item: 3 },
      messages: [],
    });
    expect(read('')).toEqual({ location: DEFAULT_LOCATION, messages: [] });
    // A set link naming a kind opens that kind's item.
    expect(read('set=review&seed=7&kind=bernstein').location).toMatchObject({ item: 8 });
  });

  it('says politely what it ignored, and uses the rest', () => {
    expect(read('kind=hermite-pint&seed=7')).toEqual({
      location: { mode: 'single', kind: 'power-basis', seed: 7 },
      messages: [
        'Unknown exercise kind “hermite-pint” ignored; the kinds are power-basis, constraint-row, basis-matrix, hermite-point, hermite-weights, bezier-hermite, de-casteljau, bernstein, continuity, matching.',
      ],
    });
    expect(read('kind=bernstein&seed=-3').messages).toEqual([
      'seed=“-3” was ignored: a seed is a whole number from 0 to 4294967295. Showing seed 1.',
    ]);
    expect(read('set=reveiw&seed=2').location).toEqual({
      mode: 'single',
      kind: 'power-basis',
      seed: 2,
    });
    expect(read('set=review&item=11').messages).toEqual([
      'item=“11” was ignored: the set “review” has items 1 to 10.',
    ]);
    expect(parseSeed('4294967296')).toBeUndefined();
    expect(parseSeed(' 42 ')).toBe(42);
    expect(parseSeed('0x10')).toBeUndefined();
    expect(parseSeed('1e3')).toBeUndefined();
  });

  it('writes what it reads (1000 locations)', () => {
    const location: fc.Arbitrary<PracticeLocation> = fc.oneof(
      fc.record({
        mode: fc.constant('single' as const),
        kind: fc.constantFrom(...KIND_IDS),
        seed: fc.integer({ min: 0, max: MAX_SEED }),
      }),
      fc.record({
        mode: fc.constant('set' as const),
        set: fc.constantFrom(
          'review' as const,
          'hermite' as const,
          'bezier' as const,
          'procedure' as const,
        ),
        seed: fc.integer({ min: 0, max: MAX_SEED }),
        item: fc.integer({ min: 0, max: 5 }),
      }),
    );
    fc.assert(
      fc.property(location, (loc) => {
        const params = practiceParams(loc);
        expect(params.scene).toBe('practice');
        expect(read(new URLSearchParams(params).toString())).toEqual({
          location: loc,
          messages: [],
        });
      }),
      RUNS,
    );
  });

  it('never throws on any query', () => {
    fc.assert(
      fc.property(
        fc.dictionary(fc.constantFrom('kind', 'seed', 'set', 'item', 'x'), fc.string()),
        (query) => {
          const { location } = readPracticeLocation(new URLSearchParams(query));
          exerciseAt(location);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('opens the exercise a set item names', () => {
    const item = practiceSet('review', 7).items[3]!;
    const loc: PracticeLocation = { mode: 'set', set: 'review', seed: 7, item: 3 };
    expect(exerciseIdAt(loc)).toEqual(item);
    expect(givensKey(exerciseAt(loc))).toBe(givensKey(generateExercise(item.kind, item.seed)));
  });
});

describe('the next exercise', () => {
  it('goes to the next seed with other numbers, deterministically', () => {
    for (const kind of KIND_IDS) {
      for (const seed of [0, 7, 41, MAX_SEED]) {
        const next = nextSeed(kind, seed);
        expect(next).toBe(nextSeed(kind, seed));
        expect(givensKey(generateExercise(kind, next))).not.toBe(
          givensKey(generateExercise(kind, seed)),
        );
      }
    }
    expect(nextSeed('power-basis', MAX_SEED)).toBeLessThan(10); // wraps around
    expect(nextLocation({ mode: 'single', kind: 'bernstein', seed: 7 })).toEqual({
      mode: 'single',
      kind: 'bernstein',
      seed: nextSeed('bernstein', 7),
    });
  });

  it('walks a set item by item, then on to the set with the next seed', () => {
    let loc: PracticeLocation = { mode: 'set', set: 'hermite', seed: 7, item: 0 };
    expect(previousLocation(loc)).toBeUndefined();
    for (let i = 1; i < 6; i++) {
      loc = nextLocation(loc);
      expect(loc).toEqual({ mode: 'set', set: 'hermite', seed: 7, item: i });
    }
    expect(previousLocation(loc)).toEqual({ mode: 'set', set: 'hermite', seed: 7, item: 4 });
    expect(nextLocation(loc)).toEqual({ mode: 'set', set: 'hermite', seed: 8, item: 0 });
    expect(previousLocation({ mode: 'single', kind: 'bernstein', seed: 7 })).toBeUndefined();
  });

  it('names every part it ignores: a bad kind beside a set, an item without a set, spaces as given', () => {
    const set = read('set=review&item=3&kind=bogus');
    expect(set.location).toEqual(read('set=review&item=3').location);
    expect(set.messages).toHaveLength(1);
    expect(set.messages[0]).toMatch(/^Unknown exercise kind “bogus” ignored/);
    expect(read('set=review&kind=bogus').messages[0]).toMatch(/^Unknown exercise kind “bogus”/);
    const single = read('kind=bezier-hermite&item=zz');
    expect(single.location).toEqual({ mode: 'single', kind: 'bezier-hermite', seed: 1 });
    expect(single.messages).toEqual([
      'item=“zz” was ignored: only a practice set has numbered items.',
    ]);
    // Quoted as the URL gave it, as every scene quotes a URL's value.
    expect(read('kind=%20bogus%20').messages[0]).toMatch(/^Unknown exercise kind “ bogus ”/);
  });
});
