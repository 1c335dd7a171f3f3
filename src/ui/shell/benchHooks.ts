/**
 * Hooks for `npm run bench` (scripts/bench.mjs). A built bundle cannot be
 * imported from the page, so with `?bench=1` in the URL src/main.ts loads this
 * module and it puts the store's frame probe, the typeset counters and the
 * naive switch on `window`. Without that parameter it is never loaded: students
 * never pay for it.
 */
import { texMode, texStats } from '../kit/katexView';
import { frameProbe, type FrameProbe } from '../kit/store';

export interface CurvesLabBench {
  /** Called at the end of every store flush (see store.ts). */
  readonly frameProbe: FrameProbe;
  /** How many times KaTeX typeset live TeX, and how many matrix cells were written in place. */
  readonly texStats: { readonly renders: number; readonly cellUpdates: number };
  /** The naive baseline: every live matrix typeset again by KaTeX on every update. */
  naive(on: boolean): void;
}

declare global {
  interface Window {
    __curvesLabBench?: CurvesLabBench;
  }
}

/**
 * Puts the hooks on window. A function the entry calls, not a module's side effect: the
 * package says `"sideEffects": false` (for the math library), so the bundler dropped a body
 * that only ran on import, and the bench found no hooks.
 */
export function installBenchHooks(): void {
  window.__curvesLabBench = {
    frameProbe,
    texStats,
    naive(on) {
      texMode.naive = on;
    },
  };
}
