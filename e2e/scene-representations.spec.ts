/**
 * The representations scene, end to end: the vertical line x = c meets the circle twice
 * inside and never outside (with the right y values), the probe reads f(x, y) = x² + y² − 4,
 * and the parametric point is (2 cos u, 2 sin u) — from the URL, typing, dragging, the slider.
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

const handle = (page: Page, name: string): Locator => page.locator(`[data-handle="${name}"]`);
const count = (page: Page): Locator => page.locator('[data-explicit="count"]');
const ys = (page: Page): Locator => page.locator('[data-explicit="y"]');
const cInput = (page: Page): Locator => page.getByLabel('x = c', { exact: true });

async function centre(locator: Locator): Promise<{ x: number; y: number }> {
  const box = await locator.boundingBox();
  if (!box) throw new Error('element has no box');
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

async function typeC(page: Page, value: string): Promise<void> {
  await cInput(page).fill(value);
  await cInput(page).press('Enter');
}

const param = (page: Page, name: string): string | null =>
  new URL(page.url()).searchParams.get(name);

test('the URL state shows all three forms with their numbers', async ({ page }) => {
  await openApp(page, 'scene=representations&c=1&u=1&probe=1.5,1');
  // The three formulas are typeset by KaTeX, with their TeX kept.
  for (const view of ['explicit', 'implicit', 'parametric']) {
    await expect(page.locator(`[data-formula="${view}"] .katex-display`)).toHaveCount(1);
  }
  await expect(page.locator('[data-formula="explicit"] annotation')).toContainText(
    '\\sqrt{4 - x^2}',
  );
  await expect(count(page)).toHaveText('2');
  await expect(ys(page)).toHaveText(['1.732', '-1.732']);
  await expect(page.locator('[data-implicit="value"]')).toHaveText('-0.75');
  await expect(page.locator('[data-implicit="side"]')).toContainText('inside');
  await expect(page.locator('[data-param="x"]')).toHaveText(fmt(2 * Math.cos(1)));
  await expect(page.locator('[data-param="y"]')).toHaveText(fmt(2 * Math.sin(1)));
  // Every figure drew something on its canvas.
  const inked = await page.locator('.repr-figure canvas').evaluateAll((canvases) =>
    canvases.map((c) => {
      const canvas = c as HTMLCanvasElement;
      const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
      // Ink: dark or strongly coloured pixels (the grid is light grey, the page white).
      let ink = 0;
      for (let i = 0; i < data.length; i += 4) {
        const [r, g, b] = [data[i]!, data[i + 1]!, data[i + 2]!];
        if (r + g + b < 200 || Math.max(r, g, b) - Math.min(r, g, b) > 90) ink++;
      }
      return ink;
    }),
  );
  expect(inked).toHaveLength(3);
  for (const n of inked) expect(n).toBeGreaterThan(300);
});

test('the vertical line meets the circle twice inside, once at the edge, never outside', async ({
  page,
}) => {
  await openApp(page, 'scene=representations');
  await typeC(page, '-1.2');
  await expect(count(page)).toHaveText('2');
  await expect(ys(page)).toHaveText(['1.6', '-1.6']);
  await expect.poll(() => param(page, 'c'), { timeout: 3000 }).toBe('-1.2');
  await typeC(page, '2');
  await expect(count(page)).toHaveText('1');
  await expect(ys(page)).toHaveText(['0']);
  await typeC(page, '2.5');
  await expect(count(page)).toHaveText('0');
  await expect(ys(page)).toHaveCount(0);
  await expect(page.locator('.repr-panel[data-view="explicit"]')).toContainText('no real y');
  await expect.poll(() => param(page, 'c'), { timeout: 3000 }).toBe('2.5');
  // A typing slip is refused politely and changes nothing.
  await typeC(page, 'two');
  await expect(cInput(page)).toHaveAttribute('aria-invalid', 'true');
  await expect(count(page)).toHaveText('0');
});

test('dragging the line x = c gives the y values ±√(4 − c²) there', async ({ page }) => {
  await openApp(page, 'scene=representations&c=-2');
  const left = await centre(handle(page, 'x = c'));
  await typeC(page, '2');
  await expect(page.locator('[data-explicit="c"]')).toHaveText('2');
  const right = await centre(handle(page, 'x = c'));
  const pxPerUnit = (right.x - left.x) / 4;
  expect(pxPerUnit).toBeGreaterThan(20);
  // Drag from x = 2 to about x = 0.5: the line now cuts the circle twice.
  await page.mouse.move(right.x, right.y);
  await page.mouse.down();
  await page.mouse.move(right.x - pxPerUnit * 0.75, right.y, { steps: 5 });
  await page.mouse.move(right.x - pxPerUnit * 1.5, right.y + 30, { steps: 5 });
  await page.mouse.up();
  const c = Number(await page.locator('[data-explicit="c"]').textContent());
  expect(Math.abs(c - 0.5)).toBeLessThan(0.05);
  await expect(count(page)).toHaveText('2');
  const y = Math.sqrt(4 - c * c);
  await expect(ys(page)).toHaveText([fmt(y), fmt(-y)]);
  await expect(cInput(page)).toHaveValue(fmt(c));
  await expect.poll(() => Number(param(page, 'c')), { timeout: 3000 }).toBeCloseTo(c, 6);

  // And out past the circle: no y at all.
  const now = await centre(handle(page, 'x = c'));
  await page.mouse.move(now.x, now.y);
  await page.mouse.down();
  await page.mouse.move(now.x + pxPerUnit * 2.6, now.y, { steps: 6 });
  await page.mouse.up();
  await expect(count(page)).toHaveText('0');
  expect(Number(await page.locator('[data-explicit="c"]').textContent())).toBeGreaterThan(2);
});

test('the probe reads f(x, y) = x² + y² − 4 and its sign', async ({ page }) => {
  await openApp(page, 'scene=representations&probe=0,2');
  await expect(page.locator('[data-implicit="value"]')).toHaveText('0');
  await expect(page.locator('[data-implicit="side"]')).toContainText('on the curve');
  const probe = handle(page, 'P');
  await probe.focus();
  await probe.press('Shift+ArrowUp');
  await expect(probe).not.toHaveAttribute('aria-label', /\(0, 2\)/);
  const label = (await probe.getAttribute('aria-label')) ?? '';
  const m = /\((-?[\d.]+), (-?[\d.]+)\)/.exec(label);
  expect(m, label).not.toBeNull();
  const [x, y] = [Number(m![1]), Number(m![2])];
  expect(x).toBe(0);
  expect(y).toBeGreaterThan(2);
  await expect(page.locator('[data-implicit="value"]')).toHaveText(fmt(x * x + y * y - 4));
  await expect(page.locator('[data-implicit="side"]')).toContainText('outside');
  await expect.poll(() => param(page, 'probe'), { timeout: 3000 }).toBe(`0,${y}`);
});

test('the u slider and the dragged point give (f(u), g(u)) = (2 cos u, 2 sin u)', async ({
  page,
}) => {
  await openApp(page, 'scene=representations&u=0.5');
  const slider = page.getByLabel('u', { exact: true });
  await slider.fill('2.5');
  await expect(page.locator('[data-param="x"]')).toHaveText(fmt(2 * Math.cos(2.5)));
  await expect(page.locator('[data-param="y"]')).toHaveText(fmt(2 * Math.sin(2.5)));
  await expect(page.locator('[data-param="u"]')).toContainText('2.5 (143.239°)');
  await expect.poll(() => param(page, 'u'), { timeout: 3000 }).toBe('2.5');
  // Keyboard on the slider steps u by 0.01.
  await slider.press('ArrowRight');
  await expect(page.locator('[data-param="x"]')).toHaveText(fmt(2 * Math.cos(2.51)));

  // Drag the point to the top of the circle: u becomes π/2 and the point (0, 2).
  const point = handle(page, '(f(u), g(u))');
  const from = await centre(point);
  const box = await page.locator('.repr-panel[data-view="parametric"] .plane').boundingBox();
  if (!box) throw new Error('no plane');
  // The origin is the plane's centre (the view frames the circle symmetrically).
  const ox = box.x + box.width / 2;
  const oy = box.y + box.height / 2;
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(ox + 3, oy - 80, { steps: 8 });
  await page.mouse.move(ox, oy - 80, { steps: 2 });
  await page.mouse.up();
  await expect.poll(() => Number(param(page, 'u')), { timeout: 3000 }).toBeCloseTo(Math.PI / 2, 1);
  const shown = Number((await page.locator('[data-param="u"]').textContent())?.split(' ')[0]);
  await expect(page.locator('[data-param="x"]')).toHaveText(fmt(2 * Math.cos(shown)));
  await expect(page.locator('[data-param="y"]')).toHaveText(fmt(2 * Math.sin(shown)));
});

test('Play moves the point along the circle; Pause stops it', async ({ page }) => {
  await openApp(page, 'scene=representations&u=0');
  const play = page.getByRole('button', { name: /Play/ });
  await play.click();
  await expect(page.getByRole('button', { name: /Pause/ })).toHaveAttribute('aria-pressed', 'true');
  await expect
    .poll(async () => Number((await page.locator('[data-param="u"]').textContent())?.split(' ')[0]))
    .toBeGreaterThan(0.3);
  await page.getByRole('button', { name: /Pause/ }).click();
  // Read only once the paused state has been drawn (one frame after the click).
  await expect(page.getByRole('button', { name: /Play/ })).toHaveAttribute('aria-pressed', 'false');
  await page.evaluate(
    () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
  );
  const stopped = await page.locator('[data-param="u"]').textContent();
  await page.waitForTimeout(300);
  await expect(page.locator('[data-param="u"]')).toHaveText(stopped ?? '');
});

test('a garbled URL gets polite messages and defaults for those parts only', async ({ page }) => {
  await openApp(page, 'scene=representations&c=wide&u=9&probe=1;2');
  await expect(page.locator('.notice')).toHaveCount(3);
  await expect(page.locator('.notice').nth(0)).toContainText('c=“wide” was ignored');
  await expect(count(page)).toHaveText('2');
  await expect(ys(page)).toHaveText(['1.732', '-1.732']);
});

test('the implicit panel tints no cell past the circle: the cells it crosses stay white', async ({
  page,
}) => {
  // The probe at (0, 0), then at (2, 0), gives the implicit view's origin and scale.
  await openApp(page, 'scene=representations&probe=2,0');
  const onCircle = await centre(handle(page, 'P'));
  await openApp(page, 'scene=representations&probe=0,0');
  const origin = await centre(handle(page, 'P'));
  const scale = (onCircle.x - origin.x) / 2;
  expect(scale).toBeGreaterThan(20);
  const tinted = await page.locator('.repr-panel[data-view="implicit"] canvas').evaluate(
    (c, { origin, scale }) => {
      const canvas = c as HTMLCanvasElement;
      const box = canvas.getBoundingClientRect();
      const k = canvas.width / box.width;
      const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
      const found: string[] = [];
      // A ring just outside the circle (past its stroke): no pixel there may wear the inside's
      // blue tint (b well above r, lighter than the ink).
      for (let r = 2.06; r <= 2.4; r += 0.02) {
        for (let deg = 0; deg < 360; deg += 2) {
          const x = origin.x - box.left + r * Math.cos((deg * Math.PI) / 180) * scale;
          const y = origin.y - box.top - r * Math.sin((deg * Math.PI) / 180) * scale;
          const i = (Math.round(y * k) * canvas.width + Math.round(x * k)) * 4;
          const [red, blue] = [data[i]!, data[i + 2]!];
          if (blue - red > 18 && red > 150) found.push(`r ${r.toFixed(2)} at ${deg}°`);
        }
      }
      return found;
    },
    { origin, scale },
  );
  expect(tinted.slice(0, 5), `${tinted.length} blue pixels outside`).toEqual([]);
});
