/**
 * Progress per kind — exercises attempted, solved, and solved at the first try — as pure
 * bookkeeping: a serialisable record, functions that return an updated copy, and a reader for
 * a stored value that may be anything (an old version, a hand-edited string, garbage), which
 * never throws. Storing it (localStorage) is the scene's job.
 *
 * An exercise counts as attempted at the first check where something is entered and nothing
 * is malformed (a typo gets a message, not a mark), or when its solution is shown. It is
 * right at the first try when it is solved with no check before that found a wrong cell or
 * choice, and before its solution was shown: checking a partly filled grid whose cells are
 * all right does not spoil it. A matching exercise only counts as missed if its solution was
 * shown (dragging towards the target is the exercise, not a wrong answer).
 */

import type { ExerciseVerdict } from './check';
import type { Exercise, KindId } from './types';
import { KIND_IDS, isKindId } from './types';
import { isSeed } from './random';

/** Where the scene keeps the record (localStorage). */
export const PROGRESS_STORAGE_KEY = 'curves-lab:practice-progress';

export const PROGRESS_VERSION = 1;

/** Exercises remembered individually (so a re-check is not counted twice); older ones drop off. */
export const MAX_RECENT = 200;

export interface KindProgress {
  readonly attempted: number;
  readonly solved: number;
  readonly firstTry: number;
}

/** open: attempted, nothing wrong yet; missed: a wrong check or the solution seen; solved. */
export type ExerciseState = 'open' | 'missed' | 'solved';

export interface RecentExercise {
  /** "kind:seed", e.g. "hermite-point:7". */
  readonly key: string;
  readonly state: ExerciseState;
}

export interface Progress {
  readonly version: typeof PROGRESS_VERSION;
  readonly kinds: Readonly<Record<KindId, KindProgress>>;
  /** Oldest first. */
  readonly recent: readonly RecentExercise[];
}

const ZERO: KindProgress = Object.freeze({ attempted: 0, solved: 0, firstTry: 0 });

export function emptyProgress(): Progress {
  const kinds = Object.fromEntries(KIND_IDS.map((k) => [k, ZERO])) as Record<KindId, KindProgress>;
  return { version: PROGRESS_VERSION, kinds, recent: [] };
}

export const exerciseKey = (kind: KindId, seed: number): string => `${kind}:${seed}`;

/** The record with `key` set to `state` (moved to the most recent end) and kind's counts changed. */
function withEntry(
  progress: Progress,
  kind: KindId,
  key: string,
  state: ExerciseState,
  change: Partial<KindProgress>,
): Progress {
  const before = progress.kinds[kind];
  const counts: KindProgress = {
    attempted: before.attempted + (change.attempted ?? 0),
    solved: before.solved + (change.solved ?? 0),
    firstTry: before.firstTry + (change.firstTry ?? 0),
  };
  const recent = [...progress.recent.filter((e) => e.key !== key), { key, state }].slice(
    -MAX_RECENT,
  );
  return { ...progress, kinds: { ...progress.kinds, [kind]: counts }, recent };
}

/** The state of an exercise, if it is among the recent ones. */
export function exerciseState(
  progress: Progress,
  kind: KindId,
  seed: number,
): ExerciseState | undefined {
  const key = exerciseKey(kind, seed);
  return progress.recent.find((e) => e.key === key)?.state;
}

/** The record after the student pressed Check on `exercise` and got `verdict`. */
export function recordCheck(
  progress: Progress,
  exercise: Exercise,
  verdict: ExerciseVerdict,
): Progress {
  if (!verdict.anyEntered || verdict.anyMalformed) return progress;
  const key = exerciseKey(exercise.kind, exercise.seed);
  const state = exerciseState(progress, exercise.kind, exercise.seed);
  if (state === 'solved') return progress;
  const attempted = state === undefined ? 1 : 0;
  if (verdict.solved) {
    const firstTry = state === 'missed' ? 0 : 1;
    return withEntry(progress, exercise.kind, key, 'solved', { attempted, solved: 1, firstTry });
  }
  const next: ExerciseState = verdict.anyWrong || state === 'missed' ? 'missed' : 'open';
  if (attempted === 0 && next === state) return progress;
  return withEntry(progress, exercise.kind, key, next, { attempted });
}

/** The record after the student asked for the worked solution. */
export function recordSolutionShown(progress: Progress, exercise: Exercise): Progress {
  const key = exerciseKey(exercise.kind, exercise.seed);
  const state = exerciseState(progress, exercise.kind, exercise.seed);
  if (state === 'solved' || state === 'missed') return progress;
  return withEntry(progress, exercise.kind, key, 'missed', {
    attempted: state === undefined ? 1 : 0,
  });
}

/** A non-negative whole count, or 0. */
function count(value: unknown): number {
  return typeof value === 'number' && Number.isSafeInteger(value) && value >= 0 ? value : 0;
}

function readKind(value: unknown): KindProgress {
  if (typeof value !== 'object' || value === null) return ZERO;
  const v = value as Record<string, unknown>;
  const attempted = count(v.attempted);
  // Keep the counts consistent: first tries ≤ solved ≤ attempted.
  const solved = Math.min(count(v.solved), attempted);
  const firstTry = Math.min(count(v.firstTry), solved);
  return { attempted, solved, firstTry };
}

const STATES: readonly ExerciseState[] = ['open', 'missed', 'solved'];

function readRecent(value: unknown): RecentExercise[] {
  if (!Array.isArray(value)) return [];
  const seen = new Set<string>();
  const out: RecentExercise[] = [];
  for (const item of value.slice(-MAX_RECENT)) {
    if (typeof item !== 'object' || item === null) continue;
    const { key, state } = item as Record<string, unknown>;
    if (typeof key !== 'string' || typeof state !== 'string') continue;
    const match = /^([a-z-]+):(\d{1,10})$/.exec(key);
    if (!match || !isKindId(match[1] ?? '') || !isSeed(Number(match[2]))) continue;
    if (!(STATES as readonly string[]).includes(state) || seen.has(key)) continue;
    seen.add(key);
    out.push({ key, state: state as ExerciseState });
  }
  return out;
}

/**
 * A stored record (the string localStorage returned, or an already parsed value): whatever
 * of it is readable, the rest empty. Never throws; null, garbage or another version → empty.
 */
export function parseProgress(stored: unknown): Progress {
  try {
    const value: unknown = typeof stored === 'string' ? JSON.parse(stored) : stored;
    if (typeof value !== 'object' || value === null) return emptyProgress();
    const v = value as Record<string, unknown>;
    if (v.version !== PROGRESS_VERSION) return emptyProgress();
    const kindsValue =
      typeof v.kinds === 'object' && v.kinds !== null ? (v.kinds as Record<string, unknown>) : {};
    const kinds = Object.fromEntries(
      KIND_IDS.map((k) => [
        k,
        readKind(Object.prototype.hasOwnProperty.call(kindsValue, k) ? kindsValue[k] : undefined),
      ]),
    ) as Record<KindId, KindProgress>;
    return { version: PROGRESS_VERSION, kinds, recent: readRecent(v.recent) };
  } catch {
    return emptyProgress();
  }
}

/** The record as the string to store. */
export function serializeProgress(progress: Progress): string {
  return JSON.stringify(progress);
}
