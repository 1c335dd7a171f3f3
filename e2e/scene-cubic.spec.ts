/**
 * The cubic scene end to end: C and t from the URL give T, Q = T·C, T' and Q' = T'·C as
 * computed by hand; typing a coefficient changes Q by exactly that coefficient times its
 * power of t; dragging a row's tip changes that row alone; the question reveals its answer.
 */
import type { Locator, Page } from '@playwright/test';
import { expect, openApp, readMatrix, readNumbers, sharedPageTest as test } from './fixtures';

/** a = (1, 2), b = (−3, 0), c = (2, 1), d = (0, 4), at t = 1/2. */
const URL_STATE = 'scene=cubic&C=1,2;-3,0;2,1;0,4&t=0.5';

const handle = (page: Page, name: string): Locator => page.locator(`[data-handle="${name}"]`);

async function centre(locator: Locator): Promise<{ x: number; y: number }> {
  const box = await locator.boundingBox();
  if (!box) throw new Error('element has no box');
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

test('C and t from the URL give Q = T·C and Q′ = T′·C as computed by hand', async ({ page }) => {
  await openApp(page, URL_STATE);
  await expect(page.locator('.scene-title')).toHaveText('The cubic in the power basis');
  expect(await readMatrix(page, 'C')).toEqual([
    ['1', '2'],
    ['-3', '0'],
    ['2', '1'],
    ['0', '4'],
  ]);
  // T(1/2) = [1/8 1/4 1/2 1].
  expect(await readMatrix(page, 'T')).toEqual([['0.125', '0.25', '0.5', '1']]);
  // x = 1/8 − 3/4 + 1 + 0 = 0.375; y = 2/8 + 0 + 1/2 + 4 = 4.75.
  expect(await readMatrix(page, 'Q')).toEqual([['0.375', '4.75']]);
  // T'(1/2) = [3/4 1 1 0].
  expect(await readMatrix(page, "T'")).toEqual([['0.75', '1', '1', '0']]);
  // x' = 3/4 − 3 + 2 = −0.25; y' = 3/2 + 0 + 1 = 2.5.
  expect(await readMatrix(page, "Q'")).toEqual([['-0.25', '2.5']]);
  await expect(page.locator('.cubic-poly')).toContainText('x(t)');
  const tex = await page.locator('.cubic-poly annotation').allTextContents();
  expect(tex).toEqual(['x(t) = t^3 - 3t^2 + 2t', 'y(t) = 2t^3 + t + 4']);
  await expect(page.getByLabel('b x', { exact: true })).toHaveValue('-3');
  await expect(page.getByRole('slider', { name: 't', exact: true })).toHaveValue('0.5');
  // The chain's tips: d = (0, 4), d + c = (2, 5), + b = (−1, 5), + a = Q(1) = (0, 7).
  for (const name of ['d', '+c', '+b', '+a']) await expect(handle(page, name)).toHaveCount(1);
  await expect(handle(page, '+a')).toHaveAttribute('aria-label', 'Tip of a = (1, 2), at (0, 7)');
});

test('typing a coefficient changes Q by exactly that change times its power of t', async ({
  page,
}) => {
  await openApp(page, URL_STATE);
  // a x: 1 → 3 adds 2·t³ = 2/8 to x(1/2): 0.375 → 0.625; and 3·2·t² = 1.5 to x'.
  await page.getByLabel('a x', { exact: true }).fill('3');
  await expect.poll(() => readMatrix(page, 'Q')).toEqual([['0.625', '4.75']]);
  expect(await readMatrix(page, "Q'")).toEqual([['1.25', '2.5']]);
  expect((await readMatrix(page, 'C'))[0]).toEqual(['3', '2']);
  // d y: 4 → −1 moves the whole curve down by 5; Q' does not change.
  await page.getByLabel('d y', { exact: true }).fill('-1');
  await expect.poll(() => readMatrix(page, 'Q')).toEqual([['0.625', '-0.25']]);
  expect(await readMatrix(page, "Q'")).toEqual([['1.25', '2.5']]);
  // A fraction is read as a number: c y = 1/4 gives y = 2/8 + 1/8 − 1 = −0.625.
  await page.getByLabel('c y', { exact: true }).fill('1/4');
  await expect.poll(() => readMatrix(page, 'Q')).toEqual([['0.625', '-0.625']]);
  await expect.poll(() => new URL(page.url()).searchParams.get('C')).toBe('3,2;-3,0;2,0.25;0,-1');
  // Garbage is refused beside the table, and C keeps its value.
  await page.getByLabel('b y', { exact: true }).fill('abc');
  await expect(page.locator('.cubic-table .field-message:not(:empty)')).toContainText(
    'b y: “abc” is not a number',
  );
  await expect(page.getByLabel('b y', { exact: true })).toHaveAttribute('aria-invalid', 'true');
  expect((await readMatrix(page, 'C'))[1]).toEqual(['-3', '0']);
});

test('moving t moves T, Q and Q′; at t = 1 the point is a + b + c + d', async ({ page }) => {
  await openApp(page, URL_STATE);
  await page.getByRole('slider', { name: 't', exact: true }).fill('1');
  await expect.poll(() => readMatrix(page, 'T')).toEqual([['1', '1', '1', '1']]);
  expect(await readMatrix(page, 'Q')).toEqual([['0', '7']]);
  // Q'(1) = 3a + 2b + c = (3 − 6 + 2, 6 + 0 + 1).
  expect(await readMatrix(page, "Q'")).toEqual([['-1', '7']]);
  await page.getByRole('slider', { name: 't', exact: true }).fill('0');
  // Q(0) = d and Q'(0) = c.
  await expect.poll(() => readMatrix(page, 'Q')).toEqual([['0', '4']]);
  expect(await readMatrix(page, "Q'")).toEqual([['2', '1']]);
  await expect.poll(() => new URL(page.url()).searchParams.get('t')).toBe('0');
});

test("dragging a row's tip changes that row alone", async ({ page }) => {
  await openApp(page, URL_STATE);
  const [d, c] = [await centre(handle(page, 'd')), await centre(handle(page, '+c'))];
  // d = (0, 4) and d + c = (2, 5): px per world unit from the x offset.
  const scale = (c.x - d.x) / 2;
  expect(scale).toBeGreaterThan(10);
  expect((d.y - c.y) / 1).toBeCloseTo(scale, 0);
  const [dx, dy] = [40, 20];
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  await page.mouse.move(c.x + dx, c.y + dy, { steps: 6 });
  await page.mouse.up();
  await expect.poll(async () => (await readNumbers(page, 'C'))[2]![0]).not.toBe(2);
  const rows = await readNumbers(page, 'C');
  // c = tip − d: (2 + dx/s, 1 − dy/s); a, b, d untouched.
  expect(Math.abs(rows[2]![0]! - (2 + dx / scale))).toBeLessThan(0.05);
  expect(Math.abs(rows[2]![1]! - (1 - dy / scale))).toBeLessThan(0.05);
  expect([rows[0], rows[1], rows[3]]).toEqual([
    [1, 2],
    [-3, 0],
    [0, 4],
  ]);
  // The handle followed the pointer, and Q = T·C with the new c at t = 1/2.
  const end = await centre(handle(page, '+c'));
  expect(Math.abs(end.x - (c.x + dx))).toBeLessThan(2);
  const q = await readNumbers(page, 'Q');
  expect(Math.abs(q[0]![0]! - (0.125 - 0.75 + rows[2]![0]! / 2))).toBeLessThan(0.001);
  expect(Math.abs(q[0]![1]! - (0.25 + rows[2]![1]! / 2 + 4))).toBeLessThan(0.001);
});

test('the tip of d moves by the arrow keys and carries the curve with it', async ({ page }) => {
  await openApp(page, URL_STATE);
  const d = handle(page, 'd');
  await d.focus();
  await page.keyboard.press('Shift+ArrowRight');
  await expect.poll(async () => (await readNumbers(page, 'C'))[3]![0]).toBeGreaterThan(0);
  const step = (await readNumbers(page, 'C'))[3]![0]!;
  // Only d changed, so Q moved by exactly the same step and Q' stayed.
  expect(await readNumbers(page, 'Q')).toEqual([[0.375 + step, 4.75]]);
  expect(await readMatrix(page, "Q'")).toEqual([['-0.25', '2.5']]);
});

test('How many constraints determine a cubic? — a guess is checked', async ({ page }) => {
  await openApp(page, 'scene=cubic');
  await expect(page.getByText('How many constraints determine a cubic Q(t)?')).toBeVisible();
  const guess = page.getByLabel('Your answer', { exact: true });
  await guess.fill('3');
  await page.getByRole('button', { name: 'Check' }).click();
  await expect(page.locator('.cubic-feedback')).toContainText('Not quite');
  await guess.fill('4');
  await guess.press('Enter');
  await expect(page.locator('.cubic-feedback')).toContainText('Yes: four');
  await guess.fill('8');
  await guess.press('Enter');
  await expect(page.locator('.cubic-feedback')).toContainText('x and y together');
});

test('the answer is revealed on request, and hidden again', async ({ page }) => {
  await openApp(page, 'scene=cubic');
  const reveal = page.getByRole('button', { name: 'Show the answer' });
  const answer = page.locator('#cubic-answer');
  await expect(answer).toBeHidden();
  await expect(reveal).toHaveAttribute('aria-expanded', 'false');
  await reveal.click();
  await expect(answer).toBeVisible();
  await expect(answer).toContainText('Four, per coordinate.');
  await expect(answer).toContainText('four unknown coefficients');
  await expect(page.getByRole('button', { name: 'Hide the answer' })).toHaveAttribute(
    'aria-expanded',
    'true',
  );
  await expect(answer.getByRole('link', { name: /constraints scene/ })).toHaveAttribute(
    'href',
    '?scene=constraints',
  );
  await page.getByRole('button', { name: 'Hide the answer' }).click();
  await expect(answer).toBeHidden();
});

test('malformed C or t fall back politely; Reset restores the default cubic', async ({ page }) => {
  await openApp(page, 'scene=cubic&C=1,2;3&t=7');
  await expect(page.locator('.notice')).toHaveCount(2);
  await expect(page.locator('.notice').first()).toContainText('needs the 4 rows a; b; c; d');
  await expect(page.locator('.notice').nth(1)).toContainText('t is a number from 0 to 1');
  // The default: x = 2t³ − 3t² + 6t + 2, y = 6t³ − 9t² + 4 at t = 1/2:
  // x = 1/4 − 3/4 + 3 + 2 = 4.5, y = 3/4 − 9/4 + 4 = 2.5.
  expect(await readMatrix(page, 'Q')).toEqual([['4.5', '2.5']]);

  await page.getByLabel('a x', { exact: true }).fill('10');
  await expect.poll(async () => (await readMatrix(page, 'C'))[0]).toEqual(['10', '6']);
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(async () => (await readMatrix(page, 'C'))[0]).toEqual(['2', '6']);
  expect(await readMatrix(page, 'Q')).toEqual([['4.5', '2.5']]);
  // Q'(1/2) = 3a·t² + 2b·t + c = (3/2 − 3 + 6, 9/2 − 9 + 0).
  expect(await readMatrix(page, "Q'")).toEqual([['4.5', '-4.5']]);
  await expect(page.getByRole('slider', { name: 't', exact: true })).toHaveValue('0.5');
  await expect(page.getByLabel('a x', { exact: true })).toHaveValue('2');
});

test('check yourself: Check is the primary action, and a typed answer survives a reload', async ({
  page,
}) => {
  await openApp(page, 'scene=cubic');
  const check = page.getByRole('button', { name: 'Check', exact: true });
  const reveal = page.getByRole('button', { name: 'Show the answer' });
  // Checking is the filled button; the answer is there, plain, for after.
  await expect(check).toHaveClass(/\bprimary\b/);
  await expect(reveal).not.toHaveClass(/\bprimary\b/);
  const fill = (l: Locator) => l.evaluate((el) => getComputedStyle(el).backgroundColor);
  const accent = await page.evaluate(() => {
    const probe = document.createElement('span');
    probe.style.color = 'var(--accent)';
    document.body.append(probe);
    const c = getComputedStyle(probe).color;
    probe.remove();
    return c;
  });
  expect(await fill(check)).toBe(accent);
  expect(await fill(reveal)).not.toBe(accent);

  const guess = page.getByLabel('Your answer', { exact: true });
  await guess.fill('8');
  await page.reload();
  await page.waitForSelector('html[data-ready="true"]');
  await expect(guess).toHaveValue('8');
  // Still the student's to check, and checked as typed.
  await check.click();
  await expect(page.locator('.cubic-feedback')).toContainText('x and y together');
  // Stepping away and back keeps it too; emptied, it is forgotten.
  await page.locator('.scene-select').selectOption('hermite');
  await page.locator('.scene-select').selectOption('cubic');
  await expect(guess).toHaveValue('8');
  await guess.fill('');
  await page.reload();
  await page.waitForSelector('html[data-ready="true"]');
  await expect(guess).toHaveValue('');
});

test('a typed answer is kept per tab: a new tab starts with an empty field', async ({ page }) => {
  await openApp(page, 'scene=cubic');
  await page.getByLabel('Your answer', { exact: true }).fill('4');
  const other = await page.context().newPage();
  await openApp(other, 'scene=cubic');
  await expect(other.getByLabel('Your answer', { exact: true })).toHaveValue('');
  await other.close();
  await page.reload();
  await page.waitForSelector('html[data-ready="true"]');
  await expect(page.getByLabel('Your answer', { exact: true })).toHaveValue('4');
  // The embed keeps nothing: its field starts empty in this tab, and typing there stores nothing.
  await page.goto('./embed.html?scene=cubic');
  await page.waitForSelector('html[data-ready="true"]');
  const embedded = page.getByLabel('Your answer', { exact: true });
  await expect(embedded).toHaveValue('');
  await embedded.fill('12');
  expect(
    await page.evaluate(() => sessionStorage.getItem('curves-lab:answer:cubic-constraints')),
  ).toBe('4');
});

test('at 1280×800 the default chain fills its picture, and Q(0.5), +a and b stand apart', async ({
  page,
}) => {
  await openApp(page, 'scene=cubic');
  const canvas = (await page.locator('.cubic-curve .plane-canvas').boundingBox())!;
  // d = (2, 4) and d + c = (8, 4): the scale in px per world unit, and the world → page map.
  const d = await centre(handle(page, 'd'));
  const dc = await centre(handle(page, '+c'));
  const scale = (dc.x - d.x) / 6;
  const at = (x: number, y: number) => ({ x: d.x + (x - 2) * scale, y: d.y - (y - 4) * scale });
  // The chain spans y from −5 (the tip of b) to 4 (d): nine units, most of the canvas height.
  expect((9 * scale) / canvas.height, 'the chain’s share of the height').toBeGreaterThan(0.6);
  expect(scale, 'px per unit').toBeGreaterThan(34);
  const q = at(4.5, 2.5);
  const a = await centre(handle(page, '+a'));
  const bMiddle = at(6.5, -0.5);
  const apart = (p: { x: number; y: number }, r: { x: number; y: number }): number =>
    Math.hypot(p.x - r.x, p.y - r.y);
  expect(apart(q, a), 'Q(0.5) to the tip of a, px').toBeGreaterThan(90);
  expect(apart(bMiddle, a), 'the name b to the tip of a, px').toBeGreaterThan(55);
});
