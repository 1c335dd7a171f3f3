/**
 * The app build's prerendered scenes (issue 20): each scene's default state as HTML
 * (scripts/prerender-scenes.mjs), emitted as `assets/scene-<id>-<hash>.html`. The scene
 * preloads (scripts/vite-scene-preloads.mjs) list each page with its scene's files, and their
 * script fetches the page of the URL's scene with the entry. index.html gets the app's header
 * as a shell in its `#app` (scripts/header-shell.mjs): the first paint shows it.
 *
 * Only the app build has them: the single file opens from disk (no fetch), the embed is one
 * module for other people's pages. `npm start` (the dev server) has none: the app typesets
 * as it always could.
 */
import { withHeaderShell } from './header-shell.mjs';
import { prerenderScenes } from './prerender-scenes.mjs';

/** The asset name of a scene's page (before the build's hash). */
export const scenePageName = (id) => `scene-${id}.html`;

/** @returns {import('vite').Plugin[]} */
export function scenePrerender() {
  let root = '';
  let header = '';
  const pages = {
    name: 'curves-lab:scene-prerender',
    apply: 'build',
    configResolved(config) {
      root = config.root;
    },
    generateBundle: {
      // Before the scene preloads (order 'post') look for the pages in the bundle.
      order: 'pre',
      async handler() {
        const prerendered = await prerenderScenes(root);
        header = prerendered.header;
        for (const [id, html] of Object.entries(prerendered.pages)) {
          this.emitFile({ type: 'asset', name: scenePageName(id), source: html });
        }
      },
    },
  };
  const shell = {
    name: 'curves-lab:header-shell',
    apply: 'build',
    generateBundle: {
      // After vite:build-html has written index.html into the bundle.
      order: 'post',
      handler(_options, bundle) {
        const html = bundle['index.html'];
        if (!html || html.type !== 'asset' || !header) return;
        html.source = withHeaderShell(String(html.source), header);
      },
    },
  };
  return [pages, shell];
}
