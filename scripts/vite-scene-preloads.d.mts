import type { Plugin, Rolldown } from 'vite';

/** scene id → the build's files (paths under outDir) that opening it asks for. */
export type ScenePreloadMap = Record<string, string[]>;

/** The map, from a finished app bundle (its entry and the scenes' dynamic entries). */
export declare function scenePreloadMap(
  bundle: Rolldown.OutputBundle,
  fontFiles?: readonly string[],
): ScenePreloadMap;

/** A part a scene fetches on demand, preloaded where the URL's `key` is `value`. */
export interface OnDemandPart {
  readonly scene: string;
  readonly key: string;
  readonly value: string;
  readonly module: RegExp;
}

export declare const ON_DEMAND: readonly OnDemandPart[];

/** Each on-demand part's files beyond the entry's and its scene's. */
export declare function onDemandPreloads(
  bundle: Rolldown.OutputBundle,
  map: ScenePreloadMap,
  parts?: readonly OnDemandPart[],
): { scene: string; key: string; value: string; files: string[] }[];

/** The classic script the page runs before its entry. */
export declare function scenePreloadScript(
  map: ScenePreloadMap,
  onDemand?: readonly { scene: string; key: string; value: string; files: readonly string[] }[],
): string;

/** The plugin (app build only). */
export declare function scenePreloads(): Plugin;

/** The app's stored settings, as the script reads them (src/ui/kit/storedSettings.ts). */
export declare const SETTINGS_KEY: string;
export declare const MAX_STORED_LENGTH: number;
