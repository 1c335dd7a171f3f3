/**
 * App-wide display settings: projector mode (persisted) and the colour scheme
 * (from the system). Stored settings are validated; anything else is dropped.
 */
import { DARK_THEME, LIGHT_THEME, projectorTheme, type Theme } from '../../render/palette';
import { SETTINGS_KEY, readStoredSettings } from './storedSettings';

export interface Settings {
  readonly projector: boolean;
  readonly dark: boolean;
}

const listeners = new Set<() => void>();

const darkQuery =
  typeof window !== 'undefined' ? window.matchMedia('(prefers-color-scheme: dark)') : undefined;
const stored =
  typeof window !== 'undefined'
    ? readStoredSettings(() => window.localStorage)
    : { projector: false, problem: undefined };
let current: Settings = { projector: stored.projector, dark: darkQuery?.matches ?? false };

/** A message about discarded stored settings, shown once by the app. */
export const settingsProblem = stored.problem;

// Only the app styles the document; an embedded figure must leave the host page alone.
let appliedTo: HTMLElement | undefined;

darkQuery?.addEventListener('change', () => {
  current = { ...current, dark: darkQuery.matches };
  if (appliedTo) applyToDocument(appliedTo);
  listeners.forEach((fn) => fn());
});

/** While true (the print view, a print in progress), figures draw as on paper. */
let onPaper = false;

/**
 * Paper is white whatever the screen's scheme, and its type is the page's, not the projector's:
 * while on, `settings()` and `theme()` say light and no projector (nothing is stored or announced).
 * Returns what it was, to put back.
 */
export function drawOnPaper(on: boolean): boolean {
  const was = onPaper;
  onPaper = on;
  return was;
}

export function settings(): Settings {
  return onPaper ? PAPER_SETTINGS : current;
}

const PAPER_SETTINGS: Settings = { projector: false, dark: false };

export function setProjector(on: boolean): void {
  if (on === current.projector) return;
  current = { ...current, projector: on };
  try {
    window.localStorage?.setItem(SETTINGS_KEY, JSON.stringify({ projector: on }));
  } catch {
    // Not persisted where storage is unavailable; the setting still applies.
  }
  if (appliedTo) applyToDocument(appliedTo);
  listeners.forEach((fn) => fn());
}

export function onSettingsChange(fn: () => void): () => void {
  listeners.add(fn);
  return () => listeners.delete(fn);
}

export function theme(): Theme {
  if (onPaper) return LIGHT_THEME;
  const base = current.dark ? DARK_THEME : LIGHT_THEME;
  return current.projector ? projectorTheme(base) : base;
}

export function applyToDocument(root: HTMLElement = document.documentElement): void {
  appliedTo = root;
  root.classList.toggle('projector', current.projector);
  root.classList.toggle('dark', current.dark);
}
