import { describe, expect, it } from 'vitest';
import {
  KIND_IDS,
  MIXED_SIZE,
  SETS,
  SET_IDS,
  isSeed,
  isSetId,
  practiceSet,
} from '../../src/practice';

describe('sets', () => {
  it('review has every kind once, in the order of the lecture', () => {
    const kinds = practiceSet('review', 7).items.map((item) => item.kind);
    expect([...kinds].sort()).toEqual([...KIND_IDS].sort());
    expect(kinds.indexOf('hermite-point')).toBeLessThan(kinds.indexOf('continuity'));
    expect(kinds.indexOf('continuity')).toBeLessThan(kinds.indexOf('bezier-hermite'));
    expect(kinds.at(-1)).toBe('matching');
  });

  it('are the same for the same seed, other for another seed, and no two sets share an exercise', () => {
    for (const id of SET_IDS) {
      expect(practiceSet(id, 7)).toEqual(practiceSet(id, 7));
      expect(practiceSet(id, 7).items).not.toEqual(practiceSet(id, 8).items);
      practiceSet(id, 7).items.forEach((item) => expect(isSeed(item.seed)).toBe(true));
    }
    const all = SET_IDS.flatMap((id) => practiceSet(id, 7).items.map((i) => `${i.kind}:${i.seed}`));
    expect(new Set(all).size).toBe(all.length);
  });

  it('mixed draws its kinds from the seed, never one kind twice in a row', () => {
    const seen = new Set<string>();
    for (let seed = 0; seed < 200; seed++) {
      const kinds = practiceSet('mixed', seed).items.map((item) => item.kind);
      expect(kinds).toHaveLength(MIXED_SIZE);
      kinds.slice(1).forEach((kind, i) => expect(kind).not.toBe(kinds[i]));
      kinds.forEach((k) => seen.add(k));
    }
    expect(seen.size).toBe(KIND_IDS.length);
  });

  it('are described, and known by id', () => {
    expect(SETS.map((s) => s.id)).toEqual(['review', 'procedure', 'hermite', 'bezier', 'mixed']);
    SETS.forEach((s) => expect(s.title && s.description).toBeTruthy());
    expect(isSetId('review')).toBe(true);
    expect(isSetId('Review')).toBe(false);
    expect(() => practiceSet('review', -1)).toThrow(RangeError);
  });
});
