/**
 * URL fuzz in the browser: 500+ bad URLs (e2e/urlFuzzCases.ts, fixed seed) applied in one
 * page the way the app reads a URL again — history.replaceState, then popstate — plus a few
 * real navigations. For each: a polite message names and quotes every ignored part, the scene
 * shows exactly what the valid parts alone show, nothing throws or logs an error, and no
 * payload's markup or script ever runs.
 */
import type { Page } from '@playwright/test';
import fc from 'fast-check';
import { expect, openApp, test } from './fixtures';
import type { FuzzGroup, FuzzVariant } from './urlFuzzCases';
import { UNKNOWN_SCENES, queries, sampleGroups, sceneOf } from './urlFuzzCases';
import { quote } from '../src/ui/kit/urlState';

// URL_FUZZ_GROUPS: fewer groups while debugging; CI runs the full 50 (500 variants).
const GROUPS = Number(process.env.URL_FUZZ_GROUPS ?? 50);
// Ten variants share one mount of their valid parts: fewer mounts per case.
const VARIANTS = 10;
const SEED = 7;

/** What one URL shows: the scene, the notices, and a fingerprint of the scene's state. */
interface Shown {
  readonly scene: string;
  readonly notices: string[];
  readonly fingerprint: string;
  readonly nonFinite: string[];
}

declare global {
  interface Window {
    __pwned?: unknown;
    __injected?: string[];
    __show?: (query: string) => Promise<Shown>;
    __showAll?: (queries: readonly string[]) => Promise<Shown[]>;
  }
}

/** A trap for injected markup (even if removed at once) and the in-page URL applier. */
async function installHarness(page: Page): Promise<void> {
  await page.addInitScript(() => {
    window.__injected = [];
    const suspicious = (el: Element): boolean =>
      el.matches('img[src="x"], iframe, object, embed, [onerror], [onload], [onclick]') ||
      (el.tagName === 'SCRIPT' && !(el as HTMLScriptElement).src.startsWith(location.origin));
    new MutationObserver((records) => {
      for (const r of records) {
        r.addedNodes.forEach((n) => {
          if (!(n instanceof Element)) return;
          for (const el of [n, ...n.querySelectorAll('*')]) {
            if (suspicious(el)) window.__injected!.push(el.outerHTML.slice(0, 120));
          }
        });
      }
    }).observe(document, { childList: true, subtree: true });

    const ready = async (query: string): Promise<void> => {
      // The app marks html[data-ready] once the scene the URL names has mounted and drawn.
      const start = performance.now();
      while (document.documentElement.dataset.ready !== 'true') {
        if (performance.now() - start > 5000) throw new Error(`never ready: ?${query}`);
        await new Promise((r) => setTimeout(r, 4));
      }
    };
    window.__show = async (query: string) => {
      history.replaceState(null, '', `${location.pathname}?${query}`);
      window.dispatchEvent(new PopStateEvent('popstate'));
      await ready(query);
      const host = document.querySelector<HTMLElement>('.scene-host')!;
      const parts: string[] = [];
      host.querySelectorAll<HTMLInputElement>('input, select, textarea').forEach((el) => {
        parts.push(el.type === 'checkbox' ? String(el.checked) : el.value);
      });
      host.querySelectorAll('[data-matrix] annotation, output, .handle').forEach((el) => {
        parts.push(`${el.textContent}|${el.getAttribute('aria-label') ?? ''}`);
      });
      const text = host.textContent ?? '';
      return {
        scene: host.dataset.scene ?? '',
        notices: [...document.querySelectorAll('.notices .notice span')].map(
          (s) => s.textContent ?? '',
        ),
        fingerprint: parts.join('\n'),
        nonFinite: text.match(/NaN|Infinity|undefined/g) ?? [],
      };
    };
    // One round trip for a whole group: the cases still run one after another in the page.
    window.__showAll = async (queries) => {
      const shown: Shown[] = [];
      for (const query of queries) shown.push(await window.__show!(query));
      return shown;
    };
  });
}

/** The messages a variant must bring: each refused part named and quoted, each repeat said. */
function expectNotices(shown: Shown, query: string, v: FuzzVariant): void {
  const params = new URLSearchParams(query);
  expect(shown.notices, query).toHaveLength(v.refused.length + v.repeated.length);
  for (const key of v.refused) {
    const said = quote(params.get(key) ?? '');
    const named = shown.notices.filter(
      (n) =>
        n.includes(said) && (n.includes(`${key}=`) || n.toLowerCase().includes(key.toLowerCase())),
    );
    expect(named.length, `${key} in ${query}`).toBeGreaterThanOrEqual(1);
  }
  for (const key of v.repeated) {
    expect(
      shown.notices.some((n) => n.startsWith(`${quote(key, 12)} was given`)),
      `repeat of ${key}`,
    ).toBe(true);
  }
}

const groups: FuzzGroup[] = sampleGroups(GROUPS, SEED, VARIANTS);
const unknownScenes = fc.sample(UNKNOWN_SCENES, { numRuns: 40, seed: SEED });

/** The in-page cases in three parts, so they run side by side on CI's workers. */
const PARTS = 3;

test('at least 500 cases in all', () => {
  const cases = groups.reduce((n, g) => n + g.variants.length, 0) + unknownScenes.length;
  if (GROUPS === 50) expect(cases).toBeGreaterThanOrEqual(500);
});

for (let part = 0; part < PARTS; part++) {
  test(`bad URLs, one page, part ${part + 1} of ${PARTS}: each ignored part named, the rest kept, nothing injected`, async ({
    page,
  }) => {
    // About a minute on an idle 2-core machine; the margin is for a machine shared with others.
    test.setTimeout(600_000);
    await installHarness(page);
    await openApp(page);
    let cases = 0;
    for (const group of groups.filter((_, i) => i % PARTS === part)) {
      const none: FuzzVariant = { bad: [], refused: [], repeated: [] };
      const valid = queries(group, none).valid;
      const withBad = group.variants.map((v) => queries(group, v).withBad);
      const [alone, ...all] = await page.evaluate(
        (qs) => window.__showAll!(qs),
        [valid, ...withBad],
      );
      expect(alone!.scene, valid).toBe(sceneOf(group.scene));
      expect(alone!.notices, valid).toEqual([]);
      expect(alone!.nonFinite, valid).toEqual([]);
      for (const [k, v] of group.variants.entries()) {
        const query = withBad[k]!;
        const shown = all[k]!;
        cases++;
        expect(shown.scene, query).toBe(sceneOf(group.scene));
        expectNotices(shown, query, v);
        // The fallback touched the bad parts only: the scene shows what the valid parts show.
        expect(shown.fingerprint, query).toBe(alone!.fingerprint);
        expect(shown.nonFinite, query).toEqual([]);
      }
    }
    const unknown = unknownScenes
      .filter((_, i) => i % PARTS === part)
      .map((raw) => `scene=${raw}&t=0.5`);
    const unknownShown = await page.evaluate((qs) => window.__showAll!(qs), unknown);
    for (const [k, query] of unknown.entries()) {
      const shown = unknownShown[k]!;
      cases++;
      expect(shown.scene, query).toBe('contents');
      const said = quote(new URLSearchParams(query).get('scene') ?? '');
      expect(shown.notices, query).toEqual([
        `There is no scene ${said}; here are the contents instead.`,
      ]);
    }
    expect(await page.evaluate(() => window.__pwned)).toBeUndefined();
    expect(await page.evaluate(() => window.__injected)).toEqual([]);
    // The notices are a polite live region, and quote with text only.
    const notices = page.locator('.notices');
    await expect(notices).toHaveAttribute('role', 'status');
    await expect(notices).toHaveAttribute('aria-live', 'polite');
    console.log(`url-fuzz: ${cases} cases in one page (part ${part + 1})`);
  });
}

test('bad URLs opened for real: the same messages and state as in one page', async ({ page }) => {
  await installHarness(page);
  test.setTimeout(180_000);
  // One variant from every eighth group, first load of the page each time.
  const picked = groups.filter((_, i) => i % 8 === 0).slice(0, 6);
  for (const group of picked) {
    const v = group.variants[0]!;
    const { valid, withBad } = queries(group, v);
    await openApp(page, valid);
    const alone = await page.evaluate(() => window.__show!(location.search.slice(1)));
    await openApp(page, withBad);
    const notices = await page.locator('.notices .notice span').allTextContents();
    expectNotices({ ...alone, notices }, withBad, v);
    const shown = await page.evaluate(() => window.__show!(location.search.slice(1)));
    expect(shown.fingerprint, withBad).toBe(alone.fingerprint);
    expect(await page.evaluate(() => window.__pwned)).toBeUndefined();
    expect(await page.evaluate(() => window.__injected)).toEqual([]);
  }
});
