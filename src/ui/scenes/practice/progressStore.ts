/**
 * Where the practice scene keeps a student's progress: localStorage in the app, nothing in an
 * embedded figure (a course page's storage is its host's, not ours). Storage is input like any
 * other (ui/kit/storedSettings.ts): a record that cannot be read is dropped with a polite note,
 * storage that throws (a private window, a sandboxed frame) or is full costs only the keeping —
 * the progress still counts for the visit — and nothing is ever logged. The record itself is
 * the core's (practice/progress.ts): parseProgress takes whatever is stored.
 */
import type { Progress } from '../../../practice';
import {
  PROGRESS_STORAGE_KEY,
  PROGRESS_VERSION,
  emptyProgress,
  parseProgress,
  serializeProgress,
} from '../../../practice';

/** The slice of Storage this needs (a test hands in a fake, or one that throws). */
export type ProgressStorage = Pick<Storage, 'getItem' | 'setItem' | 'removeItem'>;

/** Longer than 200 recent exercises and ten kinds can be: not ours, and not parsed. */
export const MAX_PROGRESS_LENGTH = 100_000;

export const NOTES = {
  blocked:
    'This browser window does not let the page keep your progress (a private window or a sandboxed frame), so it counts for this visit only.',
  unreadable: 'Your saved progress could not be read, so it starts afresh.',
  unsaved:
    'Your progress could not be saved (the browser’s storage is full or blocked), so it counts for this visit only.',
  embedded:
    'An exercise embedded in a course page keeps no record in that page: open it in Curves Lab to keep your progress.',
} as const;

export interface ProgressStore {
  get(): Progress;
  /** Keeps `progress` (in memory at least; in storage where it can). */
  set(progress: Progress): void;
  /** Forgets every count and every exercise's state, here and in storage. */
  forget(): void;
  /** A polite note about how the progress is (not) kept, or undefined when all is well. */
  note(): string | undefined;
  /** Called when the record or the note changes (here, or in another tab of the same browser). */
  subscribe(listener: () => void): () => void;
  destroy(): void;
}

/** A stored record is ours when it is JSON of this version, not too long; else it is unreadable. */
function readable(raw: string): boolean {
  if (raw.length > MAX_PROGRESS_LENGTH) return false;
  try {
    const value: unknown = JSON.parse(raw);
    return (
      typeof value === 'object' &&
      value !== null &&
      (value as { version?: unknown }).version === PROGRESS_VERSION
    );
  } catch {
    return false;
  }
}

/**
 * The stored record, or a note: storage that throws is blocked; an unreadable record is removed
 * (it would say so on every visit) and the progress starts afresh.
 */
function readStored(s: ProgressStorage): { progress?: Progress; note?: string } {
  let raw: string | null;
  try {
    raw = s.getItem(PROGRESS_STORAGE_KEY);
  } catch {
    return { note: NOTES.blocked };
  }
  if (raw === null) return { progress: emptyProgress() };
  if (readable(raw)) return { progress: parseProgress(raw) };
  try {
    s.removeItem(PROGRESS_STORAGE_KEY);
  } catch {
    // Dropped in memory only; the next visit says so again.
  }
  return { progress: emptyProgress(), note: NOTES.unreadable };
}

/**
 * The store over `open()` (window.localStorage in the app). `open` undefined: an embedded
 * figure, which keeps the progress of the visit in memory and says why it keeps no more.
 */
export function createProgressStore(
  open: (() => ProgressStorage | undefined) | undefined,
  target: Pick<Window, 'addEventListener' | 'removeEventListener'> | undefined = undefined,
): ProgressStore {
  const listeners = new Set<() => void>();
  const changed = (): void => listeners.forEach((fn) => fn());
  let progress = emptyProgress();
  let note: string | undefined = open ? undefined : NOTES.embedded;

  const storage = (): ProgressStorage | undefined => {
    if (!open) return undefined;
    try {
      // Even reaching window.localStorage throws in a sandboxed frame.
      return open();
    } catch {
      note = NOTES.blocked;
      return undefined;
    }
  };

  const load = (): void => {
    const s = storage();
    if (!s) return;
    const read = readStored(s);
    if (read.progress) progress = read.progress;
    if (read.note) note = read.note;
  };
  load();

  const write = (value: string | undefined): void => {
    const s = storage();
    if (!s) return;
    try {
      if (value === undefined) s.removeItem(PROGRESS_STORAGE_KEY);
      else s.setItem(PROGRESS_STORAGE_KEY, value);
      if (note === NOTES.unsaved) note = undefined;
    } catch {
      note = NOTES.unsaved;
    }
  };

  // Another tab of the same browser kept a check: this one shows it too.
  const onStorage = (e: Event): void => {
    const key = (e as StorageEvent).key;
    if (key !== PROGRESS_STORAGE_KEY && key !== null) return;
    load();
    changed();
  };
  if (open && target) target.addEventListener('storage', onStorage);

  return {
    get: () => progress,
    set(next) {
      if (next === progress) return;
      progress = next;
      write(serializeProgress(next));
      changed();
    },
    forget() {
      progress = emptyProgress();
      write(undefined);
      changed();
    },
    note: () => note,
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
    destroy() {
      listeners.clear();
      if (open && target) target.removeEventListener('storage', onStorage);
    },
  };
}
