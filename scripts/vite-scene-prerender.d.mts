import type { Plugin } from 'vite';

/** The asset name of a scene's page (before the build's hash). */
export declare function scenePageName(id: string): string;

/** The plugins (app build only): the scenes' pages, the header shell of index.html. */
export declare function scenePrerender(): Plugin[];
