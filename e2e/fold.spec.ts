/**
 * Nothing important below the fold: on the two lecture-hall screens (1280×720
 * and 1920×1080), in the normal and the projector setting, every scene shows
 * its figure, its key matrices and its controls on load, without scrolling.
 * One page per size and setting walks the scenes with the arrow key, as a
 * lecturer would.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, test } from './fixtures';
import type { SceneId } from './sceneOrder';
import { SCENE_ORDER } from './sceneOrder';

/** Per scene, what its main point relies on; every selector must match something. */
const IMPORTANT: Readonly<Record<SceneId, readonly string[]>> = {
  spline: ['.spline-figure .plane-canvas', '.toolbar'],
  representations: ['.repr-panel .plane-canvas', '.u-control', '.toolbar'],
  paths: ['.paths-figure .space-stage-main', '.paths-speed-canvas', '.paths-speed-row', '.toolbar'],
  cubic: ['.cubic-area-curve .plane-canvas', '.cubic-area-matrices [data-matrix]', '.toolbar'],
  constraints: ['.cs-slot', '[data-matrix="A"]', '[data-matrix="M"]', '.cs-curve .plane-canvas'],
  hermite: [
    '.curve-view .plane-canvas',
    '.blending-plot .plot-canvas',
    '.matrix-panel [data-matrix]',
    '.toolbar',
  ],
  blending: [
    '.family .plane-canvas',
    '.family .plot-canvas',
    '.family .plot-legend',
    '.sum-panel',
    '.toolbar',
  ],
  continuity: [
    '.area-figure .plane-canvas',
    '.area-plots .plot-canvas',
    '.continuity-badges',
    '.toolbar',
  ],
  // G_h = M_hb G_b beside the figure, and where the derivation of M_b begins (it is open).
  bezier: [
    '.bezier-curve .plane-canvas',
    '.conversion-panel [data-matrix]',
    '.bezier-derivation .fold-title',
    '.toolbar',
  ],
  bernstein: ['.bern-plot .plot-canvas', '.toolbar'],
  summary: ['.scene-title'],
  // The exercise as an instructor projects it: its givens, every field to fill, and Check.
  practice: [
    '.exercise-givens [data-matrix]',
    '.practice-grid-part .answer-input',
    '.exercise-actions',
    '.toolbar',
  ],
  lab: [
    '.curve-view .plane-canvas',
    '.blending-plot .plot-canvas',
    '.matrix-panel [data-matrix]',
    '.toolbar',
  ],
};
/** What a 1920×1080 screen has room for besides, in either setting. */
const IMPORTANT_WHEN_TALL: Readonly<Partial<Record<SceneId, readonly string[]>>> = {
  bezier: ['.bezier-derivation [data-matrix]', '.bezier-matrices [data-matrix]'],
};
const ORDER = SCENE_ORDER;

interface Outside {
  readonly selector: string;
  readonly count: number;
  /** Boxes that are not entirely inside the viewport: "top-bottom / left-right". */
  readonly outside: string[];
}

async function measure(page: Page, selectors: readonly string[]): Promise<Outside[]> {
  return page.evaluate((list) => {
    const w = document.documentElement.clientWidth;
    const h = window.innerHeight;
    return list.map((selector) => {
      const els = [...document.querySelectorAll(`.scene-host ${selector}`)];
      const outside: string[] = [];
      for (const el of els) {
        const r = el.getBoundingClientRect();
        if (r.top < -0.5 || r.left < -0.5 || r.bottom > h + 0.5 || r.right > w + 0.5)
          outside.push(
            `${Math.round(r.top)}-${Math.round(r.bottom)} / ${Math.round(r.left)}-${Math.round(r.right)}`,
          );
      }
      return { selector, count: els.length, outside };
    });
  }, selectors);
}

const SIZES = [
  { width: 1280, height: 720 },
  { width: 1920, height: 1080 },
] as const;

for (const projector of [false, true]) {
  for (const size of SIZES) {
    const setting = projector ? 'projector' : 'normal';
    test(`every scene fits above the fold at ${size.width}×${size.height}, ${setting}`, async ({
      page,
    }) => {
      await page.setViewportSize(size);
      await page.addInitScript(
        (on) => localStorage.setItem('curves-lab:settings', JSON.stringify({ projector: on })),
        projector,
      );
      await openApp(page, `scene=${ORDER[0]}`);
      await expect(page.locator('html')).toHaveClass(projector ? /projector/ : /^(?!.*projector)/);
      for (const [i, id] of ORDER.entries()) {
        if (i > 0) {
          await page.locator('body').press('ArrowRight');
          await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', id);
          await page.waitForSelector('html[data-ready="true"]');
        }
        expect(await page.evaluate(() => window.scrollY), `${id} opens at the top`).toBe(0);
        const tall = size.height >= 1000 ? (IMPORTANT_WHEN_TALL[id] ?? []) : [];
        const found = await measure(page, [...IMPORTANT[id], ...tall]);
        for (const f of found) {
          expect(f.count, `${id}: ${f.selector} is on the page`).toBeGreaterThan(0);
          expect(f.outside, `${id}: ${f.selector} lies inside the viewport`).toEqual([]);
        }
        if (id === 'bezier') {
          // M_b derived and the live Q = T M_b G_b are what the scene is about: open on every
          // screen. De Casteljau's numbers (the canvas draws them) open where there is room.
          const open = await page
            .locator('.bezier-grid .fold-panel')
            .evaluateAll((els) => els.map((e) => (e as HTMLDetailsElement).open));
          expect(open).toEqual([true, true, size.height >= 1000 && !projector]);
        }
      }
    });
  }
}
