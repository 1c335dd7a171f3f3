/**
 * A basis switch in the lab writes into the formulas on the page only what differs from the
 * last basis's (issue 20: its INP): M, the panel's labels and the blending legend keep the
 * elements they share with the formulas they replace (src/ui/kit/morph.ts), so the browser
 * styles and lays out only what is new. What the page shows is exactly a fresh typeset.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, settled, sharedPageTest as test } from './fixtures';
import type { TraceEvent } from './mainThreadTrace';
import { traceMainThread } from './mainThreadTrace';

/** Where a switch writes TeX: M, the products' names and captions, G's row names, the legend. */
const SWITCHED = [
  '[data-matrix="M"]',
  '.matrix-panel .op',
  '.matrix-panel .caption',
  '.matrix-panel .row-labels',
  '.blending-plot .plot-legend',
  '.blending-plot .part-title',
];

/** Starts counting the elements put into the page (each with all it holds). */
async function countAdded(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as { __added: number; __addedObserver?: MutationObserver };
    w.__addedObserver?.disconnect();
    w.__added = 0;
    w.__addedObserver = new MutationObserver((records) => {
      for (const r of records)
        for (const n of r.addedNodes)
          if (n instanceof Element) w.__added += 1 + n.querySelectorAll('*').length;
    });
    w.__addedObserver.observe(document.body, { childList: true, subtree: true });
  });
}

/** The elements put in since `countAdded` (after the frame that drew them), and starts again. */
async function added(page: Page): Promise<number> {
  await settled(page);
  const n = await page.evaluate(() => (window as unknown as { __added: number }).__added);
  await countAdded(page);
  return n;
}

/** What the browser restyled (elements) and laid out again (objects) while `act` ran. */
async function restyledAndRelaid(page: Page, act: () => Promise<void>) {
  const own = await traceMainThread(page, ['devtools.timeline'], act);
  const sum = (name: string, of: (e: TraceEvent) => number | undefined): number =>
    own.filter((e) => e.name === name).reduce((n, e) => n + (of(e) ?? 0), 0);
  return {
    restyled: sum('UpdateLayoutTree', (e) => e.args?.elementCount),
    relaid: sum('Layout', (e) => e.args?.beginData?.dirtyObjects),
  };
}

/**
 * Waits until the live matrices have fitted their columns again (katexView.ts SETTLE_MS, 200
 * ms after their numbers changed), so that a trace holds its own switch's fit, not the last's.
 */
async function afterSettle(page: Page): Promise<void> {
  await page.waitForTimeout(400);
  await settled(page);
}

/** Each switched part's markup, in order. */
const switchedMarkup = (page: Page): Promise<string[]> =>
  page.evaluate(
    (selectors) =>
      selectors.flatMap((s) => [...document.querySelectorAll(s)].map((el) => el.outerHTML)),
    SWITCHED,
  );

test('a basis switch puts in only what differs from the last basis: M, its labels and the legend keep the elements they share', async ({
  page,
}) => {
  await openApp(page, 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25');
  const m = page.locator('[data-matrix="M"] > .katex');
  await m.evaluate((el) => ((window as unknown as { __m: Element }).__m = el));
  await page.focus('#lab-basis');
  await countAdded(page);
  await page.keyboard.press('ArrowDown');
  await expect(page.locator('.blending-plot .part-title')).toHaveText(/^Catmull/);
  // Bezier → Catmull–Rom: M's and the legend's fractions are new, their brackets, columns and
  // most spans are not (a whole new M, labels and legend: 1,217 elements).
  const toCatmullRom = await added(page);
  await page.keyboard.press('ArrowUp');
  await expect(page.locator('.blending-plot .part-title')).toHaveText(/^Bezier/);
  // And back: the integers again (701 elements anew).
  const toBezier = await added(page);
  expect(toCatmullRom, 'elements put in, Bezier → Catmull–Rom').toBeLessThan(800);
  expect(toBezier, 'elements put in, Catmull–Rom → Bezier').toBeLessThan(200);
  // M is the same formula on the page, written into.
  expect(await m.evaluate((el) => el === (window as unknown as { __m: Element }).__m)).toBe(true);
});

test('a basis switch restyles and lays out little more than its new formulas, not their MathML copies', async ({
  page,
}) => {
  await openApp(page, 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25');
  await page.focus('#lab-basis');
  const title = page.locator('.blending-plot .part-title');
  const toCatmullRom = await restyledAndRelaid(page, async () => {
    await page.keyboard.press('ArrowDown');
    await expect(title).toHaveText(/^Catmull/);
    await afterSettle(page);
  });
  const toBezier = await restyledAndRelaid(page, async () => {
    await page.keyboard.press('ArrowUp');
    await expect(title).toHaveText(/^Bezier/);
    await afterSettle(page);
  });
  // Measured (with the columns' fit after it): 631 elements and 994 layout objects, then 184
  // and 543; with each formula's MathML laid out 739 / 1,290 and 222 / 733.
  expect(toCatmullRom.restyled, 'restyled, Bezier → Catmull–Rom').toBeLessThan(680);
  expect(toCatmullRom.relaid, 'laid out, Bezier → Catmull–Rom').toBeLessThan(1100);
  expect(toBezier.restyled, 'restyled, Catmull–Rom → Bezier').toBeLessThan(200);
  expect(toBezier.relaid, 'laid out, Catmull–Rom → Bezier').toBeLessThan(620);
});

test('after basis switches, M, the labels and the legend are exactly what the same URL shows fresh', async ({
  page,
}) => {
  await openApp(page, 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25');
  await page.focus('#lab-basis');
  const select = page.locator('#lab-basis');
  for (const basis of ['catmull-rom', 'hermite', 'bspline', 'bezier', 'catmull-rom', 'hermite']) {
    await select.selectOption(basis);
    await settled(page);
    const shown = await switchedMarkup(page);
    await expect.poll(() => new URL(page.url()).searchParams.get('basis')).toBe(basis);
    await page.goto(page.url());
    await page.waitForSelector('html[data-ready="true"]');
    expect(await switchedMarkup(page), `${basis}, switched to and fresh`).toEqual(shown);
  }
});
