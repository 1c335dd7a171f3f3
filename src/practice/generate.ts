/**
 * The kinds and their generators: generateExercise(kind, seed) is a pure function of its
 * arguments — the same (kind, seed) gives the same exercise on every machine.
 */

import { Random, isSeed, MAX_SEED } from './random';
import type { Exercise, KindId } from './types';
import { KIND_IDS } from './types';
import { powerBasisExercise } from './kinds/powerBasis';
import { constraintRowExercise } from './kinds/constraintRow';
import { basisMatrixExercise } from './kinds/basisMatrix';
import { hermitePointExercise, hermiteWeightsExercise } from './kinds/hermite';
import { bezierHermiteExercise, deCasteljauExercise } from './kinds/bezier';
import { bernsteinExercise } from './kinds/bernstein';
import { continuityExercise } from './kinds/continuity';
import { matchingExercise } from './kinds/matching';

/** What a kind practises, for a picker: its title, the lecture's idea, the scene it follows. */
export interface KindInfo {
  readonly id: KindId;
  readonly title: string;
  readonly idea: string;
  /** The scene whose state "See it live" opens. */
  readonly scene: string;
}

const GENERATORS: Readonly<Record<KindId, (random: Random, seed: number) => Exercise>> = {
  'power-basis': powerBasisExercise,
  'constraint-row': constraintRowExercise,
  'basis-matrix': basisMatrixExercise,
  'hermite-point': hermitePointExercise,
  'hermite-weights': hermiteWeightsExercise,
  'bezier-hermite': bezierHermiteExercise,
  'de-casteljau': deCasteljauExercise,
  bernstein: bernsteinExercise,
  continuity: continuityExercise,
  matching: matchingExercise,
};

export const KINDS: readonly KindInfo[] = Object.freeze([
  {
    id: 'power-basis',
    title: 'The power basis',
    idea: 'Q(t) = T·C and Q′(t) = T′·C',
    scene: 'cubic',
  },
  {
    id: 'constraint-row',
    title: 'A constraint as a row',
    idea: 'T(t₀), T′(t₀), T″(t₀) as a row of A',
    scene: 'constraints',
  },
  {
    id: 'basis-matrix',
    title: 'The basis matrix',
    idea: 'the general procedure: A, then M = A⁻¹',
    scene: 'constraints',
  },
  { id: 'hermite-point', title: 'A Hermite point', idea: 'Q(t) = T·M_h·G_h', scene: 'hermite' },
  {
    id: 'hermite-weights',
    title: 'Hermite weights',
    idea: 'the blending functions B_h(t) = T·M_h',
    scene: 'blending',
  },
  {
    id: 'bezier-hermite',
    title: 'Bezier and Hermite',
    idea: 'R₁ = 3(P₂ − P₁), R₄ = 3(P₄ − P₃)',
    scene: 'bezier',
  },
  {
    id: 'de-casteljau',
    title: 'De Casteljau',
    idea: 'the three levels of the construction',
    scene: 'bezier',
  },
  {
    id: 'bernstein',
    title: 'Bernstein polynomials',
    idea: 'B_{i,n}(t) and where it peaks',
    scene: 'bernstein',
  },
  { id: 'continuity', title: 'Continuity', idea: 'C⁰, G¹, C¹, C² at a joint', scene: 'continuity' },
  {
    id: 'matching',
    title: 'Match the curve',
    idea: 'what each handle of a basis does',
    scene: 'lab',
  },
] satisfies KindInfo[]);

/** The kind's description. */
export function kindInfo(kind: KindId): KindInfo {
  return KINDS.find((k) => k.id === kind) ?? (KINDS[0] as KindInfo);
}

/** The exercise of `kind` for `seed` (RangeError for a seed outside 0 … 2^32 − 1). */
export function generateExercise(kind: KindId, seed: number): Exercise {
  if (!isSeed(seed))
    throw new RangeError(`a seed is an integer from 0 to ${MAX_SEED}, got ${seed}`);
  return GENERATORS[kind](Random.forExercise(kind, seed), seed);
}

/** The givens of an exercise in a comparable form (its data, rationals as text). */
export function givensKey(exercise: Exercise): string {
  return JSON.stringify(exercise.data, (_key, value: unknown) =>
    typeof value === 'object' && value !== null && 'num' in value && 'den' in value
      ? String(value)
      : value,
  );
}

/** Seeds tried by nextSeed before it settles for one that repeats the givens. */
const NEXT_SEED_TRIES = 64;

/**
 * The seed "Next exercise" goes to: the next seed up (wrapping at 2^32) whose givens differ
 * from this one's — a kind with few distinct exercises (constraint-row has 21) would otherwise
 * now and then show the same numbers twice in a row. Deterministic.
 */
export function nextSeed(kind: KindId, seed: number): number {
  const current = givensKey(generateExercise(kind, seed));
  let candidate = seed;
  for (let i = 0; i < NEXT_SEED_TRIES; i++) {
    candidate = candidate === MAX_SEED ? 0 : candidate + 1;
    if (givensKey(generateExercise(kind, candidate)) !== current) return candidate;
  }
  return candidate;
}

export { KIND_IDS };
