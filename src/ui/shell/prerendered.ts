/**
 * A scene that arrives typeset (issue 20). The app build prerenders each scene's default state
 * (scripts/prerender-scenes.mjs); its preload script fetches the page of the URL's scene with
 * the entry and parses it. The app takes its typeset formulas into the typeset cache before it
 * builds, so the scene mounts without KaTeX — and a URL with a state of its own typesets only
 * the formulas that differ from the default's.
 *
 * The page itself is not shown. Showing it first (before any of the app's code ran, or in the
 * scene host until the scene's code came) was built and measured: the browser then lays the
 * whole page out twice, and both first paint and first complete render came later — lab
 * 360/566 ms and 572/638 ms against 260/445 ms, bezier 504/824 and 656/831 against 288/521.
 */
import { harvestTypesets } from '../kit/texCache';

/** The page as the preload script (scripts/vite-scene-preloads.mjs) hands it over. */
export interface PrerenderedPage {
  readonly scene: string;
  /** The parsed page. */
  readonly body: HTMLElement;
}

declare global {
  interface Window {
    /** Set by the build's preload script when the URL names a scene that has a page. */
    __curvesLabPrerendered?: Promise<PrerenderedPage | undefined>;
  }
}

/** What the first scene can count on from the URL's prerendered page. */
export interface PrerenderedFormulas {
  /** Resolves when the page's formulas are in the typeset cache (or it never came). */
  readonly cached: Promise<void>;
  /** Whether the URL asks for the page's own state (`bench` aside): then they are all it needs. */
  readonly complete: boolean;
}

/** The URL's prerendered page, taken into the typeset cache; undefined without one (dev, the single file). */
export function takePrerendered(): PrerenderedFormulas | undefined {
  const coming = window.__curvesLabPrerendered;
  if (!coming) return undefined;
  const keys = [...new URLSearchParams(location.search).keys()].filter((k) => k !== 'bench');
  return {
    cached: coming.then((page) => {
      if (page) harvestTypesets(page.body);
    }),
    complete: keys.length === 1 && keys[0] === 'scene',
  };
}
