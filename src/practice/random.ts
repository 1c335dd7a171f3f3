/**
 * Seeds and a small deterministic random source. An instructor projects "seed 7" and every
 * student's browser must draw the same numbers, so nothing here touches Math.random or a
 * float's rounding: mulberry32 works on 32-bit integers (Math.imul, shifts), and draws are
 * made from its integer output by rejection, so they are uniform and identical on every
 * machine and engine.
 */

/** Seeds are the integers 0 … 2^32 − 1 (what a URL's `seed=` may hold). */
export const MAX_SEED = 0xffffffff;

/** s is a valid seed. */
export function isSeed(s: number): boolean {
  return Number.isInteger(s) && s >= 0 && s <= MAX_SEED;
}

/** FNV-1a of a string: a kind's id becomes a 32-bit salt, so kinds with one seed differ. */
export function hashString(text: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return h >>> 0;
}

/** One round of a 32-bit integer mixer (the murmur3 finaliser): nearby inputs land far apart. */
export function mix32(x: number): number {
  let h = x >>> 0;
  h ^= h >>> 16;
  h = Math.imul(h, 0x85ebca6b);
  h ^= h >>> 13;
  h = Math.imul(h, 0xc2b2ae35);
  h ^= h >>> 16;
  return h >>> 0;
}

/** The seed of item `index` of a set drawn with `seed`: a mix of both, so items are unrelated. */
export function deriveSeed(seed: number, index: number): number {
  return mix32((mix32(seed) ^ Math.imul(index + 1, 0x9e3779b1)) >>> 0);
}

/** A seeded stream of draws (mulberry32). */
export class Random {
  private state: number;

  constructor(seed: number) {
    this.state = seed >>> 0;
  }

  /** The stream for exercise kind `kind` with seed `seed`. */
  static forExercise(kind: string, seed: number): Random {
    return new Random((hashString(kind) ^ mix32(seed)) >>> 0);
  }

  /** The next 32-bit unsigned integer. */
  nextUint32(): number {
    this.state = (this.state + 0x6d2b79f5) >>> 0;
    let t = this.state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return (t ^ (t >>> 14)) >>> 0;
  }

  /** An integer in 0 … n − 1, uniformly (rejection keeps it unbiased); n ≤ 2^32. */
  below(n: number): number {
    if (!Number.isInteger(n) || n < 1 || n > 2 ** 32) throw new RangeError(`bad range ${n}`);
    const limit = 2 ** 32 - (2 ** 32 % n);
    let x = this.nextUint32();
    while (x >= limit) x = this.nextUint32();
    return x % n;
  }

  /** An integer in lo … hi, both included. */
  int(lo: number, hi: number): number {
    return lo + this.below(hi - lo + 1);
  }

  /** An integer in lo … hi other than 0. */
  nonZero(lo: number, hi: number): number {
    for (;;) {
      const x = this.int(lo, hi);
      if (x !== 0) return x;
    }
  }

  /** One of the items, uniformly. */
  pick<T>(items: readonly T[]): T {
    const item = items[this.below(items.length)];
    if (item === undefined) throw new RangeError('pick from an empty list');
    return item;
  }

  /** true with probability numerator / denominator. */
  chance(numerator: number, denominator: number): boolean {
    return this.below(denominator) < numerator;
  }

  /** A shuffled copy (Fisher-Yates). */
  shuffle<T>(items: readonly T[]): T[] {
    const out = [...items];
    for (let i = out.length - 1; i > 0; i--) {
      const j = this.below(i + 1);
      [out[i], out[j]] = [out[j] as T, out[i] as T];
    }
    return out;
  }
}
