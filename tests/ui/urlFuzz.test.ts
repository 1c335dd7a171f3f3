/**
 * URL fuzz over every scene's parser (the cases of e2e/urlFuzzCases.ts): a bad part is
 * refused with a message that names and quotes it, the rest of the URL still applies, and
 * nothing non-finite or out of range gets through.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  PAYLOADS,
  groupArbitrary,
  parseScene,
  queries,
  refuses,
  SCENE_KEYS,
} from '../../e2e/urlFuzzCases';
import { MAX_MAGNITUDE } from '../../src/ui/kit/numberInput';
import { quote, readUrlNumber, repeatedKeyMessages } from '../../src/ui/kit/urlState';

/** Every number inside a parsed state (Rationals and bigints aside), with its key. */
function numbersIn(value: unknown, key = '', out: [string, number][] = []): [string, number][] {
  if (typeof value === 'number') out.push([key, value]);
  else if (Array.isArray(value)) value.forEach((v) => numbersIn(v, key, out));
  else if (value && typeof value === 'object' && value.constructor === Object)
    Object.entries(value).forEach(([k, v]) => numbersIn(v, k, out));
  return out;
}

const hasControl = (s: string): boolean =>
  Array.from(s).some((ch) => ch.charCodeAt(0) < 32 || ch.charCodeAt(0) === 127);

/** The message names the key: `t=“…”`, or in words for basis and level (and practice's kind and set). */
const IN_WORDS: Readonly<Record<string, string>> = {
  basis: 'basis',
  level: 'level',
  kind: 'kind',
  set: 'unknown set',
};
const names = (message: string, key: string): boolean =>
  message.includes(`${key}=`) ||
  (IN_WORDS[key] !== undefined && message.toLowerCase().includes(IN_WORDS[key]));

const GROUPS = 700;
const VARIANTS = 5;
export const UNIT_FUZZ_CASES = GROUPS * VARIANTS;

describe('URL fuzz: every scene’s parameters', () => {
  it(`refuses each bad part alone, names it, and keeps the rest (${UNIT_FUZZ_CASES} cases)`, () => {
    fc.assert(
      fc.property(groupArbitrary(VARIANTS), (group) => {
        const validQuery = queries(group, { bad: [], refused: [], repeated: [] }).valid;
        const alone = parseScene(group.scene, new URLSearchParams(validQuery));
        // Valid parts have nothing to say.
        expect(alone.messages, validQuery).toEqual([]);
        for (const v of group.variants) {
          const query = queries(group, v).withBad;
          const params = new URLSearchParams(query);
          const parsed = parseScene(group.scene, params);
          // The bad parts fall back to their defaults: the state is the valid parts' state.
          expect(parsed.state, query).toEqual(alone.state);
          // One message per refused part, naming the key and quoting the value the scene read.
          expect(parsed.messages, query).toHaveLength(v.refused.length);
          for (const key of v.refused) {
            const said = quote(params.get(key) ?? '');
            const about = parsed.messages.filter((m) => names(m, key) && m.includes(said));
            expect(about, `${key} in ${query}`).toHaveLength(1);
          }
          for (const m of parsed.messages) {
            // Short enough to read, whatever was pasted; no control characters.
            expect(m.length, m).toBeLessThan(400);
            expect(hasControl(m), m).toBe(false);
          }
          for (const [key, x] of numbersIn(parsed.state)) {
            expect(Number.isFinite(x), query).toBe(true);
            // What a URL sets stays on the map; C = M·G (the constraints' `curve`) may be larger,
            // and a practice seed is no place on the map (0 … 2^32 − 1).
            if (key !== 'curve' && key !== 'seed')
              expect(Math.abs(x), query).toBeLessThanOrEqual(MAX_MAGNITUDE);
          }
        }
      }),
      { numRuns: GROUPS, seed: 20261213 },
    );
  });

  it('refuses NaN, Infinity, 1e308, empty, 10,000 characters and markup for every key', () => {
    const bad = ['NaN', 'Infinity', '-Infinity', '1e308', '', '9'.repeat(10_000), ...PAYLOADS];
    for (const [scene, keys] of Object.entries(SCENE_KEYS)) {
      for (const key of keys) {
        for (const value of bad) {
          expect(refuses(scene, key, encodeURIComponent(value)), `${scene} ${key}=${value}`).toBe(
            true,
          );
        }
      }
    }
  });

  it('names repeated keys, and the value that is used', () => {
    expect(repeatedKeyMessages(new URLSearchParams('t=0.2&g=1&t=0.9&t=x'))).toEqual([
      '“t” was given 3 times; the first value, “0.2”, is used and the others were ignored.',
    ]);
    expect(repeatedKeyMessages(new URLSearchParams('t=0.2&g=1'))).toEqual([]);
  });
});

describe('readUrlNumber', () => {
  it('reads decimal notation, and nothing else', () => {
    expect(readUrlNumber(' 2.5 ')).toBe(2.5);
    expect(readUrlNumber('-0')).toBe(0);
    expect(readUrlNumber('1e3')).toBe(1000);
    expect(readUrlNumber('.5')).toBe(0.5);
    for (const bad of ['', ' ', '0x10', '0b1', 'Infinity', 'NaN', '1_000', '--1', '1e', '１']) {
      expect(readUrlNumber(bad), bad).toBeNaN();
    }
  });
  it('reads back every finite double as written', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
        expect(readUrlNumber(String(x))).toBe(x || 0);
      }),
      { numRuns: 2000 },
    );
  });
});

describe('quote', () => {
  it('stays short, drops control characters, and never splits a character', () => {
    fc.assert(
      fc.property(fc.string({ unit: 'binary', maxLength: 200 }), (raw) => {
        const q = quote(raw);
        expect(Array.from(q).length).toBeLessThanOrEqual(24 + 3);
        expect(hasControl(q)).toBe(false);
        // No lone surrogate: the string survives a round trip through UTF-8.
        expect(new TextDecoder().decode(new TextEncoder().encode(q))).toBe(q);
      }),
      { numRuns: 2000 },
    );
  });
});
