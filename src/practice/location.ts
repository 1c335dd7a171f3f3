/**
 * Where the practice scene is, as its URL holds it (PRODUCT.md):
 * `?scene=practice&kind=<kind>&seed=<n>` for one exercise, or
 * `?scene=practice&set=<set>&seed=<n>&item=<k>` for item k (1 …) of a set drawn with seed n.
 * Reading never throws: each malformed part falls back to its default with a polite message.
 */

import type { Exercise, KindId } from './types';
import { KIND_IDS, isKindId } from './types';
import type { SetId } from './sets';
import { SET_IDS, isSetId, practiceSet } from './sets';
import { MAX_SEED, isSeed } from './random';
import { generateExercise, nextSeed } from './generate';
import { quoteEntry } from './entry';

/** A URL's value quoted as the app quotes every URL value: as given, spaces and all. */
const quote = (raw: string): string => quoteEntry(raw, 24, false);

export type PracticeLocation =
  | { readonly mode: 'single'; readonly kind: KindId; readonly seed: number }
  /** `item` is 0-based here; the URL writes it 1-based. */
  | { readonly mode: 'set'; readonly set: SetId; readonly seed: number; readonly item: number };

export const DEFAULT_SEED = 1;

export const DEFAULT_KIND: KindId = 'power-basis';

export const DEFAULT_LOCATION: PracticeLocation = Object.freeze({
  mode: 'single',
  kind: DEFAULT_KIND,
  seed: DEFAULT_SEED,
});

/** What a URL's parameters offer (URLSearchParams has it). */
export interface ParamSource {
  get(key: string): string | null;
}

/** A seed as the URL writes it: decimal digits only, 0 … 2^32 − 1; undefined otherwise. */
export function parseSeed(raw: string): number | undefined {
  const text = raw.trim();
  if (!/^\d{1,10}$/.test(text)) return undefined;
  const seed = Number(text);
  return isSeed(seed) ? seed : undefined;
}

function readSeed(params: ParamSource, messages: string[]): number {
  const raw = params.get('seed');
  if (raw === null) return DEFAULT_SEED;
  const seed = parseSeed(raw);
  if (seed !== undefined) return seed;
  messages.push(
    `seed=${quote(raw)} was ignored: a seed is a whole number from 0 to ${MAX_SEED}. Showing seed ${DEFAULT_SEED}.`,
  );
  return DEFAULT_SEED;
}

const unknownKind = (raw: string): string =>
  `Unknown exercise kind ${quote(raw)} ignored; the kinds are ${KIND_IDS.join(', ')}.`;

/** The location a URL asks for, and messages about what it could not use. */
export function readPracticeLocation(params: ParamSource): {
  location: PracticeLocation;
  messages: string[];
} {
  const messages: string[] = [];
  const seed = readSeed(params, messages);
  const setRaw = params.get('set');
  const kindRaw = params.get('kind');
  if (setRaw !== null) {
    if (isSetId(setRaw.trim())) {
      const set = setRaw.trim() as SetId;
      const items = practiceSet(set, seed).items;
      let item = 0;
      const itemRaw = params.get('item');
      if (itemRaw !== null) {
        const k = /^\s*\d{1,4}\s*$/.test(itemRaw) ? Number(itemRaw) : NaN;
        if (k >= 1 && k <= items.length) item = k - 1;
        else
          messages.push(
            `item=${quote(itemRaw)} was ignored: the set “${set}” has items 1 to ${items.length}.`,
          );
      } else if (kindRaw !== null && isKindId(kindRaw.trim())) {
        // A set link naming a kind opens that kind's first item.
        item = Math.max(
          0,
          items.findIndex((it) => it.kind === kindRaw.trim()),
        );
      }
      if (kindRaw !== null && !isKindId(kindRaw.trim())) messages.push(unknownKind(kindRaw));
      return { location: { mode: 'set', set, seed, item }, messages };
    }
    messages.push(`Unknown set ${quote(setRaw)} ignored; the sets are ${SET_IDS.join(', ')}.`);
  }
  let kind = DEFAULT_KIND;
  if (kindRaw !== null) {
    if (isKindId(kindRaw.trim())) kind = kindRaw.trim() as KindId;
    else messages.push(unknownKind(kindRaw));
  }
  // An item is a place in a set: without one it means nothing, and says so.
  const itemRaw = params.get('item');
  if (itemRaw !== null)
    messages.push(`item=${quote(itemRaw)} was ignored: only a practice set has numbered items.`);
  return { location: { mode: 'single', kind, seed }, messages };
}

/** The URL parameters of a location (`scene` included). */
export function practiceParams(location: PracticeLocation): Record<string, string> {
  return location.mode === 'single'
    ? { scene: 'practice', kind: location.kind, seed: String(location.seed) }
    : {
        scene: 'practice',
        set: location.set,
        seed: String(location.seed),
        item: String(location.item + 1),
      };
}

/** The kind and seed of the exercise at a location. */
export function exerciseIdAt(location: PracticeLocation): { kind: KindId; seed: number } {
  if (location.mode === 'single') return { kind: location.kind, seed: location.seed };
  const items = practiceSet(location.set, location.seed).items;
  const item = items[Math.min(Math.max(0, location.item), items.length - 1)] ?? items[0]!;
  return { kind: item.kind, seed: item.seed };
}

/** The exercise at a location. */
export function exerciseAt(location: PracticeLocation): Exercise {
  const { kind, seed } = exerciseIdAt(location);
  return generateExercise(kind, seed);
}

/**
 * "Next exercise": one exercise → the next seed with new numbers (nextSeed); a set → its
 * next item, and after the last one the first item of the set with the next seed.
 */
export function nextLocation(location: PracticeLocation): PracticeLocation {
  if (location.mode === 'single')
    return { ...location, seed: nextSeed(location.kind, location.seed) };
  const size = practiceSet(location.set, location.seed).items.length;
  if (location.item + 1 < size) return { ...location, item: location.item + 1 };
  return { ...location, seed: location.seed === MAX_SEED ? 0 : location.seed + 1, item: 0 };
}

/** The previous item of a set (undefined at its first item or for a single exercise). */
export function previousLocation(location: PracticeLocation): PracticeLocation | undefined {
  if (location.mode === 'single' || location.item === 0) return undefined;
  return { ...location, item: location.item - 1 };
}
