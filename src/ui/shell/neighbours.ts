/**
 * The scenes a lecture steps to next, made ready while the page is idle: the next scene (Page
 * Down, a clicker's forward button) and the previous one. Their code is fetched, and the
 * formulas of their default state are taken into the typeset cache from the build's
 * prerendered pages (through the preload script, scripts/vite-scene-preloads.mjs). The step to
 * a neighbour then copies its formulas instead of typesetting them with KaTeX, as a second
 * visit does.
 */
import { whenIdle } from '../kit/idle';
import { harvestTypesets } from '../kit/texCache';
import { SCENE_CATALOG, type SceneEntry } from '../scenes/catalog';
import type { PrerenderedPage } from './prerendered';

declare global {
  interface Window {
    /** Set by the build's preload script: any scene's prerendered page, fetched and parsed. */
    __curvesLabScenePage?: (scene: string) => Promise<PrerenderedPage | undefined>;
  }
}

/**
 * How long a scene is left to itself once it is ready before its neighbours are fetched: a
 * first visit's own late work (KaTeX, the other bases' formulas, fonts) goes first.
 */
const SETTLE_MS = 2000;

/** Scenes whose code and formulas are here already (visited, or warmed). */
const warmed = new Set<string>();

/** The scenes one step away in the lecture's order, the next one first. */
export function neighboursOf(entry: SceneEntry): SceneEntry[] {
  const at = SCENE_CATALOG.indexOf(entry);
  if (at < 0) return [];
  return [SCENE_CATALOG[at + 1], SCENE_CATALOG[at - 1]].filter(
    (n): n is SceneEntry => n !== undefined,
  );
}

/** Fetches `entry`'s code and harvests its page's formulas (nothing is mounted). */
async function warm(entry: SceneEntry): Promise<void> {
  warmed.add(entry.id);
  // A neighbour that cannot be fetched now is fetched when it is opened, with its own message.
  await entry.load().catch(() => undefined);
  const page = await window.__curvesLabScenePage?.(entry.id).catch(() => undefined);
  if (page) harvestTypesets(page.body);
}

/**
 * Warms the neighbours of `entry` (the scene now shown, ready), each once, one per idle moment.
 * Returns the function that stops what has not started (the scene was left).
 */
export function warmNeighbours(entry: SceneEntry): () => void {
  warmed.add(entry.id);
  let stopped = false;
  let cancelIdle: (() => void) | undefined;
  const step = (queue: SceneEntry[]): void => {
    const next = queue.shift();
    if (!next || stopped) return;
    cancelIdle = whenIdle(() => {
      cancelIdle = undefined;
      if (!stopped) void warm(next).then(() => step(queue));
    });
  };
  const timer = window.setTimeout(
    () => step(neighboursOf(entry).filter((n) => !warmed.has(n.id))),
    SETTLE_MS,
  );
  return () => {
    stopped = true;
    window.clearTimeout(timer);
    cancelIdle?.();
  };
}

/** Forgets which scenes were warmed (tests). */
export function forgetWarmed(): void {
  warmed.clear();
}
