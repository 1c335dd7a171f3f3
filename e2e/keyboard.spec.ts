/**
 * Keyboard only — not one mouse call: each scene's main task done with Tab, the
 * arrow keys, Home/End, Enter and Space, with a visible focus ring on every
 * control reached, and the numbers checked after every key.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, readMatrix, readNumbers, sharedPageTest as test } from './fixtures';
import { SCENE_ORDER } from './sceneOrder';

const BEZIER_ARCH = 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25';
const M_H = [
  [2, -2, 1, 1],
  [-3, 3, -2, -1],
  [0, 0, 1, 0],
  [1, 0, 0, 0],
];

/**
 * Presses Tab (or Shift+Tab) until the focused element matches `selector`, as a
 * keyboard user would; fails if it is never reached. Then checks the focus ring.
 */
async function tabTo(page: Page, selector: string, backwards = false, max = 80): Promise<void> {
  for (let i = 0; i < max; i++) {
    if (await page.evaluate((s) => document.activeElement?.matches(s) ?? false, selector)) {
      await expectFocusRing(page, selector);
      return;
    }
    await page.keyboard.press(backwards ? 'Shift+Tab' : 'Tab');
  }
  throw new Error(`${selector} is not reached by ${max} presses of Tab`);
}

/** The focused control (or, for a styled radio, the chip drawn after it) shows a 2 px+ outline. */
async function expectFocusRing(page: Page, what: string): Promise<void> {
  const ring = await page.evaluate(() => {
    const el = document.activeElement as HTMLElement | null;
    if (!el) return 'nothing focused';
    const drawn = [el, el.nextElementSibling].filter((e): e is Element => e !== null);
    for (const e of drawn) {
      const cs = getComputedStyle(e);
      if (cs.outlineStyle !== 'none' && parseFloat(cs.outlineWidth) >= 2) return 'ok';
    }
    return `no outline on ${el.outerHTML.slice(0, 80)}`;
  });
  expect(ring, `focus ring on ${what}`).toBe('ok');
}

const focusedHandle = (page: Page): Promise<string | undefined> =>
  page.evaluate(() => (document.activeElement as HTMLElement | null)?.dataset.handle);

/** C = M·G, computed here from the M and G the page shows. */
async function expectCIsMG(page: Page): Promise<void> {
  const m = await readNumbers(page, 'M');
  const g = await readNumbers(page, 'G');
  const c = await readNumbers(page, 'C');
  m.forEach((row, i) =>
    [0, 1].forEach((k) => {
      const want = row.reduce((sum, mij, j) => sum + mij * g[j]![k]!, 0);
      expect(Math.abs(c[i]![k]! - want), `C[${i}][${k}]`).toBeLessThan(2e-3);
    }),
  );
}

test('lab: every control point moves by its step (Shift ×10, Alt ×0.1); G, C and the table follow', async ({
  page,
}) => {
  await openApp(page, BEZIER_ARCH);
  await tabTo(page, '[data-handle="P1"]');
  const start = await readNumbers(page, 'G');
  // One step right, measured once: every other key is checked against it.
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await readNumbers(page, 'G'))[0]![0]).not.toBe(start[0]![0]);
  const step = (await readNumbers(page, 'G'))[0]![0]! - start[0]![0]!;
  expect(step).toBeGreaterThan(0);
  await page.keyboard.press('ArrowLeft');
  await expect.poll(async () => (await readNumbers(page, 'G'))[0]).toEqual(start[0]);

  const near = (got: number[], want: number[]): boolean =>
    got.every((v, k) => Math.abs(v - want[k]!) < 1.5e-3);
  for (let row = 0; row < 4; row++) {
    const name = `P${row + 1}`;
    expect(await focusedHandle(page)).toBe(name);
    await expectFocusRing(page, name);
    const [x, y] = start[row]!;
    const moves: [string, number, number][] = [
      ['ArrowRight', step, 0],
      ['ArrowUp', step, step],
      ['Shift+ArrowRight', 11 * step, step],
      ['Alt+ArrowDown', 11 * step, 0.9 * step],
      ['Shift+ArrowLeft', step, 0.9 * step],
    ];
    for (const [key, dx, dy] of moves) {
      await page.keyboard.press(key);
      await expect
        .poll(async () => near((await readNumbers(page, 'G'))[row]!, [x! + dx, y! + dy]), {
          message: `${name} after ${key}`,
        })
        .toBe(true);
    }
    const g = await readNumbers(page, 'G');
    // Only this row moved; the table shows the new numbers; C = M·G.
    g.forEach((r, i) => {
      if (i > row) expect(r).toEqual(start[i]);
    });
    await expect(page.getByLabel(`${name} x`, { exact: true })).toHaveValue(String(g[row]![0]));
    await expect(page.getByLabel(`${name} y`, { exact: true })).toHaveValue(String(g[row]![1]));
    await expectCIsMG(page);
    await page.keyboard.press('Tab');
  }
});

test('lab: scrub t with Home/End/arrows, then switch basis from the keyboard', async ({ page }) => {
  await openApp(page, BEZIER_ARCH);
  await tabTo(page, 'input.t-slider');
  await page.keyboard.press('End');
  await expect.poll(() => readNumbers(page, 'T')).toEqual([[1, 1, 1, 1]]);
  await expect.poll(() => readNumbers(page, 'Q')).toEqual([[5, 0]]);
  await page.keyboard.press('Home');
  await expect.poll(() => readNumbers(page, 'T')).toEqual([[0, 0, 0, 1]]);
  await expect.poll(() => readNumbers(page, 'Q')).toEqual([[0, 0]]);
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
  await expect(page.locator('.t-value').first()).toHaveText('0.05');
  await expect.poll(async () => (await readNumbers(page, 'T'))[0]![2]).toBe(0.05);

  // Back to the basis menu; the arrow keys change a closed select at once.
  await tabTo(page, '#lab-basis', true);
  const q = await readNumbers(page, 'Q');
  await page.keyboard.press('ArrowUp');
  await expect(page.locator('#lab-basis')).toHaveValue('hermite');
  await expect.poll(() => readNumbers(page, 'M')).toEqual(M_H);
  // The shape stays: Q(t) is where it was, and G is now P1, P4, R1, R4.
  expect(await readNumbers(page, 'Q')).toEqual(q);
  expect((await readNumbers(page, 'G'))[1]).toEqual([5, 0]);
  await expectCIsMG(page);
});

test('constraints: choose rows by keyboard, a singular set, then the Hermite preset gives M_h', async ({
  page,
}) => {
  await openApp(page, 'scene=constraints');
  await tabTo(page, '#cs-slot-4');
  await page.keyboard.press('ArrowUp');
  await expect(page.getByLabel('Constraint 4', { exact: true })).toHaveValue('d2/3');
  await expect(page.locator('[data-matrix="M"]')).toHaveCount(0);
  await expect(page.locator('.cs-singular')).toContainText('Constraint 4');
  // The interpolating set, by its preset button (Enter), then the Hermite one (Space).
  await tabTo(page, '.cs-preset[data-preset="interpolating"]', true);
  await page.keyboard.press('Enter');
  await expect(page.getByLabel('Constraint 2', { exact: true })).not.toHaveValue('v1');
  await expect.poll(async () => (await readNumbers(page, 'M'))[3]).toEqual([1, 0, 0, 0]);
  await tabTo(page, '.cs-preset[data-preset="hermite"]', true);
  await page.keyboard.press('Space');
  await expect(page.locator('.cs-preset[data-preset="hermite"]')).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expect.poll(() => readNumbers(page, 'M')).toEqual(M_H);
});

test('continuity: the level by arrow keys, then a control point; the badges follow', async ({
  page,
}) => {
  await openApp(page, 'scene=continuity');
  await tabTo(page, 'input[type="radio"]:checked');
  const level = (name: string) => page.getByRole('radio', { name, exact: true });
  const checked = async (): Promise<string> =>
    page.evaluate(
      () =>
        (document.querySelector('input[type="radio"]:checked') as HTMLInputElement | null)?.value ??
        '',
    );
  const startLevel = await checked();
  await page.keyboard.press('ArrowRight');
  await expect.poll(checked).not.toBe(startLevel);
  // Walk to C2, then C1, checking the badge of each held level.
  for (const name of ['C2', 'C1']) {
    for (let i = 0; i < 4 && !(await level(name).isChecked()); i++)
      await page.keyboard.press(name === 'C2' ? 'ArrowRight' : 'ArrowLeft');
    await expect(level(name)).toBeChecked();
    await expect(page.locator(`.continuity-badges .badge[data-level="${name}"]`)).toContainText(
      '✓',
    );
    await expect.poll(() => new URL(page.url()).searchParams.get('level')).toBe(name);
  }
  await tabTo(page, '[data-handle="P3"]');
  const name = await page.locator('[data-handle="P3"]').getAttribute('aria-label');
  await page.keyboard.press('ArrowUp');
  await expect(page.locator('[data-handle="P3"]')).not.toHaveAttribute('aria-label', name ?? '');
  // C1 is held as P3 moves: the badge still says so.
  await expect(page.locator('.continuity-badges .badge[data-level="C1"]')).toContainText('holds');
});

test('bernstein: the degree by arrow keys; spline: a duck moved by keys', async ({ page }) => {
  await openApp(page, 'scene=bernstein&n=4&t=0.5');
  await tabTo(page, '#bern-degree');
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('.degree-value')).toHaveText('n = 5');
  await expect(page.locator('[data-value]')).toHaveCount(6);
  await page.keyboard.press('Home');
  await expect(page.locator('.degree-value')).toHaveText('n = 1');
  await expect(page.locator('[data-value]')).toHaveText(['0.5', '0.5']);

  await openApp(page, 'scene=spline&p=0,0;2,2;4,0;6,1;8,0');
  await tabTo(page, '[data-handle="D2"]');
  // The focused duck becomes the readout's duck.
  await expect(page.getByLabel('Duck for the readout')).toHaveValue('1');
  const ducks = (): number[][] =>
    (new URL(page.url()).searchParams.get('p') ?? '')
      .split(';')
      .map((d) => d.split(',').map(Number));
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('ArrowUp');
  await expect.poll(() => ducks()[1]?.[1] ?? 0, { timeout: 3000 }).toBeGreaterThan(2);
  expect(ducks()[1]![0]).toBe(2);
  expect(ducks()[1]![1]).toBeLessThanOrEqual(3);
  expect(ducks()[0]).toEqual([0, 0]);
  expect(ducks()[2]).toEqual([4, 0]);
});

test('hermite, blending, bezier, cubic, representations: Tab reaches a point and the arrows move it', async ({
  page,
}) => {
  test.setTimeout(120_000);
  for (const scene of ['hermite', 'blending', 'bezier', 'cubic', 'representations']) {
    await openApp(page, `scene=${scene}`);
    await tabTo(page, '.handle');
    const label = await page.evaluate(() => (document.activeElement as HTMLElement).dataset.handle);
    const handle = page.locator(`[data-handle="${label}"]`).first();
    const name = (await handle.getAttribute('aria-label')) ?? '';
    // Its name states where it is ("P1 at (0, 0)", "Vertical line x = 1").
    expect(name, scene).toMatch(/\d/);
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowUp');
    await expect(handle, scene).not.toHaveAttribute('aria-label', name);
    // Still in the scene: the arrows belonged to the point, not to the lecture.
    await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', scene);
  }
  // The lab's matrices show the effect of a key in hermite as well.
  await openApp(page, 'scene=hermite');
  const g = await readMatrix(page, 'G');
  await tabTo(page, '[data-handle="R1"]');
  await page.keyboard.press('ArrowDown');
  await expect.poll(() => readMatrix(page, 'G')).not.toEqual(g);
  await expectCIsMG(page);
});

test('summary: reveal an answer with Enter; lecture navigation by arrows, clicker and contents', async ({
  page,
}) => {
  await openApp(page, 'scene=summary');
  await tabTo(page, 'details.question summary');
  const details = page.locator('details.question').first();
  await expect(details).not.toHaveAttribute('open', '');
  await page.keyboard.press('Enter');
  await expect(details).toHaveAttribute('open', '');
  await expect(details.locator('.answer')).toBeVisible();
  await page.keyboard.press('Space');
  await expect(details).not.toHaveAttribute('open', '');

  // The contents: Tab to a card, Enter opens its scene.
  await openApp(page);
  await tabTo(page, 'a.card[data-scene="spline"]');
  await page.keyboard.press('Enter');
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'spline');
  // From here on, keys on the page itself (focus left the removed card).
  const at = (id: string) => expect(page.locator('.scene-host')).toHaveAttribute('data-scene', id);
  await page.keyboard.press('ArrowRight');
  await at('representations');
  await page.keyboard.press('PageDown');
  await at(SCENE_ORDER[2]);
  await page.keyboard.press('PageUp');
  await at('representations');
  await page.keyboard.press('ArrowLeft');
  await at('spline');
  await page.keyboard.press('ArrowLeft');
  await at('contents');
  // The scene menu in the header, by keyboard.
  await tabTo(page, '.scene-select', true);
  await page.keyboard.press('ArrowDown');
  await at('spline');
});
