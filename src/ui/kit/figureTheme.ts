/**
 * The theme one figure draws with. The app's figures follow the app's settings
 * (the system's colour scheme, the projector setting); an embedded figure
 * follows its own `theme` and `projector` attributes, so a dark course page can
 * hold a dark figure whatever the reader's system says, and two figures on one
 * page can differ. A scene gets its figure's theme in its context
 * (SceneContext.theme) and hands it to its parts; nothing below the shell reads
 * the settings.
 */
import type { Theme } from '../../render/palette';
import { DARK_THEME, LIGHT_THEME, projectorTheme } from '../../render/palette';
import { onSettingsChange, settings, theme } from './settings';

export interface ThemeChoice {
  readonly dark: boolean;
  readonly projector: boolean;
}

export interface FigureTheme {
  /** The palette, stroke scale and type size to draw with now. */
  current(): Theme;
  /** Whether the figure is shown on a projector (large type: a scene may fold its secondary panels). */
  projector(): boolean;
  /** Calls `fn` whenever the theme changes; returns the unsubscribe. */
  onChange(fn: () => void): () => void;
}

/** The app's own theme: the settings. */
export const APP_THEME: FigureTheme = {
  current: theme,
  projector: () => settings().projector,
  onChange: onSettingsChange,
};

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
  let chosen = { dark: choice.dark, projector: choice.projector };
  let now = themeFor(chosen);
  return {
    current: () => now,
    projector: () => chosen.projector,
    onChange(fn) {
      listeners.add(fn);
      return () => listeners.delete(fn);
    },
    set(next) {
      if (next.dark === chosen.dark && next.projector === chosen.projector) return;
      chosen = { dark: next.dark, projector: next.projector };
      now = themeFor(chosen);
      listeners.forEach((fn) => fn());
    },
  };
}
