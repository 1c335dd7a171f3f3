/**
 * The app's readiness contract, in one place. Tests, the bench and the
 * screenshot script wait for it; nothing else should guess.
 *
 * - `html[data-ready="true"]`: the scene the URL names (or the contents) is
 *   mounted, its formulas are typeset (none waits for KaTeX), one frame has drawn
 *   it, and the fonts it asked for are loaded.
 * - While the app opens another scene (its code may still be on its way),
 *   `data-ready` is "false"; it turns "true" again when that scene is ready.
 *   A scene superseded before it was ready never turns it "true".
 * - `whenSceneReady()` resolves at the same moment (at once if ready now).
 * - The first time only: `performance.mark('curves-lab:first-render')`.
 */
import { whenTexSettled } from './katexView';

const FIRST_RENDER_MARK = 'curves-lab:first-render';

let generation = 0;
let ready = false;
let waiters: (() => void)[] = [];
let marked = false;

/** A scene is being opened: not ready until `sceneMounted` says so for this same opening. */
export function sceneOpening(): number {
  generation++;
  ready = false;
  document.documentElement.dataset.ready = 'false';
  return generation;
}

/**
 * The scene of opening `id` is in the DOM: ready after the next frame has drawn it and the
 * fonts are in — unless another opening started meanwhile.
 */
export function sceneMounted(id: number): void {
  void whenTexSettled().then(() =>
    requestAnimationFrame(() => {
      void document.fonts.ready.then(() => {
        if (id !== generation) return;
        ready = true;
        document.documentElement.dataset.ready = 'true';
        if (!marked) {
          marked = true;
          performance.mark(FIRST_RENDER_MARK);
        }
        const done = waiters;
        waiters = [];
        for (const resolve of done) resolve();
      });
    }),
  );
}

/** Resolves when the current scene is ready (see above). */
export function whenSceneReady(): Promise<void> {
  return ready ? Promise.resolve() : new Promise((resolve) => waiters.push(resolve));
}
