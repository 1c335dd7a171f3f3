import type { Plugin } from 'vite';

/** The asset name of a scene's page (before the build's hash). */
export declare function scenePageName(id: string): string;

/** The plugin (app build only). */
export declare function scenePrerender(): Plugin;
