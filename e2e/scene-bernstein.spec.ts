/**
 * The Bernstein scene, end to end: the printed values at t are B_{i,n}(t), they sum to 1,
 * each maximum sits at t = i/n with its exact value, the chosen function's mirror pair
 * obeys B_i(t) = B_{n−i}(1 − t), and the degree and t move by keyboard, pointer and URL.
 */
import type { Locator, Page } from '@playwright/test';
import { expect, openApp, sharedPageTest as test } from './fixtures';

/** formatDecimal of the math core: at most 3 decimals, trailing zeros dropped, no "-0". */
function fmt(x: number): string {
  const s = x
    .toFixed(3)
    .replace(/(\.\d*?)0+$/, '$1')
    .replace(/\.$/, '');
  return s === '-0' ? '0' : s;
}

function binomial(n: number, k: number): number {
  let r = 1;
  for (let i = 1; i <= k; i++) r = (r * (n - k + i)) / i;
  return r;
}
const b = (n: number, i: number, t: number): number => binomial(n, i) * t ** i * (1 - t) ** (n - i);
const expected = (n: number, t: number): string[] =>
  Array.from({ length: n + 1 }, (_, i) => fmt(b(n, i, t)));

const values = (page: Page): Locator => page.locator('[data-value]');
const sum = (page: Page): Locator => page.locator('[data-sum]');
const degree = (page: Page): Locator => page.getByLabel('Degree n');
const param = (page: Page, name: string): string | null =>
  new URL(page.url()).searchParams.get(name);

/** A formula's TeX source (from KaTeX's MathML copy), colour wrappers removed. */
async function formula(page: Page, name: string): Promise<string> {
  const tex =
    (await page.locator(`[data-formula="${name}"] annotation`).first().textContent()) ?? '';
  return tex
    .replace(/\\textcolor\{[^}]*\}\{([^{}]*(?:\{[^{}]*\}[^{}]*)*)\}/g, '$1')
    .replace(/\s+/g, '');
}

test('at n = 4, t = 0.5 the values are 0.063, 0.25, 0.375, 0.25, 0.063 and sum to 1', async ({
  page,
}) => {
  await openApp(page, 'scene=bernstein&n=4&t=0.5');
  await expect(values(page)).toHaveText(['0.063', '0.25', '0.375', '0.25', '0.063']);
  await expect(sum(page)).toHaveText('1');
  await expect(page.locator('.degree-value')).toHaveText('n = 4');
  // Each maximum at t = i/n, with its exact value: B_1 peaks at 1/4 with 27/64.
  await expect(page.locator('[data-max-t]')).toHaveText(['0', '1/4', '1/2', '3/4', '1']);
  await expect(page.locator('[data-max-value="1"]')).toHaveText('27/64 ≈ 0.422');
  await expect(page.locator('[data-max-value="2"]')).toHaveText('3/8 ≈ 0.375');
  // The chosen function (B_1 by default) in KaTeX: factored, expanded, its peak.
  expect(await formula(page, 'selected')).toContain('=4t(1-t)^{3}');
  expect(await formula(page, 'expanded')).toContain('=-4t^{4}+12t^{3}-12t^{2}+4t');
  expect(await formula(page, 'maximum')).toContain(
    'B_{1,4}(\\tfrac{1}{4})=\\frac{27}{64}\\approx0.422',
  );
  // The plot drew its curves.
  const ink = await page.locator('.bern-stage canvas').evaluate((c) => {
    const canvas = c as HTMLCanvasElement;
    const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
    let coloured = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (
        Math.max(data[i]!, data[i + 1]!, data[i + 2]!) -
          Math.min(data[i]!, data[i + 1]!, data[i + 2]!) >
        60
      )
        coloured++;
    }
    return coloured;
  });
  expect(ink).toBeGreaterThan(3000);
});

test('the degree changes by keyboard and by the stepper; the values follow', async ({ page }) => {
  await openApp(page, 'scene=bernstein&n=4&t=0.5');
  await degree(page).focus();
  await degree(page).press('ArrowRight');
  await expect(page.locator('.degree-value')).toHaveText('n = 5');
  await expect(values(page)).toHaveText(expected(5, 0.5));
  await expect(sum(page)).toHaveText('1');
  await expect(page.locator('[data-max-t]')).toHaveText(['0', '1/5', '2/5', '3/5', '4/5', '1']);
  await expect.poll(() => param(page, 'n'), { timeout: 3000 }).toBe('5');

  await degree(page).press('ArrowLeft');
  await degree(page).press('ArrowLeft');
  await expect(page.locator('.degree-value')).toHaveText('n = 3');
  // n = 3: the lecture's Bezier blending functions.
  await expect(values(page)).toHaveText(['0.125', '0.375', '0.375', '0.125']);
  await expect(page.locator('.bern-lecture')).toContainText('a.k.a. Bernstein polynomials');
  await expect(page.locator('.bern-lecture')).toContainText('Bezier blending functions');
});

test('the degree runs from 1 to 16, by stepper buttons and Home/End', async ({ page }) => {
  await openApp(page, 'scene=bernstein&n=4&t=0.5');
  await degree(page).focus();
  await degree(page).press('End');
  await expect(page.locator('.degree-value')).toHaveText('n = 16');
  await expect(values(page)).toHaveCount(17);
  await expect(values(page)).toHaveText(expected(16, 0.5));
  await expect(sum(page)).toHaveText('1');
  await expect(page.getByRole('button', { name: 'Raise the degree' })).toBeDisabled();
  await page.getByRole('button', { name: 'Lower the degree' }).click();
  await expect(page.locator('.degree-value')).toHaveText('n = 15');
  await degree(page).press('Home');
  await expect(page.locator('.degree-value')).toHaveText('n = 1');
  await expect(values(page)).toHaveText(['0.5', '0.5']);
});

test('the t cursor moves by keyboard and by dragging, and prints the n + 1 values', async ({
  page,
}) => {
  await openApp(page, 'scene=bernstein&n=4&t=0.5');
  const cursor = page.getByRole('slider', { name: 't on the Bernstein plot' });
  await cursor.focus();
  await cursor.press('ArrowRight');
  await expect(page.locator('.t-value')).toHaveText('0.51');
  await expect(values(page)).toHaveText(expected(4, 0.51));
  await cursor.press('Shift+ArrowLeft');
  await expect(values(page)).toHaveText(expected(4, 0.41));
  await cursor.press('Home');
  await expect(values(page)).toHaveText(['1', '0', '0', '0', '0']);
  await expect.poll(() => param(page, 't'), { timeout: 3000 }).toBe('0');

  // Dragging across the plot: t follows the pointer and the values are B_{i,4}(t).
  const box = await page.locator('.bern-stage').boundingBox();
  if (!box) throw new Error('no plot');
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.6, box.y + box.height / 2, { steps: 6 });
  await page.mouse.move(box.x + box.width * 0.7, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  const t = Number(await page.locator('.t-value').textContent());
  expect(t).toBeGreaterThan(0.6);
  expect(t).toBeLessThan(0.8);
  await expect(values(page)).toHaveText(expected(4, t));
  await expect(sum(page)).toHaveText('1');
});

test('choosing B_i shows its mirror B_{n−i}: equal at t and 1 − t', async ({ page }) => {
  await openApp(page, 'scene=bernstein&n=4&t=0.3');
  await page.locator('[data-pick="1"]').click();
  await expect(page.locator('[data-pick="1"]')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('tr.paired')).toHaveCount(2);
  await expect(page.locator('tr.paired[data-i="1"]')).toHaveCount(1);
  await expect(page.locator('tr.paired[data-i="3"]')).toHaveCount(1);
  expect(await formula(page, 'symmetry')).toBe('B_{1,4}(t)=B_{3,4}(1-t)');
  // 4 · 0.3 · 0.7³ = 0.4116 on both sides.
  expect(await formula(page, 'symmetry-at-t')).toBe(
    `B_{1,4}(0.3)=${fmt(b(4, 1, 0.3))}=B_{3,4}(0.7)`,
  );
  expect(fmt(b(4, 3, 0.7))).toBe(fmt(b(4, 1, 0.3)));
  await expect.poll(() => param(page, 'i'), { timeout: 3000 }).toBe('1');

  // Hovering a row previews its pair; the middle function is its own mirror.
  await page.locator('tr[data-i="2"]').hover();
  await expect(page.locator('tr.paired')).toHaveCount(1);
  expect(await formula(page, 'symmetry')).toBe('B_{2,4}(t)=B_{2,4}(1-t)');
  await page.mouse.move(0, 0);
  await expect(page.locator('tr.paired')).toHaveCount(2);

  // The keyboard picks too: focusing a function's button chooses it.
  await page.locator('[data-pick="0"]').focus();
  await expect(page.locator('[data-pick="0"]')).toHaveAttribute('aria-pressed', 'true');
  expect(await formula(page, 'symmetry')).toBe('B_{0,4}(t)=B_{4,4}(1-t)');
});

test('the stacked view restores from the URL and still sums to 1', async ({ page }) => {
  await openApp(page, 'scene=bernstein&n=7&t=0.62&i=2&stack=1');
  await expect(page.getByLabel('Stacked areas: Σ = 1')).toBeChecked();
  await expect(values(page)).toHaveText(expected(7, 0.62));
  await expect(sum(page)).toHaveText('1');
  await expect(page.locator('[data-pick="2"]')).toHaveAttribute('aria-pressed', 'true');
  await page.getByLabel('Stacked areas: Σ = 1').uncheck();
  await expect.poll(() => param(page, 'stack'), { timeout: 3000 }).toBeNull();
});

test('a garbled URL gets polite messages and defaults for those parts only', async ({ page }) => {
  await openApp(page, 'scene=bernstein&n=40&t=0.5&i=x');
  await expect(page.locator('.notice')).toHaveCount(2);
  await expect(page.locator('.notice').nth(0)).toContainText('n=“40” was ignored');
  await expect(page.locator('.degree-value')).toHaveText('n = 4');
  await expect(values(page)).toHaveText(['0.063', '0.25', '0.375', '0.25', '0.063']);
});
