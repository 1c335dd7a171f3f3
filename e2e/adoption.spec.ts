/**
 * A scene is shown prerendered before its code has run, and the scene takes that page over in
 * place (issue 20, item 1; src/ui/kit/adoption.ts): the browser lays the scene out once, and
 * what the app ends with is the DOM it would have built without the page.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, test } from './fixtures';
import { SCENE_CATALOG } from '../src/ui/scenes/catalog';

// A first visit: nothing from a service worker's cache.
test.use({ serviceWorkers: 'block' });

interface Watch {
  /** performance.now() when the scene host first had children. */
  shownAt?: number;
  /** Whether a scene title was among them. */
  titleShown?: boolean;
  /** Elements added under the host after that, in all. */
  added: number;
  /** The elements seen then, to check they are the ones the scene ends with. */
  firstFormula?: Element | null;
  title?: Element | null;
}

/** Watches the scene host from the page's start: when it first shows a scene, what is added later. */
async function watchHost(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const watch: Watch = { added: 0 };
    (window as unknown as { __watch: Watch }).__watch = watch;
    const countElements = (node: Node): number =>
      node instanceof Element ? 1 + node.querySelectorAll('*').length : 0;
    new MutationObserver((records) => {
      const host = document.querySelector('.scene-host');
      if (!host) return;
      for (const r of records) {
        if (!host.contains(r.target)) continue;
        if (watch.shownAt === undefined) {
          watch.shownAt = performance.now();
          watch.titleShown = host.querySelector('.scene-title') !== null;
          watch.firstFormula = host.querySelector('.katex');
          watch.title = host.querySelector('.scene-title');
          continue;
        }
        for (const n of r.addedNodes) watch.added += countElements(n);
      }
    }).observe(document, { childList: true, subtree: true });
  });
}

test('a plain scene URL shows its prerendered scene before the scene’s code runs, and the scene adopts it in place', async ({
  page,
}) => {
  await watchHost(page);
  for (const id of ['lab', 'bezier']) {
    await openApp(page, `scene=${id}&bench=1`);
    const seen = await page.evaluate(() => {
      const w = window as unknown as {
        __watch: Watch;
        __curvesLabBench: { texStats: { katexRuns: number } };
      };
      const { __watch: watch } = w;
      const mark = performance.getEntriesByName('curves-lab:first-render')[0]!.startTime;
      return {
        titleShown: watch.titleShown,
        shownBeforeFirstRender: watch.shownAt! < mark,
        sameFormula: watch.firstFormula?.isConnected === true,
        sameTitle:
          watch.title?.isConnected === true &&
          watch.title === document.querySelector('.scene-title'),
        added: watch.added,
        elements: document.querySelectorAll('.scene-host *').length,
        katexRuns: w.__curvesLabBench.texStats.katexRuns,
      };
    });
    // The first thing the host showed was the whole scene, typeset, before the scene was ready.
    expect(seen.titleShown, id).toBe(true);
    expect(seen.shownBeforeFirstRender, id).toBe(true);
    // The scene kept the page's elements: its formulas and title are the ones shown first,
    // nothing was typeset, and what it added is a small part of the scene (measured: the lab
    // 8 of about 1,500 elements, bezier 84 of about 4,400 — a folded panel’s title, which the
    // fold moves out of its panel, goes back in first).
    expect(seen.sameFormula, id).toBe(true);
    expect(seen.sameTitle, id).toBe(true);
    expect(seen.katexRuns, id).toBe(0);
    expect(seen.added, id).toBeLessThan(seen.elements * 0.05);
  }
});

test('Page Down copies the next scene’s formulas: its page was fetched while the scene before sat idle', async ({
  page,
}) => {
  // Hermite's neighbours (blending next, then constraints) are fetched once it has settled.
  const fetched = page.waitForResponse((r) => /\/scene-blending-[\w-]+\.html$/.test(r.url()));
  await openApp(page, 'scene=hermite&bench=1');
  await fetched;
  const katexRuns = (): Promise<number> =>
    page.evaluate(
      () =>
        (window as unknown as { __curvesLabBench: { texStats: { katexRuns: number } } })
          .__curvesLabBench.texStats.katexRuns,
    );
  // Its formulas reach the cache once the page is parsed (the frame after it came).
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 50))));
  const before = await katexRuns();
  await page.keyboard.press('PageDown');
  await expect(page).toHaveURL(/scene=blending/);
  await page.waitForSelector('html[data-ready="true"]');
  expect(await katexRuns(), 'formulas KaTeX typeset for the blending scene').toBe(before);
  // Its formulas are typeset all the same: each has KaTeX's visible part.
  const formulas = await page.locator('.scene-host .katex').count();
  expect(formulas).toBeGreaterThan(10);
  await expect(page.locator('.scene-host .katex > .katex-html')).toHaveCount(formulas);
});

/**
 * `#app` written out with attributes in order, so that two DOMs compare as strings. Form state
 * (value, checked) is read from the properties, which is what the user sees.
 */
async function canonicalApp(page: Page): Promise<string> {
  return page.evaluate(() => {
    const out: string[] = [];
    const walk = (node: Node): void => {
      if (node.nodeType === Node.TEXT_NODE) {
        out.push((node as Text).data);
        return;
      }
      if (!(node instanceof Element)) return;
      // A style as the browser reads it (a page's `#0072B2` is the app's `rgb(0, 114, 178)`).
      const style = (node as HTMLElement).style as CSSStyleDeclaration | undefined;
      const attrs = node
        .getAttributeNames()
        .sort()
        .map((n) => `${n}="${n === 'style' && style ? style.cssText : node.getAttribute(n)}"`);
      if (node instanceof HTMLInputElement)
        attrs.push(`:value="${node.value}"`, `:checked=${node.checked}`);
      if (node instanceof HTMLSelectElement) attrs.push(`:value="${node.value}"`);
      out.push(`<${node.localName} ${attrs.join(' ')}>`);
      node.childNodes.forEach(walk);
      out.push(`</${node.localName}>`);
    };
    walk(document.getElementById('app')!);
    return out.join('');
  });
}

/** Where two strings first differ, with a little of each around it (a readable failure). */
function firstDifference(a: string, b: string): { adopted: string; built: string } | undefined {
  if (a === b) return undefined;
  let i = 0;
  while (i < a.length && a[i] === b[i]) i++;
  const from = Math.max(0, i - 160);
  return { adopted: a.slice(from, i + 160), built: b.slice(from, i + 160) };
}

for (const size of [
  { name: 'desktop', width: 1280, height: 800 },
  { name: 'phone', width: 390, height: 844 },
]) {
  test(`what the app adopts is the DOM it builds without a page, every scene (${size.name})`, async ({
    page,
  }) => {
    test.slow();
    await page.setViewportSize({ width: size.width, height: size.height });
    // Without the page (as in dev and the single file): the app builds the scene itself. The
    // two pages load side by side, so each scene waits for them to settle once.
    const bare = await page.context().newPage();
    await bare.setViewportSize({ width: size.width, height: size.height });
    await bare.addInitScript(() =>
      Object.defineProperty(window, '__curvesLabPrerendered', { set() {}, get: () => undefined }),
    );
    for (const { id } of SCENE_CATALOG) {
      await Promise.all([openApp(page, `scene=${id}`), openApp(bare, `scene=${id}`)]);
      // The matrices' columns fit their numbers SETTLE_MS (200 ms) after the last change; a
      // figure's words follow DESCRIBE_PAUSE_MS (500 ms) after its view settled.
      await page.waitForTimeout(800);
      const [adopted, built] = await Promise.all([canonicalApp(page), canonicalApp(bare)]);
      expect(adopted.length, id).toBeGreaterThan(1000);
      expect(firstDifference(adopted, built), id).toBeUndefined();
    }
    await bare.close();
  });
}
