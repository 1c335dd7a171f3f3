import type { Plugin, Rolldown } from 'vite';

/** scene id → the build's files (paths under outDir) that opening it asks for. */
export type ScenePreloadMap = Record<string, string[]>;

/** src/ui/kit/storedSettings.ts's key, which the script reads. */
export declare const SETTINGS_KEY: string;

/** The map, from a finished app bundle (its entry and the scenes' dynamic entries). */
export declare function scenePreloadMap(
  bundle: Rolldown.OutputBundle,
  fontFiles?: readonly string[],
): ScenePreloadMap;

/** The classic script the page runs before its entry. */
export declare function scenePreloadScript(map: ScenePreloadMap): string;

/** The plugin (app build only). */
export declare function scenePreloads(): Plugin;
