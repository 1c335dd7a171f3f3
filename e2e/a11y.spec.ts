/**
 * WCAG 2.1 A and AA, checked by axe-core: every scene, the table of contents
 * and the keyboard help, in the normal, projector and dark settings, and the
 * embed (iframe page and `<curves-figure>`). One page per setting walks the
 * scenes through the app's own navigation, so the whole check stays short.
 */
import type AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { expect, openApp, readMatrix, readNumbers, test } from './fixtures';

type AxeResults = Awaited<ReturnType<AxeBuilder['analyze']>>;

const TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];

/**
 * The axe engine that @axe-core/playwright drives, injected once per document.
 * (AxeBuilder.analyze injects its 500 kB script again on every call — seconds on
 * a busy CI machine — and opens a blank page to merge results; walking the
 * scenes in one document needs neither.)
 */
const AXE_SOURCE = readFileSync(
  createRequire(createRequire(import.meta.url).resolve('@axe-core/playwright')).resolve(
    'axe-core/axe.min.js',
  ),
  'utf8',
);

/** One line per failing element: rule, impact, what it wants, where, and axe's summary. */
function describe(where: string, results: AxeResults): string[] {
  return results.violations.flatMap((v) =>
    v.nodes.map(
      (n) =>
        `[${where}] ${v.id} (${v.impact ?? '?'}): ${v.help}\n    at ${n.target.join(' ')}\n    ${(
          n.failureSummary ?? ''
        ).replace(/\n/g, '\n    ')}`,
    ),
  );
}

/**
 * Runs axe on the whole document, or only on the element `include` selects (open
 * shadow roots included either way), and collects what fails.
 */
async function check(page: Page, where: string, found: string[], include?: string): Promise<void> {
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(AXE_SOURCE);
  const results = await page.evaluate(
    ([tags, selector]) =>
      (window as unknown as { axe: { run(c: object, o: object): Promise<AxeResults> } }).axe.run(
        selector === undefined ? document : { include: [selector] },
        {
          runOnly: { type: 'tag', values: tags },
          resultTypes: ['violations'],
        },
      ),
    [TAGS, include] as const,
  );
  found.push(...describe(where, results));
}

/** Two frames after the scene is mounted, its canvases drawn and its fonts in. */
async function settled(page: Page): Promise<void> {
  await page.evaluate(
    () =>
      new Promise<void>((resolve) => {
        void document.fonts.ready.then(() =>
          requestAnimationFrame(() => requestAnimationFrame(() => resolve())),
        );
      }),
  );
}

/** The app's readiness signal (src/ui/kit/readiness.ts): scene `id` mounted, drawn, fonts in. */
async function sceneReady(page: Page, id: string): Promise<void> {
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', id);
  await page.waitForSelector('html[data-ready="true"]', { timeout: 20_000 });
  await settled(page);
}

/** The scene ids, in order, as the app’s scene menu lists them (src/ui/scenes/catalog.ts). */
async function sceneIds(page: Page): Promise<string[]> {
  const ids = await page
    .locator('.scene-select option')
    .evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value).filter(Boolean));
  expect(ids.length).toBeGreaterThanOrEqual(11);
  return ids;
}

/** Contents, help dialog, then every scene, reached through the scene menu. */
async function walkApp(page: Page, mode: string): Promise<string[]> {
  const found: string[] = [];
  await openApp(page);
  await settled(page);
  await check(page, `${mode} contents`, found);
  await page.locator('body').press('?');
  await expect(page.locator('dialog.help-dialog')).toHaveAttribute('open', '');
  await check(page, `${mode} help`, found);
  await page.keyboard.press('Escape');
  await expect(page.locator('dialog.help-dialog')).not.toHaveAttribute('open', '');
  for (const id of await sceneIds(page)) {
    await page.locator('.scene-select').selectOption(id);
    await sceneReady(page, id);
    await check(page, `${mode} ${id}`, found);
  }
  return found;
}

test.describe('axe: WCAG 2.1 A/AA, zero violations', () => {
  test.describe.configure({ timeout: 600_000 });

  test('every scene, the contents and the help, in the normal setting', async ({ page }) => {
    const found = await walkApp(page, 'normal');
    expect(found, found.join('\n')).toEqual([]);
  });

  test('every scene in the projector setting', async ({ page }) => {
    await page.addInitScript(() =>
      localStorage.setItem('curves-lab:settings', JSON.stringify({ projector: true })),
    );
    const found = await walkApp(page, 'projector');
    await expect(page.locator('html')).toHaveClass(/projector/);
    expect(found, found.join('\n')).toEqual([]);
  });

  test('every scene in the dark colour scheme', async ({ page }) => {
    await page.emulateMedia({ colorScheme: 'dark' });
    const found = await walkApp(page, 'dark');
    await expect(page.locator('html')).toHaveClass(/dark/);
    expect(found, found.join('\n')).toEqual([]);
  });

  test('the embed: embed.html for a scene, and <curves-figure> showing every scene', async ({
    page,
  }) => {
    await openApp(page);
    const ids = await sceneIds(page);
    const found: string[] = [];
    // The iframe page: one figure without the app's chrome.
    await page.goto('./embed.html?scene=hermite');
    await page.waitForSelector('html[data-ready="true"]');
    await settled(page);
    await check(page, 'embed.html hermite', found);
    // The docs page holds live <curves-figure>s; one more walks every scene, plain and projected.
    await page.goto('./embed.html');
    await page.evaluate(() => {
      const el = document.createElement('curves-figure');
      el.id = 'a11y-figure';
      document.body.append(el);
    });
    const figureReady = (): Promise<void> =>
      page.evaluate(() =>
        Promise.all(
          [...document.querySelectorAll('curves-figure')].map(
            (el) => (el as unknown as { ready: Promise<void> }).ready,
          ),
        ).then(() => undefined),
      );
    await figureReady();
    await settled(page);
    await check(page, 'embed docs', found);
    await page.emulateMedia({ colorScheme: 'dark' });
    await settled(page);
    await check(page, 'embed docs, dark', found);
    await page.emulateMedia({ colorScheme: 'light' });
    // The docs page is checked. Its own figures go, so that axe, which walks the whole
    // document's tree on every run, walks one figure and not four.
    await page.evaluate(() =>
      document.querySelectorAll('curves-figure:not(#a11y-figure)').forEach((el) => el.remove()),
    );
    for (const projector of [false, true]) {
      for (const id of ids) {
        await page.evaluate(
          ([scene, on]) => {
            const el = document.getElementById('a11y-figure')!;
            el.setAttribute('scene', scene);
            el.toggleAttribute('projector', on);
          },
          [id, projector] as const,
        );
        await figureReady();
        await settled(page);
        // The rest of the docs page was checked above; axe looks at this figure alone.
        await check(
          page,
          `<curves-figure${projector ? ' projector' : ''}> ${id}`,
          found,
          '#a11y-figure',
        );
      }
    }
    expect(found, found.join('\n')).toEqual([]);
  });
});

test.describe('axe: the export menus, open', () => {
  test('the TeX choice on a desktop, and the disabled actions of the summary', async ({ page }) => {
    const found: string[] = [];
    await openApp(page, 'scene=hermite');
    await page.locator('.tex-toggle').click();
    await expect(page.locator('[data-export="tex-plain"]')).toBeVisible();
    await check(page, 'hermite, TeX choice open', found);
    await openApp(page, 'scene=summary');
    await expect(page.locator('[data-export="png"]')).toHaveAttribute('aria-disabled', 'true');
    await check(page, 'summary, actions disabled', found);
    expect(found, found.join('\n')).toEqual([]);
  });

  test.describe('on a phone', () => {
    test.use({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true });
    test('the Export menu open, light and dark', async ({ page }) => {
      const found: string[] = [];
      await openApp(page, 'scene=bezier');
      await page.locator('.export-toggle').tap();
      await expect(page.locator('[data-export="tex-plain"]')).toBeVisible();
      await check(page, 'phone, bezier, menu open', found);
      await page.emulateMedia({ colorScheme: 'dark' });
      await settled(page);
      await check(page, 'phone, bezier, menu open, dark', found);
      expect(found, found.join('\n')).toEqual([]);
    });
  });
});

test.describe('axe: the practice scene as it is worked', () => {
  test.describe.configure({ timeout: 300_000 });
  /** Marks of every kind, a message, a gated part open, the solution open; then matching. */
  async function worked(page: Page, where: string, found: string[]): Promise<void> {
    // The tab keeps typed answers and the open solution: each pass starts afresh.
    if (page.url().startsWith('http')) await page.evaluate(() => sessionStorage.clear());
    await openApp(page, 'scene=practice&kind=basis-matrix&seed=7');
    const cell = (name: string) => page.getByRole('textbox', { name, exact: true });
    await cell('A row 1 column 1').fill('27/64');
    await cell('A row 1 column 2').fill('1');
    await cell('A row 1 column 3').fill('3//4');
    await page.getByRole('radio', { name: /^Yes/ }).check();
    await page.getByRole('button', { name: 'Check', exact: true }).click();
    await expect(page.locator('[data-part="M"]')).toBeVisible();
    await page.getByRole('button', { name: 'Show the worked solution', exact: true }).click();
    await expect(page.locator('.practice-live')).toBeVisible();
    await settled(page);
    await check(page, `${where} practice, checked, solution open`, found);
    await page.getByRole('button', { name: 'Forget my progress', exact: true }).click();
    await check(page, `${where} practice, forget asked`, found);
    await openApp(page, 'scene=practice&kind=matching&seed=1');
    await page.getByRole('button', { name: 'Check', exact: true }).click();
    await settled(page);
    await check(page, `${where} practice, matching`, found);
  }

  test('light, dark and projected', async ({ page }) => {
    const found: string[] = [];
    await worked(page, 'light', found);
    await page.emulateMedia({ colorScheme: 'dark' });
    await worked(page, 'dark', found);
    await page.evaluate(() =>
      localStorage.setItem('curves-lab:settings', JSON.stringify({ projector: true })),
    );
    await worked(page, 'dark projector', found);
    expect(found, found.join('\n')).toEqual([]);
  });
});

test.describe('screen readers', () => {
  const LAB = 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25';
  const description = (page: Page) => page.locator('.curve-view .plane-description');

  /** What the figure should say, from the G and Q the page typesets. */
  async function expectedText(page: Page): Promise<string> {
    const g = await readMatrix(page, 'G');
    const q = (await readMatrix(page, 'Q'))[0]!;
    const rows = g.map((r, i) => `P${i + 1} = (${r[0]}, ${r[1]})`).join(', ');
    return `Bezier curve with ${rows}. Q(0.25) = (${q[0]}, ${q[1]}).`;
  }

  test('the curve figure states its geometry and Q(t), and KaTeX keeps its MathML', async ({
    page,
  }) => {
    await openApp(page, LAB);
    // A polite live region: role=status is aria-live=polite, aria-atomic=true.
    await expect(description(page)).toHaveAttribute('role', 'status');
    const text = await expectedText(page);
    expect(text).toContain('P2 = (1, 3)');
    await expect(description(page)).toHaveText(text);
    // It is the figure's accessible description, not a stray paragraph.
    await expect(page.locator('.curve-view .plane[role="group"]')).toHaveAccessibleDescription(
      text,
    );
    // Every typeset formula carries MathML with its TeX (KaTeX output htmlAndMathml).
    const katex = await page.locator('.katex').count();
    expect(katex).toBeGreaterThan(5);
    await expect(page.locator('.katex > .katex-mathml > math')).toHaveCount(katex);
  });

  test('the other figures state their geometry and their point too', async ({ page }) => {
    const described = (selector: string) => page.locator(`${selector} .plane-description`);

    // Representations at c = 1, u = 1, P = (1.5, 1): numbers worked out by hand.
    await openApp(page, 'scene=representations&c=1&u=1&probe=1.5,1');
    await expect(described('[data-view="explicit"]')).toContainText(
      'x = 1 meets the circle at 2 points: y = 1.732 and y = -1.732.',
    );
    // f(1.5, 1) = 2.25 + 1 − 4 = −0.75.
    await expect(described('[data-view="implicit"]')).toContainText(
      'The probe P at (1.5, 1): f = -0.75, inside the circle.',
    );
    // (2 cos 1, 2 sin 1) = (1.081, 1.683).
    await expect(described('[data-view="parametric"]')).toContainText(
      'At u = 1 the point is (1.081, 1.683).',
    );

    // Constraints, the Hermite set: Q(½) = (P1 + P4)/2 + (R1 − R4)/8 = (4.5, 2.5).
    await openApp(page, 'scene=constraints');
    await expect(described('.cs-curve')).toHaveText(
      "The curve of your basis with G1 = Q(0) = (2, 4), G2 = Q(1) = (7, 1), G3 = Q'(0) = (6, 0), G4 = Q'(1) = (6, 0). Q(0) = (2, 4), Q(1/2) = (4.5, 2.5), Q(1) = (7, 1).",
    );

    // Continuity: the default chain at t = 0.5, where the view's readout says Q = (2.5, 2.875).
    await openApp(page, 'scene=continuity');
    const chain = described('.continuity-figure');
    await expect(chain).toContainText('2 Bezier segments, joined with C0 held.');
    await expect(chain).toContainText(
      'segment 1: P1 = (0, 0), P2 = (1, 3), P3 = (4, 4), P4 = (5, 2)',
    );
    await expect(chain).toContainText('Joint 1: C0 holds; G1, C1, G2, C2 fail.');
    await expect(chain).toContainText('Q(0.5) = (2.5, 2.875), on segment 1 at its own t = 0.5.');

    // Spline: the ducks, and at the chosen duck the numbers of the readout's table.
    await openApp(page, 'scene=spline');
    const spline = described('.spline-figure');
    await expect(spline).toContainText(
      'Natural cubic spline through 6 ducks: D1 at (0, 1.2), D2 at (2, 2.6), D3 at (4, 2.8)',
    );
    const cell = (order: number) => page.locator(`[data-readout="d${order}-left"]`).textContent();
    await expect(spline).toContainText(
      `At duck D3, the same on both sides: Q = ${await cell(0)}, Q′ = ${await cell(1)}, Q″ = ${await cell(2)}.`,
    );
  });

  test('the movement path states its joints in three coordinates and the view; axe passes with four views and the frame', async ({
    page,
  }) => {
    await openApp(page, 'scene=paths&views=1&frame=1&path=0,0,1,1,1,0;4,0,2,0,2,1;2,4,3,-2,0,0');
    const d = page.locator('.space-description');
    await expect(d).toHaveAttribute('role', 'status');
    await expect(d).toContainText(
      'Seen perspective, from the front left, 30° above the ground; beside it the top (x, y), front (x, z) and side (y, z) views.',
    );
    await expect(d).toContainText('with joints P1 = (0, 0, 1), P4 = (4, 0, 2), P7 = (2, 4, 3).');
    await expect(page.locator('.space-stage-main')).toHaveAccessibleDescription(/P4 = \(4, 0, 2\)/);
    await expect(page.locator('.space-stage-main [data-handle="P2"]')).toHaveAccessibleName(
      'P2, the handle after joint P1, at (1, 1, 1)',
    );
    await expect(page.locator('.space-stage-top [data-handle="P2"]')).toHaveAccessibleName(
      'P2, the handle after joint P1, at (1, 1, 1) in the top view',
    );
    const found: string[] = [];
    await settled(page);
    await check(page, 'paths with four views and the Frenet frame', found);
    expect(found, found.join('\n')).toEqual([]);
  });

  test('the lab in 3D states G in three coordinates and the view; its handles are named; axe passes', async ({
    page,
  }) => {
    await openApp(page, 'scene=lab&dim=3&basis=hermite&g=0,0,0;4,0,1;3,6,2;3,-6,0&t=0.5');
    const d = page.locator('.space-description');
    await expect(d).toContainText(
      'Hermite curve in space with P1 = (0, 0, 0), P4 = (4, 0, 1), R1 = (3, 6, 2), R4 = (3, -6, 0).',
    );
    await expect(d).toContainText('Seen perspective, from the front left, 30° above the ground');
    await expect(page.locator('.space-stage-main [data-handle="P4"]')).toHaveAccessibleName(
      'P4 at (4, 0, 1)',
    );
    await expect(page.getByRole('group', { name: 'Dimension' })).toBeVisible();
    await expect(page.getByLabel('R1 z', { exact: true })).toHaveValue('2');
    const found: string[] = [];
    await settled(page);
    await check(page, 'the lab in 3D', found);
    await page.getByLabel('Top, front, side').check();
    await settled(page);
    await check(page, 'the lab in 3D with four views', found);
    expect(found, found.join('\n')).toEqual([]);
  });

  test('a keyboard move is described after a pause, a drag on release, never on every move', async ({
    page,
  }) => {
    await openApp(page, LAB);
    await expect(description(page)).toContainText('P1 = (0, 0)');
    // Page-side clocks: when keys went down and when the description was written.
    await page.evaluate(() => {
      const w = window as unknown as { keys: number[]; writes: number[] };
      w.keys = [];
      w.writes = [];
      document.addEventListener('keydown', () => w.keys.push(performance.now()), true);
      new MutationObserver(() => w.writes.push(performance.now())).observe(
        document.querySelector('.curve-view .plane-description')!,
        { childList: true, characterData: true, subtree: true },
      );
    });
    await page.locator('[data-handle="P1"]').focus();
    for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await readNumbers(page, 'G'))[0]![0]).toBeGreaterThan(0);
    // The five presses may still be landing when G first moves (a frame each): compare the
    // words with the numbers of the same moment until both have settled.
    await expect
      .poll(async () => (await description(page).textContent()) === (await expectedText(page)))
      .toBe(true);
    const { keys, writes } = await page.evaluate(() => {
      const w = window as unknown as { keys: number[]; writes: number[] };
      return { keys: w.keys, writes: w.writes };
    });
    expect(writes.length).toBeGreaterThan(0);
    expect(writes.length).toBeLessThanOrEqual(keys.length);
    // Each write came after a quiet half second: none right after a key.
    for (const at of writes) {
      const lastKey = Math.max(...keys.filter((k) => k < at));
      expect(at - lastKey).toBeGreaterThanOrEqual(450);
    }

    // A drag: nothing is written while the point is in hand; the release writes the new numbers.
    const p2 = page.locator('[data-handle="P2"]');
    const box = (await p2.boundingBox())!;
    const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(x, y);
    await page.mouse.down();
    const before = await page.evaluate(
      () => (window as unknown as { writes: number[] }).writes.length,
    );
    for (let i = 1; i <= 30; i++) await page.mouse.move(x + i * 3, y - i * 2);
    await expect.poll(async () => (await readNumbers(page, 'G'))[1]).not.toEqual([1, 3]);
    const during = await page.evaluate(
      () => (window as unknown as { writes: number[] }).writes.length,
    );
    expect(during - before, 'writes during the drag').toBe(0);
    await page.mouse.up();
    await expect(description(page)).toHaveText(await expectedText(page));
    await expect(description(page)).not.toContainText('P2 = (1, 3)');
  });
});

test('prefers-reduced-motion: nothing moves by itself; t stays where the URL put it', async ({
  page,
}) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  // Every figure with a moving point (t or u) and a Play button.
  for (const scene of ['lab', 'hermite', 'cubic', 'continuity', 'representations']) {
    await openApp(page, `scene=${scene}&t=0.3`);
    const readT = () =>
      page.evaluate(() =>
        [...document.querySelectorAll<HTMLInputElement>('input[type="range"]')].map((r) => r.value),
      );
    const first = await readT();
    expect(first.length, scene).toBeGreaterThan(0);
    // Thirty frames (half a second) later, no slider has moved and nothing plays.
    await page.evaluate(
      () =>
        new Promise<void>((resolve) => {
          let n = 0;
          const tick = (): void => void (++n < 30 ? requestAnimationFrame(tick) : resolve());
          requestAnimationFrame(tick);
        }),
    );
    expect(await readT(), scene).toEqual(first);
    await expect(page.locator('button[aria-pressed="true"].play')).toHaveCount(0);
  }
});
