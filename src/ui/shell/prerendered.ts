/**
 * A scene that arrives typeset (issue 20). The app build prerenders each scene's default state
 * (scripts/prerender-scenes.mjs); its preload script fetches the page of the URL's scene with
 * the entry, parses it, and — when the URL asks for that default state and nothing else —
 * shows it at once in the app's element, inert, before any of the app's code has run. The
 * app then takes it over: the typeset formulas go into the typeset cache, so that the scene
 * mounts without KaTeX, and the scene's prerendered part stays on screen until the scene's own
 * DOM replaces it, in one task, so no frame shows the scene missing.
 */
import { harvestTypesets } from '../kit/texCache';

/** The page as the preload script (scripts/vite-scene-preloads.mjs) hands it over. */
export interface PrerenderedPage {
  readonly scene: string;
  /** The parsed page; empty once shown (its nodes then are the app element's). */
  readonly body: HTMLElement;
  /** Whether it is on screen now, in the app's element. */
  readonly shown: boolean;
}

/** What of a shown page stays until its scene has mounted: the scene host's content. */
export interface ScenePlaceholder {
  readonly scene: string;
  readonly nodes: readonly Node[];
}

declare global {
  interface Window {
    /** Set by the build's preload script when the URL names a scene that has a page. */
    __curvesLabPrerendered?: Promise<PrerenderedPage | undefined>;
  }
}

/** Whether the URL's scene has a prerendered page on its way (only in the app build). */
export function prerenderedPageComing(): boolean {
  return window.__curvesLabPrerendered !== undefined;
}

/**
 * Waits for the URL's page, takes its formulas into the typeset cache, and returns what the
 * scene host must keep showing until its scene mounts (undefined when the page is not shown).
 */
export async function takePrerendered(root: HTMLElement): Promise<ScenePlaceholder | undefined> {
  const page = await window.__curvesLabPrerendered;
  if (!page) return undefined;
  harvestTypesets(page.shown ? root : page.body);
  if (!page.shown) return undefined;
  root.inert = false;
  delete root.dataset.prerendered;
  const host = root.querySelector('.scene-host');
  return host ? { scene: page.scene, nodes: [...host.childNodes] } : undefined;
}
