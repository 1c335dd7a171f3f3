/**
 * Reading the saved display settings. Storage is input like any other: it may hold garbage
 * JSON, the wrong types or a huge string (another app on the origin, a hand edit), or throw
 * on access (a sandboxed iframe, privacy mode). Whatever it holds, the result is valid
 * settings, and anything discarded is said in plain words. Pure: takes the storage.
 */

/** The slice of Storage this needs (so a test can hand in a fake, or one that throws). */
export type SettingsStorage = Pick<Storage, 'getItem' | 'removeItem'>;

export const SETTINGS_KEY = 'curves-lab:settings';

/** Far more than `{"projector":false}` needs; longer is not ours, and is not parsed. */
export const MAX_STORED_LENGTH = 1000;

export interface StoredSettings {
  readonly projector: boolean;
  /** A polite message about what was discarded, or why nothing can be saved. */
  readonly problem?: string;
}

const RESET = 'Saved display settings were unreadable and have been reset.';
export const BLOCKED =
  'This browser window does not let the page save settings (a private window or a sandboxed frame), so projector mode will not be remembered.';

export function readStoredSettings(open: () => SettingsStorage | undefined): StoredSettings {
  let storage: SettingsStorage | undefined;
  let raw: string | null;
  try {
    // Even reaching window.localStorage throws in a sandboxed frame.
    storage = open();
    if (!storage) return { projector: false };
    raw = storage.getItem(SETTINGS_KEY);
  } catch {
    return { projector: false, problem: BLOCKED };
  }
  if (raw === null) return { projector: false };
  const projector = raw.length <= MAX_STORED_LENGTH ? projectorOf(raw) : undefined;
  if (projector !== undefined) return { projector };
  try {
    storage.removeItem(SETTINGS_KEY);
  } catch {
    // Reset in memory only; the next visit says so again.
  }
  return { projector: false, problem: RESET };
}

/** `{"projector": true|false}` and nothing odd, or undefined. */
function projectorOf(raw: string): boolean | undefined {
  let parsed: unknown;
  try {
    parsed = JSON.parse(raw);
  } catch {
    return undefined;
  }
  if (!parsed || typeof parsed !== 'object' || Array.isArray(parsed)) return undefined;
  const value = (parsed as { projector?: unknown }).projector;
  return typeof value === 'boolean' ? value : undefined;
}
