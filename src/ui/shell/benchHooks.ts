/**
 * Hooks for `npm run bench` (scripts/bench.mjs). A built bundle cannot be
 * imported from the page, so with `?bench=1` in the URL main.ts loads this module and
 * puts the store's frame probe, the typeset counters and the naive switch on `window`.
 * Without that parameter it is never loaded: students never pay for it.
 */
import { loadKatex, texMode, texStats } from '../kit/katexView';
import { frameProbe, type FrameProbe } from '../kit/store';

export interface CurvesLabBench {
  /** Called at the end of every store flush (see store.ts). */
  readonly frameProbe: FrameProbe;
  /** How often live TeX was set and KaTeX ran, and how many matrix cells were written in place. */
  readonly texStats: {
    readonly renders: number;
    readonly katexRuns: number;
    readonly warmRuns: number;
    readonly cellUpdates: number;
  };
  /** The naive baseline: every live matrix typeset again by KaTeX on every update. */
  naive(on: boolean): void;
}

declare global {
  interface Window {
    __curvesLabBench?: CurvesLabBench;
  }
}

/**
 * Puts the hooks on `window` (main.ts calls it with `?bench=1`). A function, not a top-level
 * statement: package.json declares the code free of side effects (for the math library), so
 * the build drops a module's top-level work when nothing of it is used — the bench found
 * `window.__curvesLabBench` missing after that line landed.
 */
export function installBenchHooks(): void {
  window.__curvesLabBench = {
    frameProbe,
    texStats,
    naive(on) {
      texMode.naive = on;
      // The naive baseline typesets with KaTeX every time (a prerendered scene had none yet).
      if (on) void loadKatex();
    },
  };
}
