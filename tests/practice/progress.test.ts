import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Exercise, ExerciseResponse, KindId, Progress } from '../../src/practice';
import {
  KIND_IDS,
  MAX_RECENT,
  PROGRESS_STORAGE_KEY,
  checkExercise,
  emptyProgress,
  exerciseState,
  generateExercise,
  parseProgress,
  recordCheck,
  recordSolutionShown,
  serializeProgress,
} from '../../src/practice';
import { RUNS } from '../math/support';
import { rightResponse } from './support';

const e = generateExercise('power-basis', 7); // Q = (-113/27, 47/27), Q' = (-11/3, 0)
const check = (p: Progress, response: ExerciseResponse, ex: Exercise = e) =>
  recordCheck(p, ex, checkExercise(ex, response));
const Q = (x: string, y: string): ExerciseResponse => ({ Q: { kind: 'grid', cells: [[x, y]] } });
const counts = (p: Progress, kind: KindId = 'power-basis') => p.kinds[kind];

/** Counts are whole, non-negative and consistent; recent entries are unique. */
function expectValid(p: Progress): void {
  expect(p.version).toBe(1);
  for (const kind of KIND_IDS) {
    const c = p.kinds[kind];
    for (const x of [c.attempted, c.solved, c.firstTry])
      expect(Number.isSafeInteger(x) && x >= 0).toBe(true);
    expect(c.firstTry).toBeLessThanOrEqual(c.solved);
    expect(c.solved).toBeLessThanOrEqual(c.attempted);
  }
  expect(new Set(p.recent.map((r) => r.key)).size).toBe(p.recent.length);
  expect(p.recent.length).toBeLessThanOrEqual(MAX_RECENT);
}

describe('progress', () => {
  it('counts an exercise solved at the first check as right at the first try', () => {
    const p = check(emptyProgress(), rightResponse(e));
    expect(counts(p)).toEqual({ attempted: 1, solved: 1, firstTry: 1 });
    expect(exerciseState(p, 'power-basis', 7)).toBe('solved');
    // Checking again after solving it changes nothing.
    expect(check(p, rightResponse(e))).toBe(p);
  });

  it('a wrong check first: attempted and solved, not at the first try', () => {
    let p = check(emptyProgress(), Q('0', '47/27'));
    expect(counts(p)).toEqual({ attempted: 1, solved: 0, firstTry: 0 });
    expect(exerciseState(p, 'power-basis', 7)).toBe('missed');
    p = check(p, rightResponse(e));
    expect(counts(p)).toEqual({ attempted: 1, solved: 1, firstTry: 0 });
  });

  it('checking a partly filled, right-so-far grid does not spoil the first try', () => {
    let p = check(emptyProgress(), Q('-113/27', ''));
    expect(counts(p)).toEqual({ attempted: 1, solved: 0, firstTry: 0 });
    expect(exerciseState(p, 'power-basis', 7)).toBe('open');
    p = check(p, rightResponse(e));
    expect(counts(p).firstTry).toBe(1);
  });

  it('a typo or an empty check counts for nothing', () => {
    const p = emptyProgress();
    expect(check(p, Q('3//8', ''))).toBe(p);
    expect(check(p, {})).toBe(p);
  });

  it('showing the solution first: attempted, and never right at the first try', () => {
    let p = recordSolutionShown(emptyProgress(), e);
    expect(counts(p)).toEqual({ attempted: 1, solved: 0, firstTry: 0 });
    expect(recordSolutionShown(p, e)).toBe(p);
    p = check(p, rightResponse(e));
    expect(counts(p)).toEqual({ attempted: 1, solved: 1, firstTry: 0 });
  });

  it('dragging towards a target is no miss; passing is a first try', () => {
    const m = generateExercise('matching', 7);
    const part = m.parts[0]!;
    if (part.kind !== 'match') throw new Error('match');
    let p = check(emptyProgress(), { match: { kind: 'match', geometry: part.start } }, m);
    expect(exerciseState(p, 'matching', 7)).toBe('open');
    p = check(p, { match: { kind: 'match', geometry: part.target } }, m);
    expect(counts(p, 'matching')).toEqual({ attempted: 1, solved: 1, firstTry: 1 });
  });

  it('keeps each exercise apart, and forgets the oldest beyond MAX_RECENT', () => {
    let p = emptyProgress();
    for (let seed = 0; seed < MAX_RECENT + 10; seed++) {
      const ex = generateExercise('constraint-row', seed);
      p = recordCheck(p, ex, checkExercise(ex, rightResponse(ex)));
    }
    expect(counts(p, 'constraint-row')).toEqual({
      attempted: MAX_RECENT + 10,
      solved: MAX_RECENT + 10,
      firstTry: MAX_RECENT + 10,
    });
    expect(p.recent).toHaveLength(MAX_RECENT);
    expect(exerciseState(p, 'constraint-row', 0)).toBeUndefined();
    expect(exerciseState(p, 'constraint-row', MAX_RECENT + 9)).toBe('solved');
    expectValid(p);
  });

  it('round-trips through its stored string', () => {
    let p = check(emptyProgress(), Q('0', ''));
    p = recordSolutionShown(p, generateExercise('bernstein', 3));
    expect(parseProgress(serializeProgress(p))).toEqual(p);
    expect(PROGRESS_STORAGE_KEY).toBe('curves-lab:practice-progress');
  });

  it('reads garbage as an empty record, and keeps what is readable', () => {
    for (const stored of [
      null,
      undefined,
      '',
      'garbage',
      '{',
      '[]',
      '42',
      'null',
      '{"version":2,"kinds":{}}',
      42,
      [],
      {},
    ]) {
      expect(parseProgress(stored)).toEqual(emptyProgress());
    }
    const messy = parseProgress(
      JSON.stringify({
        version: 1,
        kinds: {
          'power-basis': { attempted: 5, solved: 9, firstTry: 7 },
          bernstein: { attempted: -3, solved: 1.5, firstTry: 'x' },
          bogus: { attempted: 1 },
          __proto__: { attempted: 1 },
        },
        recent: [
          { key: 'power-basis:7', state: 'solved' },
          { key: 'power-basis:7', state: 'open' },
          { key: 'bogus:1', state: 'open' },
          { key: 'bernstein:99999999999', state: 'open' },
          { key: 'bernstein:3', state: 'weird' },
          'power-basis:8',
          null,
        ],
      }),
    );
    expect(messy.kinds['power-basis']).toEqual({ attempted: 5, solved: 5, firstTry: 5 });
    expect(messy.kinds.bernstein).toEqual({ attempted: 0, solved: 0, firstTry: 0 });
    expect(messy.recent).toEqual([{ key: 'power-basis:7', state: 'solved' }]);
    expectValid(messy);
  });

  it('never throws on anything stored, and always gives a valid record (1000 values each)', () => {
    fc.assert(
      fc.property(fc.anything(), (value) => expectValid(parseProgress(value))),
      RUNS,
    );
    fc.assert(
      fc.property(fc.string(), (value) => expectValid(parseProgress(value))),
      RUNS,
    );
    fc.assert(
      fc.property(fc.json(), (value) => expectValid(parseProgress(value))),
      RUNS,
    );
  });
});
