/**
 * Each scene keeps its last state for as long as the tab is open: stepping away in a lecture
 * (keys, clicker, the scene menu, the contents, the summary's links) and back finds the curve
 * as it was left, and the URL shows it. Reset resets, and that is then what is kept. A new tab
 * starts afresh; what the memory holds is checked like a URL; the embed never reads it.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, readNumbers, sharedPageTest, storageThrows, test } from './fixtures';

const HERMITE_G = [
  [0, 0],
  [4, 0],
  [3, 6],
  [3, -6],
];

const at = (page: Page, id: string) =>
  expect(page.locator('.scene-host')).toHaveAttribute('data-scene', id);

/** Keys on the page itself, as a clicker sends them: no control keeps the focus. */
async function press(page: Page, key: string): Promise<void> {
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press(key);
}

/** Drags P4 of the Hermite scene 40 px left and 50 px up; returns G as the page then shows it. */
async function dragP4(page: Page): Promise<number[][]> {
  const box = (await page.locator('[data-handle="P4"]').boundingBox())!;
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x - 40, y - 50, { steps: 5 });
  await page.mouse.up();
  await expect.poll(async () => (await readNumbers(page, 'G'))[1]).not.toEqual([4, 0]);
  return readNumbers(page, 'G');
}

/** G as the URL writes it: `x1,y1;…`. */
const gParam = (g: number[][]): string => g.map((r) => r.join(',')).join(';');

sharedPageTest(
  'hermite: a dragged P4 is there after → then ←, the menu, the contents and the summary; Reset resets',
  async ({ page }) => {
    test.setTimeout(90_000);
    await openApp(page, 'scene=hermite');
    expect(await readNumbers(page, 'G')).toEqual(HERMITE_G);
    const dragged = await dragP4(page);
    expect(dragged[0]).toEqual([0, 0]);
    expect(dragged[1]![0]).toBeLessThan(4);
    expect(dragged[1]![1]).toBeGreaterThan(0);
    // t too: a large step on the focused slider.
    await page.locator('.t-control input.t-slider').focus();
    await page.keyboard.press('PageUp');
    const t = await page.locator('.t-control input.t-slider').inputValue();
    expect(Number(t)).toBeGreaterThan(0);
    // Recorded (a frame later, as every change): a step within that frame would not see it.
    await expect.poll(() => new URL(page.url()).searchParams.get('t')).toBe(t);

    const expectKept = async (how: string): Promise<void> => {
      await at(page, 'hermite');
      await expect.poll(() => readNumbers(page, 'G'), { message: how }).toEqual(dragged);
      await expect(page.locator('.t-control input.t-slider'), how).toHaveValue(t);
      const url = new URL(page.url()).searchParams;
      expect(url.get('g'), how).toBe(gParam(dragged));
      expect(url.get('t'), how).toBe(t);
      await expect(page.locator('.notices .notice'), how).toHaveCount(0);
    };

    // By keys (and the clicker's Page Down / Page Up).
    await press(page, 'ArrowRight');
    await at(page, 'blending');
    await press(page, 'ArrowLeft');
    await expectKept('→ then ←');
    await press(page, 'PageUp');
    await at(page, 'constraints');
    await press(page, 'PageDown');
    await expectKept('Page Up then Page Down');

    // By the scene menu.
    await page.locator('.scene-select').selectOption('lab');
    await at(page, 'lab');
    await page.locator('.scene-select').selectOption('hermite');
    await expectKept('the scene menu');

    // By the contents' card, and by the summary's link.
    await page.locator('.scene-select').selectOption('');
    await at(page, 'contents');
    await page.locator('.card[data-scene="hermite"]').click();
    await expectKept('the contents');
    await page.locator('.scene-select').selectOption('summary');
    await at(page, 'summary');
    await page
      .getByRole('link', { name: 'The meaning of basis matrix and geometry vector' })
      .click();
    await expectKept('the summary');

    // A reload keeps the tab's memory as well as the URL.
    await page.reload();
    await page.waitForSelector('html[data-ready="true"]');
    await press(page, 'ArrowRight');
    await at(page, 'blending');
    await press(page, 'ArrowLeft');
    await expectKept('after a reload');

    // Reset: the defaults, and they are what is kept from now on.
    await page.getByRole('button', { name: 'Reset' }).click();
    await expect.poll(() => readNumbers(page, 'G')).toEqual(HERMITE_G);
    await press(page, 'ArrowRight');
    await at(page, 'blending');
    await press(page, 'ArrowLeft');
    await at(page, 'hermite');
    await expect.poll(() => readNumbers(page, 'G')).toEqual(HERMITE_G);
    expect(new URL(page.url()).searchParams.get('g')).toBe(gParam(HERMITE_G));

    // The browser's Back still walks the history, each entry with its own state.
    await page.goBack();
    await at(page, 'blending');
  },
);

sharedPageTest(
  'every scene keeps its own state: the lab, continuity and the Bernstein scene',
  async ({ page }) => {
    await openApp(page, 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25');
    await page.locator('#lab-basis').selectOption('hermite');
    await expect.poll(() => new URL(page.url()).searchParams.get('basis')).toBe('hermite');
    await page.locator('.scene-select').selectOption('continuity');
    await at(page, 'continuity');
    await page.getByRole('radio', { name: 'C2', exact: true }).check();
    await expect.poll(() => new URL(page.url()).searchParams.get('level')).toBe('C2');
    const chain = new URL(page.url()).searchParams.get('g');
    await page.locator('.scene-select').selectOption('bernstein');
    await page.locator('#bern-degree').fill('6');
    await expect(page.locator('.degree-value')).toHaveText('n = 6');

    await page.locator('.scene-select').selectOption('lab');
    await at(page, 'lab');
    await expect(page.locator('#lab-basis')).toHaveValue('hermite');
    // The same arch, now as P1, P4, R1, R4.
    await expect.poll(async () => (await readNumbers(page, 'G'))[1]).toEqual([5, 0]);
    await page.locator('.scene-select').selectOption('continuity');
    await expect(page.getByRole('radio', { name: 'C2', exact: true })).toBeChecked();
    expect(new URL(page.url()).searchParams.get('g')).toBe(chain);
    await page.locator('.scene-select').selectOption('bernstein');
    await expect(page.locator('.degree-value')).toHaveText('n = 6');
  },
);

test('a new tab starts afresh; the embed never reads the app’s memory', async ({ page }) => {
  await openApp(page, 'scene=hermite');
  const dragged = await dragP4(page);
  await press(page, 'ArrowRight');
  await press(page, 'ArrowLeft');
  await expect.poll(() => readNumbers(page, 'G')).toEqual(dragged);

  const other = await page.context().newPage();
  await openApp(other, 'scene=blending');
  await press(other, 'ArrowLeft');
  await at(other, 'hermite');
  await expect.poll(() => readNumbers(other, 'G')).toEqual(HERMITE_G);
  await other.close();

  // The iframe embed on the app's own origin, in the tab that remembers the dragged curve.
  await page.goto('./embed.html?scene=hermite');
  await page.waitForSelector('html[data-ready="true"]');
  expect(await readNumbers(page, 'G')).toEqual(HERMITE_G);
});

test('what the memory holds is read like a URL: garbage is dropped politely, bad values named', async ({
  page,
}) => {
  await openApp(page, 'scene=blending');
  const KEY = 'curves-lab:scene:hermite';
  for (const garbage of [
    '{',
    '[1,2]',
    '{"g":7}',
    '"g=1"',
    'null',
    `{"pad":"${'x'.repeat(200_000)}"}`,
  ]) {
    await page.evaluate(([k, v]) => sessionStorage.setItem(k!, v!), [KEY, garbage]);
    await press(page, 'ArrowLeft');
    await at(page, 'hermite');
    await expect(page.locator('.notices .notice')).toHaveText([
      /^The state this tab remembered for the Hermite curves scene was unreadable, so it opens as new\./,
    ]);
    expect(await readNumbers(page, 'G'), garbage.slice(0, 12)).toEqual(HERMITE_G);
    expect(await page.evaluate((k) => sessionStorage.getItem(k), KEY)).toBe('{}');
    await press(page, 'ArrowRight');
    await at(page, 'blending');
  }
  // Well-formed but wrong: the scene's own message, as for the same URL; the rest applies.
  await page.evaluate((k) => sessionStorage.setItem(k, '{"g":"1,2;oops","t":"0.75"}'), KEY);
  await press(page, 'ArrowLeft');
  await at(page, 'hermite');
  await expect(page.locator('.notices .notice')).toHaveCount(1);
  await expect(page.locator('.notices .notice')).toContainText('g=“1,2;oops” was ignored');
  expect(await readNumbers(page, 'G')).toEqual(HERMITE_G);
  await expect(page.locator('.t-control input.t-slider')).toHaveValue('0.75');
  // Not kept: coming back again opens the scene without repeating the complaint.
  await press(page, 'ArrowRight');
  await press(page, 'ArrowLeft');
  await at(page, 'hermite');
  await expect(page.locator('.notices .notice')).toHaveCount(0);
});

test('storage that throws, as in a sandboxed frame: the lecture steps on, without a memory', async ({
  page,
}) => {
  await storageThrows(page, 'sessionStorage');
  await openApp(page, 'scene=hermite');
  await dragP4(page);
  await press(page, 'ArrowRight');
  await at(page, 'blending');
  await press(page, 'ArrowLeft');
  await at(page, 'hermite');
  await expect.poll(() => readNumbers(page, 'G')).toEqual(HERMITE_G);
});
