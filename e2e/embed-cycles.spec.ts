/**
 * A course page that adds and removes `<curves-figure>` elements hundreds of
 * times (a single-page LMS swapping lessons): afterwards no animation frame is
 * pending or requested, no listener stays on window, document or the page's
 * nodes, no Resize/IntersectionObserver observes, no timer is left.
 * (e2e/embed.spec.ts checks one removal in detail; this is the long run.)
 *
 * CI runs a short version; `npm run soak` (CURVES_LAB_SOAK=full) the 500 cycles.
 */
import { expect, test } from './fixtures';
import { instrumentHeld, readHeld } from './heldResources';

const FULL = process.env.CURVES_LAB_SOAK === 'full';
// In CI: every kind of figure removed in each of the four ways.
const CYCLES = FULL ? 500 : 44;

/** Every kind of figure: the composed ones and each whole scene. */
const SCENES = [
  'lab',
  'hermite',
  'bezier',
  'spline',
  'representations',
  'cubic',
  'constraints',
  'blending',
  'continuity',
  'bernstein',
  'summary',
  'practice',
];

test('create/remove cycles of <curves-figure> leave no frames, listeners, observers or timers', async ({
  page,
}) => {
  test.setTimeout(FULL ? 600_000 : 90_000);
  await page.addInitScript(instrumentHeld);
  // A course page on the app's own origin, made up here: only the component's script in it.
  await page.route('**/course-cycles.html', (route) =>
    route.fulfill({
      contentType: 'text/html; charset=utf-8',
      body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Lessons</title></head>
<body><main id="lesson"></main><script type="module" src="./embed/curves-figure.js"></script></body></html>`,
    }),
  );
  await page.goto('./course-cycles.html');
  await page.waitForFunction(() => customElements.get('curves-figure') !== undefined);
  const before = await readHeld(page);
  const started = Date.now();

  // Four ways a figure goes: at once, once drawn, while playing, and right after an attribute change.
  const ways = await page.evaluate(
    async ({ scenes, cycles }) => {
      const lesson = document.querySelector('#lesson')!;
      const frame = (): Promise<number> => new Promise((r) => requestAnimationFrame(r));
      const ways = { atOnce: 0, drawn: 0, playing: 0, changed: 0, mostObserved: 0 };
      const held = (window as unknown as { __held: { resize: number } }).__held;
      for (let i = 0; i < cycles; i++) {
        const el = document.createElement('curves-figure') as HTMLElement & {
          ready: Promise<void>;
        };
        el.setAttribute('scene', scenes[i % scenes.length]!);
        lesson.append(el);
        const way = i % 4;
        if (way === 0) ways.atOnce++;
        else if (way === 1) {
          await el.ready;
          // The instrument sees what a live figure holds (so it would see what a dead one kept).
          ways.mostObserved = Math.max(ways.mostObserved, held.resize);
          ways.drawn++;
        } else if (way === 2) {
          await el.ready;
          const play = el.shadowRoot!.querySelector<HTMLButtonElement>('.play');
          if (play) {
            play.click();
            await frame();
            await frame();
            ways.playing++;
          } else ways.drawn++;
        } else {
          await el.ready;
          el.setAttribute('t', '0.7');
          el.setAttribute('projector', '');
          ways.changed++;
        }
        el.remove();
      }
      return ways;
    },
    { scenes: SCENES, cycles: CYCLES },
  );
  const seconds = (Date.now() - started) / 1000;

  // Timers the figures set on the way out (a live region's 60 ms, a font wait) have run by now.
  await page.waitForTimeout(500);
  const after = await readHeld(page);
  await page.waitForTimeout(300);
  const later = await readHeld(page);
  const figures = {
    cycles: CYCLES,
    ways,
    seconds,
    before,
    after: { ...after, pendingTimeouts: undefined },
  };
  console.log(`embed cycles figures ${JSON.stringify(figures)}`);
  test.info().annotations.push({ type: 'embed-cycles', description: JSON.stringify(figures) });

  expect(ways.playing, 'cycles that removed a playing figure').toBeGreaterThan(0);
  expect(ways.mostObserved, 'targets a live figure observes').toBeGreaterThan(0);
  expect(after.framesRequested, 'frames the figures asked for').toBeGreaterThan(CYCLES);
  expect(after.listeners, 'listeners left on the page').toEqual(before.listeners);
  expect(after.frames, 'animation frames pending').toBe(before.frames);
  expect(later.framesRequested, 'animation frames requested after the last removal').toBe(
    after.framesRequested,
  );
  expect(after.timeouts, `timeouts pending: ${after.pendingTimeouts.join('\n')}`).toBe(
    before.timeouts,
  );
  expect(after.intervals, 'intervals running').toBe(before.intervals);
  expect(after.resizeObserved, 'ResizeObserver targets').toBe(before.resizeObserved);
  expect(after.intersectionObserved, 'IntersectionObserver targets').toBe(
    before.intersectionObserved,
  );
  await expect(page.locator('curves-figure')).toHaveCount(0);
});
