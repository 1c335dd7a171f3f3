/**
 * The constraints scene end to end: each constraint set gives its constraint matrix A and
 * M = A^-1 exactly (every cell checked against fractions worked out by hand), a singular
 * set is explained and shows no M, the Gauss-Jordan steps can be walked, the selects work
 * with the mouse and with the keyboard alone, and the curve's handles move G as they should.
 */
import type { Locator, Page } from '@playwright/test';
import { DARK_GEOMETRY_COLORS, GEOMETRY_COLORS } from '../src/render/palette';
import {
  expect,
  test as freshTest,
  openApp,
  readMatrix,
  readNumbers,
  sharedPageTest as test,
} from './fixtures';

type Cells = string[][];

/** M_h of the lecture. */
const M_H: Cells = [
  ['2', '-2', '1', '1'],
  ['-3', '3', '-2', '-1'],
  ['0', '0', '1', '0'],
  ['1', '0', '0', '0'],
];

/** A for Q(0), Q(1), Q'(0), Q'(1): T(0), T(1), T'(0), T'(1). */
const A_H: Cells = [
  ['0', '0', '0', '1'],
  ['1', '1', '1', '1'],
  ['0', '0', '1', '0'],
  ['3', '2', '1', '0'],
];

/** A for Q(0), Q(1/3), Q(2/3), Q(1): T(t) = [t³ t² t 1] at each t. */
const A_INTERP: Cells = [
  ['0', '0', '0', '1'],
  ['\\frac{1}{27}', '\\frac{1}{9}', '\\frac{1}{3}', '1'],
  ['\\frac{8}{27}', '\\frac{4}{9}', '\\frac{2}{3}', '1'],
  ['1', '1', '1', '1'],
];

/**
 * Its inverse, the interpolating basis. Column j holds the Lagrange polynomial that is 1 at
 * t_j and 0 at the other three, highest power first. By hand, for t = 0, 1/3, 2/3, 1:
 *   B1 = (t − 1/3)(t − 2/3)(t − 1) / ((−1/3)(−2/3)(−1)) = −(9/2)(t³ − 2t² + (11/9)t − 2/9)
 *      = −9/2 t³ + 9 t² − 11/2 t + 1
 *   B2 = t(t − 2/3)(t − 1) / ((1/3)(−1/3)(−2/3)) = (27/2)(t³ − (5/3)t² + (2/3)t)
 *      = 27/2 t³ − 45/2 t² + 9 t
 *   B3 = t(t − 1/3)(t − 1) / ((2/3)(1/3)(−1/3)) = −(27/2)(t³ − (4/3)t² + (1/3)t)
 *      = −27/2 t³ + 18 t² − 9/2 t
 *   B4 = t(t − 1/3)(t − 2/3) / (1·(2/3)(1/3)) = (9/2)(t³ − t² + (2/9)t)
 *      = 9/2 t³ − 9/2 t² + t
 */
const M_INTERP: Cells = [
  ['-\\frac{9}{2}', '\\frac{27}{2}', '-\\frac{27}{2}', '\\frac{9}{2}'],
  ['9', '-\\frac{45}{2}', '18', '-\\frac{9}{2}'],
  ['-\\frac{11}{2}', '9', '-\\frac{9}{2}', '1'],
  ['1', '0', '0', '0'],
];

/** ERRATA 1: the slide's constraint matrix (row 3 = [0 0 1 1]) and its inverse, not M_h. */
const A_SLIDE: Cells = [
  ['0', '0', '0', '1'],
  ['1', '1', '1', '1'],
  ['0', '0', '1', '1'],
  ['3', '2', '1', '0'],
];
const M_SLIDE: Cells = [
  ['1', '-2', '1', '1'],
  ['-1', '3', '-2', '-1'],
  ['-1', '0', '1', '0'],
  ['1', '0', '0', '0'],
];

const HERMITE = 'scene=constraints&c=v0,v1,d0,d1';

const select = (page: Page, n: number): Locator =>
  page.getByLabel(`Constraint ${n}`, { exact: true });
const handle = (page: Page, name: string): Locator => page.locator(`[data-handle="${name}"]`);
const stepCount = (page: Page): Locator => page.locator('.cs-step-count');
const operation = (page: Page): Locator => page.locator('.cs-op');

/** A·M as numbers, from the two matrices the page shows. */
async function productAM(page: Page): Promise<number[][]> {
  const a = await readNumbers(page, 'A');
  const m = await readNumbers(page, 'M');
  return a.map((row) => m[0]!.map((_, j) => row.reduce((s, v, k) => s + v * m[k]![j]!, 0)));
}

function expectIdentity(p: number[][]): void {
  p.forEach((row, i) =>
    row.forEach((v, j) => expect(Math.abs(v - (i === j ? 1 : 0))).toBeLessThan(1e-12)),
  );
}

async function centre(locator: Locator): Promise<{ x: number; y: number }> {
  const box = await locator.boundingBox();
  if (!box) throw new Error('element has no box');
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** The Gauss-Jordan table as the page shows it: the TeX of each cell, row by row. */
async function augmented(page: Page): Promise<string[][]> {
  return page
    .locator('.cs-aug tbody tr')
    .evaluateAll((rows) =>
      rows.map((tr) =>
        [...tr.querySelectorAll('td:not(.cs-mark)')].map((td) =>
          (td.querySelector('annotation')?.textContent ?? '')
            .replace(/\\displaystyle\s*/, '')
            .trim(),
        ),
      ),
    );
}

test('the Hermite set gives A and exactly M_h, with the note on the slide', async ({ page }) => {
  await openApp(page, HERMITE);
  await expect(page.locator('.scene-title')).toHaveText('From constraints to a basis matrix');
  expect(await readMatrix(page, 'A')).toEqual(A_H);
  expect(await readMatrix(page, 'M')).toEqual(M_H);
  await expect(page.locator('[data-matrix="M"] math')).toHaveCount(1);
  for (const [n, value] of [
    [1, 'v0'],
    [2, 'v1'],
    [3, 'd0'],
    [4, 'd1'],
  ] as const)
    await expect(select(page, n)).toHaveValue(value);
  // Each row's derivation: T'(t) = [3t² 2t 1 0] at t = 0 is [0 0 1 0].
  const third = page.locator('.cs-slot').nth(2).locator('.cs-derivation annotation');
  await expect(third).toContainText("\\mathbf{T}'(t)");
  await expect(third).toContainText('3t^2');
  await expect(third).toContainText('0\\;\\;0\\;\\;1\\;\\;0');
  await expect(page.locator('.cs-check')).toContainText('A·M = I');
  const note = page.getByRole('complementary', { name: 'Note on the slide' });
  await expect(note).toBeVisible();
  await expect(note).toContainText('The slide writes');
  await expect(note).toContainText('same slip');
  await expect(page.locator('.cs-preset[data-preset="hermite"]')).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  // The curve draws with four handles: two points, two tangent tips.
  for (const name of ['Q(0)', 'Q(1)', "Q'(0)", "Q'(1)"])
    await expect(handle(page, name)).toHaveCount(1);
});

test('Q(0), Q(1/3), Q(2/3), Q(1) gives the interpolating basis, every entry exact', async ({
  page,
}) => {
  await openApp(page, 'scene=constraints&c=Q(0),Q(1/3),Q(2/3),Q(1)');
  expect(await readMatrix(page, 'A')).toEqual(A_INTERP);
  expect(await readMatrix(page, 'M')).toEqual(M_INTERP);
  expectIdentity(await productAM(page));
  await expect(page.locator('.cs-verdict')).toContainText('interpolating basis');
  await expect(page.getByRole('complementary', { name: 'Note on the slide' })).toHaveCount(0);
  // The written form is stored in the compact one.
  await expect.poll(() => new URL(page.url()).searchParams.get('c')).toBe('v0,v1/3,v2/3,v1');
  // The shape is kept: G2 = Q(1/3) of the default curve (2t³ − 3t² + 6t + 2, 6t³ − 9t² + 4):
  // x = 2/27 − 1/3 + 2 + 2 = 101/27 = 3.741, y = 6/27 − 1 + 4 = 28/9 = 3.222.
  await expect(page.getByLabel('G2 x', { exact: true })).toHaveValue('3.741');
  await expect(page.getByLabel('G2 y', { exact: true })).toHaveValue('3.222');
});

test('a singular set is explained in words, naming the rows, and shows no M', async ({ page }) => {
  await openApp(page, 'scene=constraints&c=v0,v1,d0,d0');
  expect(await readMatrix(page, 'A')).toEqual([
    ['0', '0', '0', '1'],
    ['1', '1', '1', '1'],
    ['0', '0', '1', '0'],
    ['0', '0', '1', '0'],
  ]);
  await expect(page.locator('[data-matrix="M"]')).toHaveCount(0);
  const why = page.locator('.cs-singular');
  await expect(why).toContainText('A is singular: there is no M');
  await expect(why).toContainText(
    "Constraint 4 is the same as constraint 3: Q'(0) twice says nothing new, so the cubic is not determined.",
  );
  await expect(why).toContainText('rank 3');
  await expect(page.locator('.cs-check')).toBeHidden();
  // No curve, so no handles, the inputs are off, and nothing reads NaN.
  await expect(page.locator('.cs-curve [data-handle]')).toHaveCount(0);
  await expect(page.getByLabel('G1 x', { exact: true })).toBeDisabled();
  await expect(page.locator('.cs-curve .curve-legend')).toContainText('A is singular');
  expect(await page.locator('body').innerText()).not.toMatch(/NaN|Infinity|undefined/);

  // Three second derivatives: the combination is named.
  await page.getByRole('button', { name: "Singular: three Q''(t)" }).click();
  await expect(why).toContainText(
    "Constraint 4, Q''(1), is a combination of constraints 2 and 3: row 4 = −row 2 + 2·row 3.",
  );
  await expect(why).toContainText('at most two second derivatives');
  await expect(page.locator('[data-matrix="M"]')).toHaveCount(0);

  // Back to an invertible set: M returns, and so does the curve (the shape was kept).
  await select(page, 4).selectOption('v1');
  await expect(page.locator('[data-matrix="M"]')).toHaveCount(1);
  await expect(handle(page, 'Q(1)')).toHaveCount(1);
  await expect(page.getByLabel('G4 x', { exact: true })).toHaveValue('7');
  await expect(page.getByLabel('G4 y', { exact: true })).toHaveValue('1');
});

test('stepping through Gauss-Jordan shows each row operation and [A | I] after it', async ({
  page,
}) => {
  await openApp(page, HERMITE);
  const next = page.getByRole('button', { name: 'Next step' });
  const previous = page.getByRole('button', { name: 'Previous step' });
  await expect(stepCount(page)).toHaveText('Step 0 of 9');
  await expect(previous).toBeDisabled();
  expect(await augmented(page)).toEqual(
    A_H.map((row, i) => [...row, ...[0, 1, 2, 3].map((j) => (i === j ? '1' : '0'))]),
  );

  await next.click();
  await expect(stepCount(page)).toHaveText('Step 1 of 9');
  await expect(operation(page)).toContainText('R1 ↔ R2');
  // After the swap, R1 = [1 1 1 1 | 0 1 0 0] and R2 = [0 0 0 1 | 1 0 0 0].
  expect((await augmented(page)).slice(0, 2)).toEqual([
    ['1', '1', '1', '1', '0', '1', '0', '0'],
    ['0', '0', '0', '1', '1', '0', '0', '0'],
  ]);
  await expect.poll(() => new URL(page.url()).searchParams.get('step')).toBe('1');
});

test('the next step eliminates, the previous one goes back; the step is URL state', async ({
  page,
}) => {
  await openApp(page, `${HERMITE}&step=1`);
  await expect(stepCount(page)).toHaveText('Step 1 of 9');
  const next = page.getByRole('button', { name: 'Next step' });
  const previous = page.getByRole('button', { name: 'Previous step' });
  await next.click();
  await expect(stepCount(page)).toHaveText('Step 2 of 9');
  await expect(operation(page)).toContainText('R4 ← R4 − 3·R1');
  await expect(operation(page)).toContainText('Clear column 1 in R4');
  // R4 = [3 2 1 0 | 0 0 0 1] − 3·[1 1 1 1 | 0 1 0 0] = [0 −1 −2 −3 | 0 −3 0 1].
  expect((await augmented(page))[3]).toEqual(['0', '-1', '-2', '-3', '0', '-3', '0', '1']);
  await expect(page.locator('.cs-aug tbody tr.changed')).toHaveCount(1);
  await expect(page.locator('.cs-aug tbody tr').nth(3)).toHaveClass(/changed/);

  await previous.click();
  await expect(stepCount(page)).toHaveText('Step 1 of 9');
  await expect(operation(page)).toContainText('R1 ↔ R2');
});

test('the last step leaves [I | M_h]', async ({ page }) => {
  await openApp(page, `${HERMITE}&step=8`);
  await expect(stepCount(page)).toHaveText('Step 8 of 9');
  await expect(operation(page)).toContainText('R1 ← R1 + 2·R4');
  const next = page.getByRole('button', { name: 'Next step' });
  await next.click();
  await expect(stepCount(page)).toHaveText('Step 9 of 9');
  await expect(operation(page)).toContainText('R2 ← R2 − 3·R4');
  await expect(next).toBeDisabled();
  await expect(operation(page)).toContainText('the right half is A⁻¹ = M');
  expect(await augmented(page)).toEqual(
    M_H.map((row, i) => [...[0, 1, 2, 3].map((j) => (i === j ? '1' : '0')), ...row]),
  );
  await expect.poll(() => new URL(page.url()).searchParams.get('step')).toBe('9');
});

test('a step past the end in the URL is refused politely', async ({ page }) => {
  await openApp(page, `${HERMITE}&step=12`);
  await expect(page.locator('.notice')).toContainText('this inversion has steps 0 to 9');
  await expect(stepCount(page)).toHaveText('Step 0 of 9');
});

test('a singular inversion can be stepped too, and stops where a pivot is missing', async ({
  page,
}) => {
  // Q(0), Q(1), Q'(0), Q'(0): only T(1) = [1 1 1 1] sees a and b, so after column 1 takes
  // its pivot from it, column 2 has none left.
  await openApp(page, 'scene=constraints&c=v0,v1,d0,d0');
  await expect(stepCount(page)).toHaveText('Step 0 of 5');
  for (let i = 0; i < 5; i++) await page.getByRole('button', { name: 'Next step' }).click();
  await expect(operation(page)).toContainText('Stuck: column 2 has no pivot left');
});

test('choosing constraints in the selects rebuilds A and M, and the URL follows', async ({
  page,
}) => {
  await openApp(page, HERMITE);
  await select(page, 2).selectOption({ label: 'Q(1/3)' });
  await select(page, 3).selectOption({ label: 'Q(2/3)' });
  await select(page, 4).selectOption({ label: 'Q(1)' });
  await expect.poll(() => readMatrix(page, 'A')).toEqual(A_INTERP);
  expect(await readMatrix(page, 'M')).toEqual(M_INTERP);
  await expect(page.locator('.cs-preset[data-preset="interpolating"]')).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  await expect(stepCount(page)).toHaveText('Step 0 of 14');
  await expect.poll(() => new URL(page.url()).searchParams.get('c')).toBe('v0,v1/3,v2/3,v1');
  // The handles are now four points on the curve.
  for (const name of ['Q(0)', 'Q(1/3)', 'Q(2/3)', 'Q(1)'])
    await expect(handle(page, name)).toHaveCount(1);
});

test('a second derivative gives its row T″(t), and Q″(1/2) repeats Q′(1) − Q′(0)', async ({
  page,
}) => {
  await openApp(page, HERMITE);
  // A second derivative: T''(1/2) = [6·(1/2) 2 0 0] = [3 2 0 0].
  await select(page, 2).selectOption({ label: "Q''(1/2)" });
  await expect.poll(async () => (await readMatrix(page, 'A'))[1]).toEqual(['3', '2', '0', '0']);
  // With Q'(0) and Q'(1) that is singular: T'(1) − T'(0) = [3 2 0 0] = T''(1/2) — Q'' is
  // linear, so its value at 1/2 is the whole change of velocity from 0 to 1.
  await expect(page.locator('[data-matrix="M"]')).toHaveCount(0);
  await expect(page.locator('.cs-singular')).toContainText(
    "Constraint 4, Q'(1), is a combination of constraints 2 and 3: row 4 = row 2 + row 3.",
  );
  // Q(1) in place of Q'(1) determines the cubic again.
  await select(page, 4).selectOption({ label: 'Q(1)' });
  await expect(page.locator('[data-matrix="M"]')).toHaveCount(1);
  expectIdentity(await productAM(page));
});

test('the selects work from the keyboard alone: Tab to one, then the arrow keys', async ({
  page,
}) => {
  await openApp(page, HERMITE);
  // Tab from constraint 3 reaches constraint 4 (no hidden field in between).
  await select(page, 3).focus();
  await page.keyboard.press('Tab');
  await expect(select(page, 4)).toBeFocused();

  // Q'(1) → one option up is Q'(2/3): T'(2/3) = [3·4/9 2·2/3 1 0] = [4/3 4/3 1 0].
  await page.keyboard.press('ArrowUp');
  await expect(select(page, 4)).toHaveValue('d2/3');
  await expect
    .poll(async () => (await readMatrix(page, 'A'))[3])
    .toEqual(['\\frac{4}{3}', '\\frac{4}{3}', '1', '0']);
  // Then T'(2/3) has 3t² = 2t, just like T(1) has t³ = t²: columns 1 and 2 of A agree, so A is
  // singular. By hand, row 4 = −(4/3)·row 1 + (4/3)·row 2 − (1/3)·row 3:
  // −(4/3)[0 0 0 1] + (4/3)[1 1 1 1] − (1/3)[0 0 1 0] = [4/3 4/3 1 0].
  await expect(page.locator('[data-matrix="M"]')).toHaveCount(0);
  await expect(page.locator('.cs-singular')).toContainText(
    "Constraint 4, Q'(2/3), is a combination of constraints 1, 2 and 3: row 4 = −(4/3)·row 1 + (4/3)·row 2 − (1/3)·row 3.",
  );
});

test('a t of your own is chosen and typed from the keyboard', async ({ page }) => {
  await openApp(page, HERMITE);
  await select(page, 4).focus();
  // One option down from Q'(1): "Q'(t), t typed…", which opens the t field with 1/4.
  await page.keyboard.press('ArrowDown');
  await expect(select(page, 4)).toHaveValue('d*');
  const t = page.getByLabel('t of constraint 4', { exact: true });
  await expect(t).toBeVisible();
  await expect(t).toBeFocused();
  await expect(t).toHaveValue('1/4');
  // T'(1/4) = [3/16 1/2 1 0].
  await expect
    .poll(async () => (await readMatrix(page, 'A'))[3])
    .toEqual(['\\frac{3}{16}', '\\frac{1}{2}', '1', '0']);

  // Type another t: 3/4 gives T'(3/4) = [27/16 3/2 1 0].
  await page.keyboard.press('Control+a');
  await page.keyboard.type('3/4');
  await expect
    .poll(async () => (await readMatrix(page, 'A'))[3])
    .toEqual(['\\frac{27}{16}', '\\frac{3}{2}', '1', '0']);
  await expect.poll(() => new URL(page.url()).searchParams.get('c')).toBe('v0,v1,d0,d3/4');
  expectIdentity(await productAM(page));
});

test('typing t passes through menu values without closing the field; bad t is refused', async ({
  page,
}) => {
  await openApp(page, 'scene=constraints&c=v0,v1,d0,d3/4');
  await expect(select(page, 4)).toHaveValue('d*');
  const t = page.getByLabel('t of constraint 4', { exact: true });
  await expect(t).toHaveValue('3/4');
  await t.focus();
  // Typing 1/2 passes through t = 1, a menu value: the field stays open until it is left.
  await page.keyboard.press('Control+a');
  await page.keyboard.type('1/2');
  await expect
    .poll(async () => (await readMatrix(page, 'A'))[3])
    .toEqual(['\\frac{3}{4}', '1', '1', '0']);
  await expect(t).toBeFocused();
  await expect(t).toHaveValue('1/2');
  // A t outside the segment is refused beside the field; the last good one stays.
  await page.keyboard.press('Control+a');
  await page.keyboard.type('2');
  await expect(t).toHaveAttribute('aria-invalid', 'true');
  await expect(page.locator('.cs-slot').nth(3).locator('.field-message')).toContainText(
    'Keeping t = 1/2',
  );
  expect((await readMatrix(page, 'A'))[3]).toEqual(['\\frac{3}{4}', '1', '1', '0']);
  // Leaving the field shows the menu's own entry for t = 1/2.
  await page.keyboard.press('Tab');
  await expect(select(page, 4)).toHaveValue('d1/2');
  await expect(t).toBeHidden();
});

test("the slide's row gives the slide's wrong inverse, with a way back to M_h", async ({
  page,
}) => {
  await openApp(page, HERMITE);
  await page.getByRole('button', { name: "The slide's row for Q'(0)" }).click();
  await expect.poll(() => readMatrix(page, 'A')).toEqual(A_SLIDE);
  expect(await readMatrix(page, 'M')).toEqual(M_SLIDE);
  await expect(select(page, 3)).toHaveValue('slide');
  const warning = page.getByRole('complementary', { name: 'Not the Hermite matrix.' });
  await expect(warning).toContainText('is not the Hermite basis matrix');
  await expect(page.locator('.cs-curve .curve-legend')).toContainText('real');
  await expect.poll(() => new URL(page.url()).searchParams.get('c')).toBe('v0,v1,slide,d1');

  await page.getByRole('button', { name: "Use the correct row T'(0) = [0 0 1 0]" }).click();
  await expect.poll(() => readMatrix(page, 'M')).toEqual(M_H);
  await expect(select(page, 3)).toHaveValue('d0');
});

test('dragging the geometry rows moves G: a point directly, a tangent tip as G/3', async ({
  page,
}) => {
  await openApp(page, HERMITE);
  const [p0, p1] = [await centre(handle(page, 'Q(0)')), await centre(handle(page, 'Q(1)'))];
  // Q(0) = (2, 4) and Q(1) = (7, 1): px per world unit.
  const scale = (p1.x - p0.x) / 5;
  expect(scale).toBeGreaterThan(10);
  expect((p1.y - p0.y) / 3).toBeCloseTo(scale, 0);

  // The tangent tip of Q'(0) sits at Q(0) + G3/3 = (2, 4) + (2, 0).
  const tip = await centre(handle(page, "Q'(0)"));
  expect(tip.x - p0.x).toBeCloseTo(2 * scale, 0);
  const [dx, dy] = [30, -45];
  await page.mouse.move(tip.x, tip.y);
  await page.mouse.down();
  await page.mouse.move(tip.x + dx, tip.y + dy, { steps: 6 });
  await page.mouse.up();
  // G3 = 3·(tip − Q(0)) = (6 + 3dx/s, 3·(−dy)/s).
  await expect
    .poll(async () => Number(await page.getByLabel('G3 y', { exact: true }).inputValue()))
    .toBeGreaterThan(1);
  const g3 = [
    Number(await page.getByLabel('G3 x', { exact: true }).inputValue()),
    Number(await page.getByLabel('G3 y', { exact: true }).inputValue()),
  ];
  expect(Math.abs(g3[0]! - (6 + (3 * dx) / scale))).toBeLessThan(0.15);
  expect(Math.abs(g3[1]! - (-3 * dy) / scale)).toBeLessThan(0.15);
  // Q(0) itself did not move, and neither did G1.
  await expect(page.getByLabel('G1 x', { exact: true })).toHaveValue('2');
  await expect(page.getByLabel('G1 y', { exact: true })).toHaveValue('4');

  // Typing moves the point handle exactly.
  await page.getByLabel('G2 x', { exact: true }).fill('8');
  await expect
    .poll(async () => (await centre(handle(page, 'Q(1)'))).x - p0.x)
    .toBeCloseTo(6 * scale, 0);
  await expect.poll(() => new URL(page.url()).searchParams.get('g')?.split(';')[1]).toBe('8,1');
});

test('malformed constraints fall back to the Hermite set with a polite message', async ({
  page,
}) => {
  await openApp(page, 'scene=constraints&c=v0,x7,d0');
  await expect(page.locator('.notice')).toHaveCount(1);
  await expect(page.locator('.notice')).toContainText('a cubic takes exactly 4 constraints');
  expect(await readMatrix(page, 'M')).toEqual(M_H);

  await openApp(page, 'scene=constraints&c=v0,v7,d0,d1&g=1,2;3');
  await expect(page.locator('.notice')).toHaveCount(2);
  await expect(page.locator('.notice').first()).toContainText('constraint 2 has t = 7');
  await expect(page.locator('.notice').nth(1)).toContainText('needs 4 points');
  expect(await readMatrix(page, 'A')).toEqual(A_H);
  await expect(page.getByLabel('G1 x', { exact: true })).toHaveValue('2');
});

test('a URL with a typed t and geometry restores exactly; Reset returns to the Hermite set', async ({
  page,
}) => {
  await openApp(page, 'scene=constraints&c=v0,d1/4,dd1/2,v1&g=0,0;1,2;3,-1;5,0');
  await expect(select(page, 2)).toHaveValue('d*');
  await expect(page.getByLabel('t of constraint 2', { exact: true })).toHaveValue('1/4');
  await expect(select(page, 3)).toHaveValue('dd1/2');
  expect(await readMatrix(page, 'A')).toEqual([
    ['0', '0', '0', '1'],
    ['\\frac{3}{16}', '\\frac{1}{2}', '1', '0'],
    ['3', '2', '0', '0'],
    ['1', '1', '1', '1'],
  ]);
  expectIdentity(await productAM(page));
  await expect(page.getByLabel('G2 y', { exact: true })).toHaveValue('2');
  await expect(page.getByLabel('G3 x', { exact: true })).toHaveValue('3');

  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(() => readMatrix(page, 'M')).toEqual(M_H);
  await expect(select(page, 2)).toHaveValue('v1');
  await expect(page.getByLabel('G3 x', { exact: true })).toHaveValue('6');
  await expect.poll(() => new URL(page.url()).searchParams.get('c')).toBe('v0,v1,d0,d1');
});

// A fresh context: this test switches the colour scheme, which the shared page must not keep.
freshTest(
  'the basis legend takes the colours of the scheme, as its curves do',
  async ({ page }) => {
    const b1 = page.locator('.cs-plot .legend-formula annotation').first();
    await openApp(page, 'scene=constraints');
    await expect(b1).toContainText(`\\textcolor{${GEOMETRY_COLORS[0]}}{B_{1}}`);
    await page.emulateMedia({ colorScheme: 'dark' });
    await expect(page.locator('html')).toHaveClass(/dark/);
    await expect(b1).toContainText(`\\textcolor{${DARK_GEOMETRY_COLORS[0]}}{B_{1}}`);
    await page.emulateMedia({ colorScheme: 'light' });
    await expect(b1).toContainText(`\\textcolor{${GEOMETRY_COLORS[0]}}{B_{1}}`);
  },
);
