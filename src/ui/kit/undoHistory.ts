/**
 * Undo and redo for one figure: a bounded history of the states a student made, one
 * entry per completed gesture. The history tracks a slice of the figure's state (its
 * geometry, basis, level — never t, play or the view), given by `read` and put back by
 * `write`, so it works the same over any store.
 *
 * A gesture is open between `begin` and `end` (a drag, typing into one field); whatever
 * it changes becomes one step when it ends. `burst` is a gesture that ends by itself after
 * a pause (a run of arrow-key presses on one handle). A change made outside any gesture
 * becomes a step of its own at `settle` (the store's frame), named by `describe`.
 * Pure: no DOM, only timers, so it is tested in Node.
 */

/** Steps kept; the oldest is forgotten beyond this (a lecture's worth of edits, a few kB). */
export const HISTORY_LIMIT = 100;

/** Arrow-key presses on one handle closer together than this are one step. */
export const BURST_PAUSE_MS = 800;

export interface HistoryOptions<T> {
  /** The tracked part of the state, now. */
  read(): T;
  /** Puts a tracked value back into the state (every view then follows). */
  write(value: T): void;
  /** Whether two values are the same state (default: equal as plain data, sameValue). */
  same?(a: T, b: T): boolean;
  /** What a change no gesture named is called ("switch to Bezier"); default "change". */
  describe?(before: T, after: T): string;
  readonly limit?: number;
  readonly pauseMs?: number;
}

/** What happened, for the buttons and the live region. */
export type HistoryEvent =
  { readonly kind: 'undo' | 'redo'; readonly label: string } | { readonly kind: 'change' };

export interface UndoHistory {
  /** A gesture starts; a second `begin` with the same key continues it (the next keystroke). */
  begin(label: string, key?: string): void;
  /**
   * The open gesture ends: one step if it changed anything, named `label` if given. With a
   * `key`, only the gesture begun with that key ends (a field's change ends no drag).
   */
  end(label?: string, key?: string): void;
  /** One press of a repeated key: presses with the same key and short pauses are one step. */
  burst(label: string, key: string): void;
  /** Runs `change` as one step of its own (Reset). */
  record(label: string, change: () => void): void;
  /** Makes a step of a change that happened outside any gesture (call after each store frame). */
  settle(): void;
  /** Goes one step back; the label of the step undone, or undefined when there was none. */
  undo(): string | undefined;
  redo(): string | undefined;
  /** The step `undo` would undo, and `redo` redo. */
  undoLabel(): string | undefined;
  redoLabel(): string | undefined;
  subscribe(listener: (event: HistoryEvent) => void): () => void;
  destroy(): void;
}

/** Equal as plain data: numbers, strings, booleans, arrays and plain objects, compared deeply. */
export function sameValue(a: unknown, b: unknown): boolean {
  if (a === b) return true;
  if (typeof a === 'number' && typeof b === 'number') return Number.isNaN(a) && Number.isNaN(b);
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  const ka = Object.keys(a);
  const kb = Object.keys(b);
  if (ka.length !== kb.length) return false;
  const ra = a as Record<string, unknown>;
  const rb = b as Record<string, unknown>;
  return ka.every((k) => Object.hasOwn(rb, k) && sameValue(ra[k], rb[k]));
}

interface Entry<T> {
  readonly label: string;
  /** The state before the step (in the undo list) or after it (in the redo list). */
  readonly value: T;
}

/** The steps themselves: the states before each, the present, and travel between them. */
interface Timeline<T> {
  /** Makes a step of whatever changed since the last one, named `label`. */
  commit(label: string | ((before: T, after: T) => string)): void;
  travel(kind: 'undo' | 'redo'): string | undefined;
  undoLabel(): string | undefined;
  redoLabel(): string | undefined;
}

function createTimeline<T>(
  options: HistoryOptions<T>,
  emit: (event: HistoryEvent) => void,
): Timeline<T> {
  const same = options.same ?? sameValue;
  const limit = Math.max(1, options.limit ?? HISTORY_LIMIT);
  const past: Entry<T>[] = [];
  let future: Entry<T>[] = [];
  /** The state after the last step: the `before` of the next one. */
  let present = options.read();
  return {
    commit(label) {
      const now = options.read();
      if (same(now, present)) {
        present = now;
        return;
      }
      past.push({ label: typeof label === 'string' ? label : label(present, now), value: present });
      if (past.length > limit) past.splice(0, past.length - limit);
      future = [];
      present = now;
      emit({ kind: 'change' });
    },
    travel(kind) {
      const [from, to] = kind === 'undo' ? [past, future] : [future, past];
      const entry = from.pop();
      if (!entry) return undefined;
      to.push({ label: entry.label, value: options.read() });
      options.write(entry.value);
      // What the state holds now (a write may adjust what depends on it, a selection say).
      present = options.read();
      emit({ kind, label: entry.label });
      return entry.label;
    },
    undoLabel: () => past.at(-1)?.label,
    redoLabel: () => future.at(-1)?.label,
  };
}

export function createUndoHistory<T>(options: HistoryOptions<T>): UndoHistory {
  const pauseMs = options.pauseMs ?? BURST_PAUSE_MS;
  const listeners = new Set<(event: HistoryEvent) => void>();
  const timeline = createTimeline(options, (event) => listeners.forEach((l) => l(event)));
  let open: { label: string; key: string } | undefined;
  let timer: ReturnType<typeof setTimeout> | undefined;

  function stopTimer(): void {
    if (timer !== undefined) clearTimeout(timer);
    timer = undefined;
  }

  function end(label?: string, key?: string): void {
    if (!open || (key !== undefined && open.key !== key)) return;
    stopTimer();
    const name = label ?? open.label;
    open = undefined;
    timeline.commit(name);
  }

  const settle = (): void => {
    if (!open) timeline.commit((a, b) => options.describe?.(a, b) ?? 'change');
  };

  /** Ends any gesture and names any stray change, so the lists match the state. */
  const closeAll = (): void => {
    end();
    settle();
  };

  function begin(label: string, key = label): void {
    if (open?.key === key) {
      open.label = label;
      return;
    }
    closeAll();
    open = { label, key };
  }

  function travel(kind: 'undo' | 'redo'): string | undefined {
    // First, so a change still open is a step of its own (and clears the redo list).
    closeAll();
    return timeline.travel(kind);
  }

  return {
    begin,
    end,
    burst(label, key) {
      begin(label, key);
      stopTimer();
      timer = setTimeout(() => end(), pauseMs);
    },
    record(label, change) {
      closeAll();
      change();
      timeline.commit(label);
    },
    settle,
    undo: () => travel('undo'),
    redo: () => travel('redo'),
    undoLabel: timeline.undoLabel,
    redoLabel: timeline.redoLabel,
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
    destroy() {
      stopTimer();
      open = undefined;
      listeners.clear();
    },
  };
}
