import { afterEach, describe, expect, it, vi } from 'vitest';
import type { HistoryEvent, UndoHistory } from '../../src/ui/kit/undoHistory';
import {
  BURST_PAUSE_MS,
  HISTORY_LIMIT,
  createUndoHistory,
  sameValue,
} from '../../src/ui/kit/undoHistory';

/** A state of one tracked point and an untracked t, as a scene's store holds it. */
interface State {
  p: [number, number];
  t: number;
}

function setup(options: { limit?: number; describe?: (a: State['p'], b: State['p']) => string }) {
  let state: State = { p: [0, 0], t: 0.3 };
  const set = (p: [number, number]): void => {
    state = { ...state, p };
  };
  const history = createUndoHistory<State['p']>({
    read: () => state.p,
    write: (p) => set(p),
    ...options,
  });
  return { history, set, get: () => state, setT: (t: number) => (state = { ...state, t }) };
}

/** Undoes until nothing is left, collecting the labels. */
function undoAll(history: UndoHistory): string[] {
  const labels: string[] = [];
  for (let label = history.undo(); label !== undefined; label = history.undo()) labels.push(label);
  return labels;
}

afterEach(() => vi.useRealTimers());

describe('undo history', () => {
  it('makes one step of a gesture, however many changes it holds, and walks back and forth', () => {
    const { history, set, get } = setup({});
    history.begin('move P1');
    for (let i = 1; i <= 20; i++) set([i, i / 2]);
    history.end();
    history.record('reset', () => set([0, 0]));
    expect(history.undoLabel()).toBe('reset');

    expect(history.undo()).toBe('reset');
    expect(get().p).toEqual([20, 10]);
    expect(history.undo()).toBe('move P1');
    expect(get().p).toEqual([0, 0]);
    expect(history.undo()).toBeUndefined();
    expect(history.redoLabel()).toBe('move P1');

    expect(history.redo()).toBe('move P1');
    expect(get().p).toEqual([20, 10]);
    expect(history.redo()).toBe('reset');
    expect(get().p).toEqual([0, 0]);
    expect(history.redo()).toBeUndefined();
  });

  it('makes no step of a gesture or a reset that changed nothing', () => {
    const { history, set } = setup({});
    history.begin('move P1');
    set([1, 1]);
    set([0, 0]); // put back (Escape)
    history.end();
    history.record('reset', () => set([0, 0]));
    expect(history.undoLabel()).toBeUndefined();
  });

  it('leaves what it does not track alone: undo keeps t as it is now', () => {
    const { history, set, get, setT } = setup({});
    history.record('move', () => set([2, 3]));
    setT(0.9);
    history.settle();
    expect(history.undoLabel()).toBe('move');
    history.undo();
    expect(get()).toEqual({ p: [0, 0], t: 0.9 });
  });

  it('clears the redo list on a new change, and keeps it on a change of nothing tracked', () => {
    const { history, set, setT } = setup({});
    history.record('a', () => set([1, 0]));
    history.record('b', () => set([2, 0]));
    history.undo();
    setT(0.5);
    history.settle();
    expect(history.redoLabel()).toBe('b');
    history.record('c', () => set([3, 0]));
    expect(history.redoLabel()).toBeUndefined();
    expect(undoAll(history)).toEqual(['c', 'a']);
  });

  it(`keeps at most ${HISTORY_LIMIT} steps, forgetting the oldest`, () => {
    const { history, set, get } = setup({});
    for (let i = 1; i <= HISTORY_LIMIT + 30; i++) history.record(`step ${i}`, () => set([i, 0]));
    const labels = undoAll(history);
    expect(labels).toHaveLength(HISTORY_LIMIT);
    expect(labels[0]).toBe(`step ${HISTORY_LIMIT + 30}`);
    expect(labels.at(-1)).toBe('step 31');
    // The oldest kept step goes back to the state before it, not to the very start.
    expect(get().p).toEqual([30, 0]);
  });

  it('takes its own bound, and the redo list never outgrows it', () => {
    const { history, set } = setup({ limit: 3 });
    for (let i = 1; i <= 5; i++) history.record(`s${i}`, () => set([i, 0]));
    expect(undoAll(history)).toEqual(['s5', 's4', 's3']);
    let redone = 0;
    while (history.redo() !== undefined) redone++;
    expect(redone).toBe(3);
  });

  it(`coalesces a run of key presses on one handle into one step after ${BURST_PAUSE_MS} ms`, () => {
    vi.useFakeTimers();
    const { history, set, get } = setup({});
    for (let i = 1; i <= 6; i++) {
      history.burst('move P1', 'keys P1');
      set([i, 0]);
      vi.advanceTimersByTime(BURST_PAUSE_MS - 100);
    }
    // Still open: the keys have not rested yet.
    expect(history.undoLabel()).toBeUndefined();
    vi.advanceTimersByTime(100);
    expect(history.undoLabel()).toBe('move P1');

    // After the pause, the next press is a new step.
    history.burst('move P1', 'keys P1');
    set([7, 0]);
    vi.advanceTimersByTime(BURST_PAUSE_MS);
    expect(undoAll(history)).toEqual(['move P1', 'move P1']);
    expect(get().p).toEqual([0, 0]);
  });

  it('ends a run of key presses when another handle moves, or when undo comes first', () => {
    vi.useFakeTimers();
    const { history, set, get } = setup({});
    history.burst('move P1', 'keys P1');
    set([1, 0]);
    history.burst('move P4', 'keys P4');
    set([1, 5]);
    expect(history.undoLabel()).toBe('move P1');
    // Undo before the pause: the open run is a step of its own, and it is what is undone.
    expect(history.undo()).toBe('move P4');
    expect(get().p).toEqual([1, 0]);
    vi.advanceTimersByTime(BURST_PAUSE_MS * 2);
    expect(history.undoLabel()).toBe('move P1');
    expect(history.redoLabel()).toBe('move P4');
  });

  it('continues a gesture begun again with the same key (each keystroke of one field)', () => {
    const { history, set } = setup({});
    for (const v of [1, 12, 12.5]) {
      history.begin('set P1 x', 'field P1 x');
      set([v, 0]);
    }
    history.end('set P1 x to 12.5');
    expect(undoAll(history)).toEqual(['set P1 x to 12.5']);
  });

  it('ends a gesture by its key only: a field leaving ends no drag', () => {
    const { history, set } = setup({});
    history.begin('move P1', 'drag P1');
    set([1, 1]);
    history.end(undefined, 'field P1 x');
    expect(history.undoLabel()).toBeUndefined();
    history.end(undefined, 'drag P1');
    expect(history.undoLabel()).toBe('move P1');
  });

  it('names a change made outside any gesture when it settles, with the scene’s words', () => {
    const { history, set } = setup({
      describe: (a, b) => (a[0] !== b[0] ? 'move sideways' : 'move up'),
    });
    set([4, 0]);
    history.settle();
    set([4, 2]);
    // A gesture opening settles the stray change first, so it does not join the gesture.
    history.begin('move P1');
    set([5, 5]);
    history.end();
    expect(undoAll(history)).toEqual(['move P1', 'move up', 'move sideways']);
  });

  it('tells its listeners what changed, and what was undone or redone', () => {
    const { history, set } = setup({});
    const events: HistoryEvent[] = [];
    history.subscribe((e) => events.push(e));
    history.record('move P2', () => set([1, 1]));
    history.undo();
    history.redo();
    expect(events).toEqual([
      { kind: 'change' },
      { kind: 'undo', label: 'move P2' },
      { kind: 'redo', label: 'move P2' },
    ]);
  });

  it('compares states as plain data', () => {
    expect(
      sameValue(
        {
          g: [
            [0, 1],
            [2, -0],
          ],
          basis: 'bezier',
        },
        {
          g: [
            [0, 1],
            [2, 0],
          ],
          basis: 'bezier',
        },
      ),
    ).toBe(true);
    expect(sameValue([[0, 1]], [[0, 1.5]])).toBe(false);
    expect(sameValue({ a: 1 }, { a: 1, b: undefined })).toBe(false);
    expect(sameValue([1, 2], { 0: 1, 1: 2 })).toBe(false);
    expect(sameValue(NaN, NaN)).toBe(true);
    expect(sameValue(null, {})).toBe(false);
  });
});
