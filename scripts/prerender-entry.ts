/** What scripts/prerender-scenes.mjs runs of the app, bundled for Node by one SSR build. */
export { createApp } from '../src/ui/shell/app';
export { whenSceneReady } from '../src/ui/kit/readiness';
export { loadKatex } from '../src/ui/kit/katexView';
export { SCENE_CATALOG } from '../src/ui/scenes/catalog';
export { stampElements } from '../src/ui/kit/adoption';
