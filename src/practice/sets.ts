/**
 * Sets of exercises for a review class: a named list of kinds, and a seed for the whole set
 * from which every item's seed is derived, so "set review, seed 7" is the same ten exercises
 * on every student's screen.
 */

import type { KindId } from './types';
import { KIND_IDS } from './types';
import { Random, deriveSeed, hashString, isSeed } from './random';

export type SetId = 'review' | 'hermite' | 'bezier' | 'procedure' | 'mixed';

export interface SetInfo {
  readonly id: SetId;
  readonly title: string;
  readonly description: string;
}

export const SETS: readonly SetInfo[] = Object.freeze([
  {
    id: 'review',
    title: 'Review',
    description: 'One exercise of every kind, in the order of the lecture.',
  },
  {
    id: 'procedure',
    title: 'The general procedure',
    description: 'The power basis, constraints as rows, and basis matrices from constraints.',
  },
  {
    id: 'hermite',
    title: 'Hermite curves',
    description: 'Points, blending weights and basis matrices of Hermite segments.',
  },
  {
    id: 'bezier',
    title: 'Bezier curves',
    description: 'Bezier and Hermite geometry, de Casteljau, Bernstein polynomials, continuity.',
  },
  { id: 'mixed', title: 'Mixed', description: 'Eight exercises of kinds drawn from the seed.' },
] satisfies SetInfo[]);

export const SET_IDS: readonly SetId[] = Object.freeze(SETS.map((s) => s.id));

export function isSetId(s: string): s is SetId {
  return (SET_IDS as readonly string[]).includes(s);
}

/** The lecture's order: the cubic, constraints, Hermite, blending, continuity, Bezier, Bernstein. */
const LECTURE_ORDER: readonly KindId[] = [
  'power-basis',
  'constraint-row',
  'basis-matrix',
  'hermite-point',
  'hermite-weights',
  'continuity',
  'bezier-hermite',
  'de-casteljau',
  'bernstein',
  'matching',
];

const FIXED: Readonly<Record<Exclude<SetId, 'mixed'>, readonly KindId[]>> = {
  review: LECTURE_ORDER,
  procedure: [
    'power-basis',
    'constraint-row',
    'constraint-row',
    'basis-matrix',
    'basis-matrix',
    'basis-matrix',
  ],
  hermite: [
    'hermite-point',
    'hermite-weights',
    'hermite-point',
    'basis-matrix',
    'hermite-weights',
    'hermite-point',
  ],
  bezier: [
    'bezier-hermite',
    'de-casteljau',
    'bernstein',
    'bezier-hermite',
    'de-casteljau',
    'continuity',
    'bernstein',
    'continuity',
  ],
};

/** How many exercises the mixed set draws. */
export const MIXED_SIZE = 8;

export interface SetItem {
  readonly kind: KindId;
  readonly seed: number;
}

export interface PracticeSet {
  readonly id: SetId;
  readonly seed: number;
  readonly title: string;
  readonly items: readonly SetItem[];
}

/** The mixed set's kinds: drawn from the seed, never the same kind twice in a row. */
function mixedKinds(seed: number): KindId[] {
  const random = new Random((hashString('set:mixed:kinds') ^ seed) >>> 0);
  const kinds: KindId[] = [];
  while (kinds.length < MIXED_SIZE) {
    const kind = random.pick(KIND_IDS);
    if (kind !== kinds[kinds.length - 1]) kinds.push(kind);
  }
  return kinds;
}

/** The set `id` drawn with `seed`: its items, each a kind and a derived seed. */
export function practiceSet(id: SetId, seed: number): PracticeSet {
  if (!isSeed(seed)) throw new RangeError(`a seed is an integer from 0 to 2^32 - 1, got ${seed}`);
  const kinds = id === 'mixed' ? mixedKinds(seed) : FIXED[id];
  const info = SETS.find((s) => s.id === id);
  return {
    id,
    seed,
    title: info?.title ?? id,
    // Salted by the set's id, so two sets drawn with one seed share no exercises.
    items: kinds.map((kind, index) => ({
      kind,
      seed: deriveSeed((seed ^ hashString(`set:${id}`)) >>> 0, index),
    })),
  };
}
