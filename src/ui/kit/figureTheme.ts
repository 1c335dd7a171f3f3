/**
 * The theme one figure draws with. The app's figures follow the app's settings
 * (the system's colour scheme, the projector setting); an embedded figure
 * follows its own `theme` and `projector` attributes, so a dark course page can
 * hold a dark figure whatever the reader's system says, and two figures on one
 * page can differ. Parts take one of these instead of reading the settings.
 */
import type { Theme } from '../../render/palette';
import { DARK_THEME, LIGHT_THEME, projectorTheme } from '../../render/palette';
import { onSettingsChange, theme } from './settings';

export interface FigureTheme {
  /** The palette, stroke scale and type size to draw with now. */
  current(): Theme;
  /** Calls `fn` whenever the theme changes; returns the unsubscribe. */
  onChange(fn: () => void): () => void;
}

/** The app's own theme: the settings. */
export const APP_THEME: FigureTheme = { current: theme, onChange: onSettingsChange };

export interface ThemeChoice {
  readonly dark: boolean;
  readonly projector: boolean;
}

export function themeFor(choice: ThemeChoice): Theme {
  const base = choice.dark ? DARK_THEME : LIGHT_THEME;
  return choice.projector ? projectorTheme(base) : base;
}

/** A figure's own theme, changed live with `set`. */
export interface OwnTheme extends FigureTheme {
  set(choice: ThemeChoice): void;
}

export function createOwnTheme(choice: ThemeChoice): OwnTheme {
  const listeners = new Set<() => void>();
  let now = themeFor(choice);
  let key = `${choice.dark}/${choice.projector}`;
  return {
    current: () => now,
    onChange(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
    set(next) {
      const nextKey = `${next.dark}/${next.projector}`;
      if (nextKey === key) return;
      key = nextKey;
      now = themeFor(next);
      listeners.forEach((fn) => fn());
    },
  };
}
