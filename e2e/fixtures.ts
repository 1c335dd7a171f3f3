/**
 * Shared e2e fixtures: every test fails on a console error or an uncaught
 * exception, and can read a live matrix's numbers from its KaTeX MathML copy.
 */
import { test as base, expect as baseExpect, type Page } from '@playwright/test';
import { APP_CONTEXT } from './contextOptions';

export const test = base.extend<{ consoleErrors: string[] }>({
  consoleErrors: [
    async ({ page }, use) => {
      const errors: string[] = [];
      const onConsole = (m: { type(): string; text(): string }): void => {
        if (m.type() === 'error') errors.push(m.text());
      };
      const onPageError = (e: Error): void => {
        errors.push(`uncaught: ${e.message}`);
      };
      page.on('console', onConsole);
      page.on('pageerror', onPageError);
      await use(errors);
      // The page may be shared with the next test (sharedPageTest): leave no listener behind.
      page.off('console', onConsole);
      page.off('pageerror', onPageError);
      baseExpect(errors, 'console errors').toEqual([]);
    },
    { auto: true },
  ],
});

/**
 * The same, on one page per worker instead of a fresh context and page per test: for specs
 * whose tests only open app URLs and act on what they show (no test.use, init scripts,
 * routes, media emulation or viewport changes). The next test's first goto then loads the
 * app from the cache instead of cold — about half a second less per test on a 2-core machine.
 * Each test leaves the page blank, its storage cleared, no key or button held and the
 * pointer in the corner.
 */
export const sharedPageTest = test.extend<object, { sharedPage: Page }>({
  sharedPage: [
    async ({ browser }, use) => {
      const context = await browser.newContext(APP_CONTEXT);
      await use(await context.newPage());
      await context.close();
    },
    { scope: 'worker' },
  ],
  page: async ({ sharedPage }, use) => {
    // (A failing test's screenshot comes from the config's screenshot: 'only-on-failure',
    // which covers every open page, this one too.)
    await use(sharedPage);
    if (sharedPage.url().startsWith('http')) {
      await sharedPage.evaluate(() => {
        localStorage.clear();
        sessionStorage.clear();
      });
    }
    await sharedPage.mouse.up();
    // The pointer leaves the figures, so no handle of the next test starts out hovered.
    await sharedPage.mouse.move(0, 0);
    for (const key of ['Shift', 'Alt', 'Control', 'Meta']) await sharedPage.keyboard.up(key);
    await sharedPage.goto('about:blank');
  },
});
/**
 * Playwright's expect, whose `expect.poll` looks every 50 ms unless told otherwise. Its own
 * schedule waits 100, 250, 500 then 1,000 ms between looks: a URL written a few hundred ms
 * after a key (throttled, then at idle) was seen up to a second late, test after test
 * (t-keys.spec: 41 → 30 s).
 */
const pollOften: typeof baseExpect.poll = (fn, options) =>
  baseExpect.poll(fn, {
    intervals: [50],
    ...(typeof options === 'string' ? { message: options } : options),
  });
export const expect = new Proxy(baseExpect, {
  get: (target, key, receiver) => (key === 'poll' ? pollOften : Reflect.get(target, key, receiver)),
});

/** Opens a URL of the app and waits for the first complete render (fonts included). */
/** Storage that throws on every touch, as in a sandboxed frame or with cookies blocked. */
export async function storageThrows(
  page: Page,
  which: 'localStorage' | 'sessionStorage',
): Promise<void> {
  await page.addInitScript((name) => {
    Object.defineProperty(window, name, {
      configurable: true,
      get() {
        throw new DOMException('The operation is insecure.', 'SecurityError');
      },
    });
  }, which);
}

export async function openApp(page: Page, query = ''): Promise<void> {
  await page.goto(query ? `./?${query}` : './');
  await page.waitForSelector('html[data-ready="true"]');
}

/**
 * Waits until the frame after the last input has been drawn: the app batches every change
 * into one requestAnimationFrame, so after two frames nothing from earlier input is pending.
 */
export async function settled(page: Page): Promise<void> {
  await page.evaluate(
    () => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))),
  );
}

/** The cells of `[data-matrix=name]`, read from the TeX source KaTeX keeps in its MathML. */
export async function readMatrix(page: Page, name: string, within = 'body'): Promise<string[][]> {
  const tex = await page
    .locator(`${within} [data-matrix="${name}"] annotation[encoding="application/x-tex"]`)
    .first()
    .textContent();
  if (tex === null) throw new Error(`no TeX in [data-matrix="${name}"]`);
  return parseBmatrix(tex);
}

/** Splits `\begin{bmatrix} a & b \\ c & d \end{bmatrix}` into cells, dropping colour wrappers. */
export function parseBmatrix(tex: string): string[][] {
  const body = /\\begin\{bmatrix\}([\s\S]*?)\\end\{bmatrix\}/.exec(tex)?.[1];
  if (body === undefined) throw new Error(`not a bmatrix: ${tex}`);
  return body.split('\\\\').map((row) =>
    row.split('&').map((cell) =>
      cell
        .replace(/\\textcolor\{[^}]*\}\{([\s\S]*)\}/, '$1')
        .replace(/\s+/g, '')
        .trim(),
    ),
  );
}

/** A cell's TeX as a number: `\frac{3}{2}` → 1.5, `-2` → -2. */
export function texNumber(cell: string): number {
  const frac = /^(-?)\\t?frac\{(\d+)\}\{(\d+)\}$/.exec(cell);
  if (frac) return (frac[1] ? -1 : 1) * (Number(frac[2]) / Number(frac[3]));
  return Number(cell);
}

/** A matrix's cells as numbers. */
export async function readNumbers(page: Page, name: string, within = 'body'): Promise<number[][]> {
  return (await readMatrix(page, name, within)).map((row) => row.map(texNumber));
}
