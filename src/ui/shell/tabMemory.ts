/**
 * What one browser tab remembers while it is open (sessionStorage): each scene's last state,
 * as the URL parameters the scene recorded, so stepping away in a lecture and back finds the
 * curve as it was left; and the answers typed into check-yourself prompts. Per tab, not per
 * browser: a reload keeps them, a new tab (another student at the same lecture-hall machine,
 * the next lecture) starts afresh. Only the app uses it; an embedded figure never does.
 *
 * Storage is input like any other (storedSettings.ts): an entry that is not what this module
 * writes is dropped with a polite word, and storage that throws costs only the remembering.
 */

/** The slice of Storage this needs (so a test can hand in a fake, or one that throws). */
export type MemoryStorage = Pick<Storage, 'getItem' | 'setItem' | 'removeItem'>;

const SCENE_PREFIX = 'curves-lab:scene:';
const ANSWER_PREFIX = 'curves-lab:answer:';

/** Far more than any scene's URL state (a spline of a thousand ducks is about 12,000). */
export const MAX_REMEMBERED_LENGTH = 100_000;
/** A typed answer longer than this is not one (and is not kept). */
export const MAX_ANSWER_LENGTH = 2000;
/** More parameters than any scene records. */
const MAX_PARAMS = 32;

export interface Recalled {
  /** The scene's last parameters (without `scene`), or undefined when none are remembered. */
  readonly params?: Readonly<Record<string, string>>;
  /** A polite message when what was remembered could not be read (and has been forgotten). */
  readonly problem?: string;
}

export interface TabMemory {
  recallScene(id: string, title: string): Recalled;
  rememberScene(id: string, params: Readonly<Record<string, string>> | undefined): void;
  /** A typed answer, or '' when there is none. */
  recallAnswer(key: string): string;
  rememberAnswer(key: string, text: string): void;
}

export function createTabMemory(open: () => MemoryStorage | undefined): TabMemory {
  const storage = (): MemoryStorage | undefined => {
    try {
      // Even reaching window.sessionStorage throws in a sandboxed frame.
      return open();
    } catch {
      return undefined;
    }
  };
  const read = (key: string): string | null => {
    try {
      return storage()?.getItem(key) ?? null;
    } catch {
      return null;
    }
  };
  const write = (key: string, value: string | undefined): void => {
    try {
      const s = storage();
      if (value === undefined) s?.removeItem(key);
      else s?.setItem(key, value);
    } catch {
      // Full or blocked: this tab does without the memory.
    }
  };

  return {
    recallScene(id, title) {
      const raw = read(SCENE_PREFIX + id);
      if (raw === null) return {};
      const params = raw.length <= MAX_REMEMBERED_LENGTH ? paramsOf(raw) : undefined;
      if (params) return { params };
      write(SCENE_PREFIX + id, undefined);
      return {
        problem: `The state this tab remembered for the ${title} scene was unreadable, so it opens as new.`,
      };
    },
    rememberScene(id, params) {
      if (!params) return write(SCENE_PREFIX + id, undefined);
      const own = Object.fromEntries(Object.entries(params).filter(([key]) => key !== 'scene'));
      const text = JSON.stringify(own);
      write(SCENE_PREFIX + id, text.length <= MAX_REMEMBERED_LENGTH ? text : undefined);
    },
    recallAnswer(key) {
      const raw = read(ANSWER_PREFIX + key);
      return raw !== null && raw.length <= MAX_ANSWER_LENGTH ? raw : '';
    },
    rememberAnswer(key, text) {
      write(ANSWER_PREFIX + key, text && text.length <= MAX_ANSWER_LENGTH ? text : undefined);
    },
  };
}

/** `{"g": "…", "t": "…"}`: an object of strings, as rememberScene writes it; else undefined. */
function paramsOf(raw: string): Record<string, string> | undefined {
  let parsed: unknown;
  try {
    parsed = JSON.parse(raw);
  } catch {
    return undefined;
  }
  if (!parsed || typeof parsed !== 'object' || Array.isArray(parsed)) return undefined;
  const entries = Object.entries(parsed);
  if (entries.length > MAX_PARAMS) return undefined;
  for (const [key, value] of entries) {
    if (typeof value !== 'string' || key === 'scene') return undefined;
  }
  return Object.fromEntries(entries) as Record<string, string>;
}
