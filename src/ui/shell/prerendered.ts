/**
 * A scene that arrives typeset (issue 20). The app build prerenders each scene's default state
 * (scripts/prerender-scenes.mjs); its preload script fetches the page of the URL's scene with
 * the entry and parses it. The app takes its typeset formulas into the typeset cache, so a URL
 * with a state of its own typesets only the formulas that differ from the default's.
 *
 * A URL that asks for the default state shows the page's scene in the scene host as soon as it
 * has come (the header has painted already), and the scene adopts its elements in place
 * (kit/adoption.ts) rather than building a copy. A copy shown beside or after the page was
 * measured first: the browser laid the whole page out twice, and both first paint and first
 * complete render came later than with no page shown (lab 360/566 ms and 572/638 ms against
 * 260/445 ms); the whole page as the first paint made that paint wait for the page.
 */
import { adoptPage } from '../kit/adoption';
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
  /** The page itself, once it came (undefined if it did not). */
  readonly page: Promise<PrerenderedPage | undefined>;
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
    page: coming,
  };
}

/**
 * Shows the page's scene in the scene host as soon as it has come with its formulas cached and
 * its scene's stylesheets in (laid out before them, it would be laid out again when they come),
 * for the scene to adopt when its code arrives (kit/adoption.ts) — when the URL asks for the
 * page's own state and the host is still empty (`current`: the user has not moved on). It does
 * not wait for KaTeX's faces: waiting put their download before the page's layout rather than
 * beside it (bezier's first complete render 386 ms against 342 ms without adoption, in one
 * A/B at load 1–3; 363 ms without the wait). Resolves whether it was shown.
 */
export async function showPrerendered(
  host: HTMLElement,
  prerendered: PrerenderedFormulas,
  current: () => boolean,
): Promise<boolean> {
  if (!prerendered.complete) return false;
  const [page] = await Promise.all([prerendered.page, prerendered.cached, sceneStylesheets()]);
  const scene = page?.body.querySelector('.scene-host');
  if (!page || !scene?.firstElementChild || host.firstChild || !current()) return false;
  host.replaceChildren(...scene.childNodes);
  host.dataset.scene = page.scene;
  adoptPage(host);
  return true;
}

/**
 * The scene's stylesheets, which the preload script asked for (`preload as=style`), applied and
 * loaded: Vite's own preload helper adds them when the scene's code is imported (then they are
 * waited for here), else they are added here as it would (and it then finds them).
 */
function sceneStylesheets(): Promise<unknown> {
  const preloads = document.head.querySelectorAll<HTMLLinkElement>(
    'link[rel="preload"][as="style"]',
  );
  return Promise.all([...preloads].map((preload) => stylesheetLoaded(preload)));
}

function stylesheetLoaded(preload: HTMLLinkElement): Promise<unknown> {
  let link = [...document.head.querySelectorAll<HTMLLinkElement>('link[rel="stylesheet"]')].find(
    (l) => l.href === preload.href,
  );
  if (link?.sheet) return Promise.resolve();
  if (!link) {
    link = document.createElement('link');
    link.rel = 'stylesheet';
    link.crossOrigin = preload.crossOrigin ?? '';
    link.href = preload.href;
    document.head.append(link);
  }
  const added = link;
  return new Promise((resolve) => {
    added.addEventListener('load', resolve);
    added.addEventListener('error', resolve);
  });
}
