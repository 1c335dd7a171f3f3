/**
 * Scenes arrive typeset (issue 20, item 1): the build prerenders each scene's default state
 * (scripts/prerender-scenes.mjs); the page of `?scene=X` comes with the entry, and the app
 * takes its formulas (src/ui/shell/prerendered.ts): the scene opens without KaTeX, and a URL
 * with a state of its own typesets only the formulas that differ.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, readMatrix, test } from './fixtures';

// A first visit: nothing from a service worker's cache.
test.use({ serviceWorkers: 'block' });

interface TexCounts {
  readonly katexRuns: number;
  readonly formulas: number;
}

/** KaTeX's runs so far (the bench's counters, `?bench=1`) and the formulas on the page. */
async function texCounts(page: Page): Promise<TexCounts> {
  return page.evaluate(() => {
    const w = window as unknown as { __curvesLabBench: { texStats: { katexRuns: number } } };
    return {
      katexRuns: w.__curvesLabBench.texStats.katexRuns,
      formulas: document.querySelectorAll('.katex').length,
    };
  });
}

/** When KaTeX's own chunk was requested (Resource Timing), if it was. */
async function katexRequestedAt(page: Page): Promise<number[]> {
  return page.evaluate(() =>
    performance
      .getEntriesByType('resource')
      .filter((e) => /\/assets\/katex-[\w-]+\.js$/.test(e.name))
      .map((e) => e.startTime),
  );
}

test('the app opens a prerendered scene with its formulas from the page, without KaTeX', async ({
  page,
}) => {
  await openApp(page, 'scene=bezier&bench=1');
  await expect(page.locator('.scene-title')).toHaveText('Bezier curves');
  const counts = await texCounts(page);
  expect(counts.formulas).toBeGreaterThan(40);
  expect(counts.katexRuns).toBe(0);
  const firstRender = await page.evaluate(
    () => performance.getEntriesByName('curves-lab:first-render')[0]!.startTime,
  );
  for (const at of await katexRequestedAt(page)) expect(at).toBeGreaterThan(firstRender);
  // The scene is the app's now: a control point dragged by keys moves, its matrix follows.
  const p2 = page.locator('.handle[aria-label^="P2"]').first();
  await p2.focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await readMatrix(page, 'G'))[1]).toEqual(['1.1', '3']);
});

test('a URL with a state of its own typesets only the formulas that differ from the page', async ({
  page,
}) => {
  // Another t: T and Q(t) differ from the default page, the rest of the scene's TeX does not.
  await openApp(page, 'scene=lab&t=0.5&bench=1');
  expect(await readMatrix(page, 'T')).toEqual([['0.125', '0.25', '0.5', '1']]);
  const counts = await texCounts(page);
  expect(counts.formulas).toBeGreaterThan(15);
  expect(counts.katexRuns).toBeGreaterThan(0);
  expect(counts.katexRuns).toBeLessThanOrEqual(3);

  // Another basis differs in more: M, G, C, the legend; still not all of it is typeset again.
  await openApp(page, 'scene=lab&basis=hermite&bench=1');
  await expect(page.locator('#lab-basis')).toHaveValue('hermite');
  const hermite = await texCounts(page);
  expect(hermite.katexRuns).toBeGreaterThan(0);
  expect(hermite.katexRuns).toBeLessThan(hermite.formulas);
  expect(await readMatrix(page, 'M')).toEqual([
    ['2', '-2', '1', '1'],
    ['-3', '3', '-2', '-1'],
    ['0', '0', '1', '0'],
    ['1', '0', '0', '0'],
  ]);
  // Switching the basis later typesets with KaTeX, fetched by now or on demand.
  await page.locator('#lab-basis').selectOption('bezier');
  await expect.poll(async () => (await readMatrix(page, 'M'))[0]).toEqual(['-1', '3', '-3', '1']);
});

test('the contents and the print view never wait for a scene’s page', async ({ page }) => {
  await openApp(page, '');
  await expect(page.locator('.card')).toHaveCount(13);
  // Paper loads KaTeX itself and typesets everything: no formula is left as its source.
  await openApp(page, 'scene=hermite&view=print');
  expect(await page.locator('.katex').count()).toBeGreaterThan(10);
  await expect(page.locator('.tex-unavailable')).toHaveCount(0);
});

test('a scene taken over from its page is laid out as one opened without it', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  const handles = async (): Promise<number[][]> =>
    page.locator('.handle').evaluateAll((els) =>
      els.map((el) => {
        const r = el.getBoundingClientRect();
        return [Math.round(r.x), Math.round(r.y)];
      }),
    );
  // `t=0.3` is the default t: the same state, but a URL that does not count as the default.
  await openApp(page, 'scene=lab&t=0.3');
  const plain = await handles();
  await openApp(page, 'scene=lab');
  expect(await handles()).toEqual(plain);
  expect(plain).toHaveLength(4);
});

test('a basis switch in the lab copies its new formulas: the other bases were typeset at idle', async ({
  page,
}) => {
  await openApp(page, 'scene=lab&bench=1');
  type Stats = { katexRuns: number; warmRuns: number };
  const stats = (): Promise<Stats> =>
    page.evaluate(
      () =>
        (window as unknown as { __curvesLabBench: { texStats: Stats } }).__curvesLabBench.texStats,
    );
  // Three other bases: M, the products' names, G's rows and the legend lines (what they share
  // is typeset once). Done when the count stops growing.
  let last = -1;
  await expect
    .poll(
      async () => {
        const now = (await stats()).warmRuns;
        const done = now === last && now > 20;
        last = now;
        return done;
      },
      { timeout: 15_000, intervals: [500] },
    )
    .toBe(true);
  const before = await stats();
  for (const [id, row] of [
    ['hermite', ['2', '-2', '1', '1']],
    ['bspline', ['-\\frac{1}{6}', '\\frac{1}{2}', '-\\frac{1}{2}', '\\frac{1}{6}']],
    ['catmull-rom', ['-\\frac{1}{2}', '\\frac{3}{2}', '-\\frac{3}{2}', '\\frac{1}{2}']],
  ] as const) {
    await page.locator('#lab-basis').selectOption(id);
    await expect.poll(async () => (await readMatrix(page, 'M'))[0]).toEqual(row);
  }
  expect((await stats()).katexRuns).toBe(before.katexRuns);
});
