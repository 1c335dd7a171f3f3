/**
 * Every kind of number field refuses what is not a finite number with a message beside it
 * (aria-invalid, aria-describedby), keeps the last good value — in the field after leaving
 * it, and in the matrices and the URL — and clamps huge magnitudes, saying so.
 */
import type { Locator, Page } from '@playwright/test';
import { expect, openApp, readMatrix, sharedPageTest as test } from './fixtures';

/** Text typed, and the reason the message must give (after "<label>: "). */
const REFUSED: readonly [string, string][] = [
  ['abc', '“abc” is not a number.'],
  ['NaN', '“NaN” is not a number.'],
  ['--3', '“--3” is not a number.'],
  ['1e999', 'That number is too large.'],
  ['Infinity', '“Infinity” is not a number.'],
  ['<img src=x onerror=window.__pwned=1>', '“<img src=x onerror=w” is not a number.'],
  ['', 'Enter a number.'],
];

/** The message element a field points at with aria-describedby. */
async function describedBy(page: Page, field: Locator): Promise<Locator> {
  const id = await field.getAttribute('aria-describedby');
  expect(id, 'aria-describedby').toBeTruthy();
  return page.locator(`[id="${id}"]`);
}

/**
 * Where the message stands: in the table's own row right under the field's row — below the
 * field, above the next row of fields, at the table's left — not at the foot of the table.
 */
async function sitsUnderField(field: Locator): Promise<void> {
  const where = await field.evaluate(
    (input, id) => {
      const m = document.getElementById(id)!.getBoundingClientRect();
      const row = input.closest('tr')!;
      const next = [...row.parentElement!.children]
        .slice([...row.parentElement!.children].indexOf(row) + 1)
        .find((tr) => tr.querySelector('input'));
      const table = row.closest('table')!.getBoundingClientRect();
      return {
        gap: m.top - row.getBoundingClientRect().bottom,
        beforeNext: next ? next.getBoundingClientRect().top - m.bottom : 0,
        indent: m.left - table.left,
        visible: m.height > 0 && m.width > 0,
      };
    },
    (await field.getAttribute('aria-describedby'))!,
  );
  expect(where.visible, 'the message is shown').toBe(true);
  expect(where.gap, 'px from the field’s row down to its message').toBeGreaterThanOrEqual(0);
  expect(where.gap, 'px from the field’s row down to its message').toBeLessThan(8);
  expect(where.beforeNext, 'the message comes before the next row').toBeGreaterThanOrEqual(0);
  expect(where.indent, 'px from the table’s left edge').toBeLessThan(12);
}

/**
 * Types each refused text into `field` (committing with Tab where the field reads on change)
 * and checks the message, the mark and that `state()` did not move; then a huge value.
 */
async function refusesAndClamps(
  page: Page,
  field: Locator,
  label: string,
  state: () => Promise<unknown>,
  commit: 'input' | 'change',
): Promise<void> {
  const message = await describedBy(page, field);
  const before = await state();
  const kept = await field.inputValue();
  for (const [text, why] of REFUSED) {
    await field.fill(text);
    if (commit === 'change') await field.press('Enter');
    await expect(message).toHaveText(`${label}: ${why} Keeping ${kept}.`);
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    expect(await state(), `${label} after ${text}`).toEqual(before);
  }
  await sitsUnderField(field);
  // Leaving the field shows the value in use again; the reason stays readable beside it.
  await field.blur();
  await expect(field).toHaveValue(kept);
  await expect(field).not.toHaveAttribute('aria-invalid');
  expect(await state()).toEqual(before);

  await field.fill('-1e9');
  if (commit === 'change') await field.press('Enter');
  await expect(message).toHaveText(`${label}: numbers are kept within ±1,000,000; using -1000000.`);
  await expect(field).not.toHaveAttribute('aria-invalid');
  await expect.poll(state).not.toEqual(before);
  await field.fill('2.5');
  if (commit === 'change') await field.press('Enter');
  await expect(message).toHaveText('');
  await field.blur();
  await expect(field).toHaveValue('2.5');
  expect(await page.evaluate(() => (window as { __pwned?: unknown }).__pwned)).toBeUndefined();
  expect(await page.locator('img[src="x"]').count()).toBe(0);
}

/**
 * A URL parameter, once the app has written the state into it. The app writes at most every
 * 250 ms, so a read first lets a write that is due land: a refused value must not be in it.
 */
const urlParam = (page: Page, key: string) => async (): Promise<string | null> => {
  const read = (): string | null => new URL(page.url()).searchParams.get(key);
  await expect.poll(read).not.toBeNull();
  await page.waitForTimeout(300);
  return read();
};

test('the lab’s geometry table: refused, kept, clamped — and G follows only good numbers', async ({
  page,
}) => {
  await openApp(page, 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25');
  const field = page.getByLabel('P2 x', { exact: true });
  await refusesAndClamps(page, field, 'P2 x', () => readMatrix(page, 'G'), 'input');
  expect((await readMatrix(page, 'G'))[1]).toEqual(['2.5', '3']);
  // Another basis relabels the fields, and the rule is the same.
  await page.getByLabel('Basis').selectOption('hermite');
  const r1 = page.getByLabel('R1 y', { exact: true });
  await r1.fill('1/0');
  await expect(await describedBy(page, r1)).toHaveText(
    /^R1 y: A fraction cannot have 0 below the line\. Keeping -?\d/,
  );
});

test('typing “abc” into P1 x: the reason right under P1’s row, one message at a time', async ({
  page,
}) => {
  await openApp(page, 'scene=hermite');
  const p1 = page.getByLabel('P1 x', { exact: true });
  const p1Message = await describedBy(page, p1);
  const c = await readMatrix(page, 'C');
  await p1.fill('abc');
  await expect(p1Message).toHaveText('P1 x: “abc” is not a number. Keeping 0.');
  await expect(p1).toHaveAttribute('aria-invalid', 'true');
  await expect(p1Message).toHaveAttribute('role', 'status');
  await sitsUnderField(p1);
  // The row is at the foot of the 800 px screen: the page makes room for the words.
  const box = (await p1Message.boundingBox())!;
  expect(box.y + box.height, 'the message’s foot, px').toBeLessThanOrEqual(800);
  expect(await readMatrix(page, 'C')).toEqual(c);
  // Another field's verdict is the newer one: P1's words go, R1's stand under R1.
  const r1 = page.getByLabel('R1 y', { exact: true });
  const r1Message = await describedBy(page, r1);
  expect(await r1.getAttribute('aria-describedby')).not.toBe(
    await p1.getAttribute('aria-describedby'),
  );
  await r1.fill('2,5x');
  await expect(r1Message).toHaveText('R1 y: “2.5x” is not a number. Keeping 6.');
  await expect(p1Message).toBeHidden();
  await sitsUnderField(r1);
  await r1.blur();
  await expect(r1).toHaveValue('6');
  await expect(r1Message).toBeVisible();
  expect(await readMatrix(page, 'C')).toEqual(c);
});

test('the cubic scene’s coefficient table: the same rule, and C keeps its numbers', async ({
  page,
}) => {
  await openApp(page, 'scene=cubic');
  const field = page.getByLabel('b y', { exact: true });
  await refusesAndClamps(page, field, 'b y', () => readMatrix(page, 'C'), 'input');
  expect((await readMatrix(page, 'C'))[1]![1]).toBe('2.5');
});

test('the constraints scene’s G rows and t fields refuse and keep the last good value', async ({
  page,
}) => {
  await openApp(page, 'scene=constraints');
  const g = page.getByLabel('G3 y', { exact: true });
  await refusesAndClamps(page, g, 'G3 y', urlParam(page, 'g'), 'input');

  // A typed t: refused with a reason, t stays, and M with it.
  await page.getByLabel('Constraint 2', { exact: true }).selectOption({ label: 'Q(t), t typed…' });
  const t = page.getByLabel('t of constraint 2');
  await expect(t).toBeFocused();
  const m = await readMatrix(page, 'M');
  const message = await describedBy(page, t);
  for (const bad of ['abc', 'NaN', '1e999', '--3']) {
    await t.fill(bad);
    await expect(message).toContainText('Constraint 2:');
    await expect(message).toContainText('Keeping t = 1/4.');
    await expect(t).toHaveAttribute('aria-invalid', 'true');
    expect(await readMatrix(page, 'M')).toEqual(m);
  }
  // As every number field: leaving it shows the t in use, the reason stays beside it…
  await t.blur();
  await expect(t).toHaveValue('1/4');
  await expect(t).not.toHaveAttribute('aria-invalid');
  await expect(message).toContainText('Keeping t = 1/4.');
  // …and Escape puts the t in use back and clears the reason.
  await t.fill('x');
  await expect(message).toContainText('is not a number');
  await t.press('Escape');
  await expect(t).toHaveValue('1/4');
  await expect(message).toHaveText('');
  expect(await readMatrix(page, 'M')).toEqual(m);
});

test('the spline’s duck table: refused on change, the duck stays; clamped far out', async ({
  page,
}) => {
  await openApp(page, 'scene=spline');
  await page.locator('details.all-ducks summary').click();
  const field = page.getByLabel('D3 y', { exact: true });
  await refusesAndClamps(page, field, 'D3 y', urlParam(page, 'p'), 'change');
});
