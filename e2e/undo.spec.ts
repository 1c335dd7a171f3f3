/**
 * Undo and redo (src/ui/kit/undo.ts): one step per drag, typed value and Reset; Ctrl+Z and
 * Ctrl+Shift+Z, and the toolbar's buttons named by the step they take; every view (the
 * matrices, the table, the URL) follows; a polite status says what was undone.
 */
import type { Locator, Page } from '@playwright/test';
import { expect, openApp, readMatrix, settled, sharedPageTest } from './fixtures';

type Cells = string[][];

const handle = (page: Page, name: string, within = '.scene-host'): Locator =>
  page.locator(`${within} [data-handle="${name}"]`).first();
const undoButton = (page: Page): Locator => page.locator('.history-button.undo');
const redoButton = (page: Page): Locator => page.locator('.history-button.redo');
const status = (page: Page): Locator => page.locator('.history-controls [role="status"]');

async function centre(locator: Locator): Promise<{ x: number; y: number }> {
  const box = await locator.boundingBox();
  if (!box) throw new Error('element has no box');
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** Drags a handle by (dx, dy) CSS px with the mouse, in several moves (one gesture). */
async function drag(
  page: Page,
  name: string,
  dx: number,
  dy: number,
  within?: string,
): Promise<void> {
  const start = await centre(handle(page, name, within));
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  await page.mouse.move(start.x + dx, start.y + dy, { steps: 8 });
  await page.mouse.up();
  await settled(page);
}

/** A parameter of the URL now. */
const param = (page: Page, name: string): string | null =>
  new URL(page.url()).searchParams.get(name);

/**
 * A parameter of the URL once the scene's and the app's delayed writes are done (the
 * continuity scene waits 200 ms, the app throttles to one write per 250 ms).
 */
async function urlParam(page: Page, name: string): Promise<string | null> {
  await page.waitForTimeout(700);
  return param(page, name);
}

const HERMITE_DEFAULT: Cells = [
  ['0', '0'],
  ['4', '0'],
  ['3', '6'],
  ['3', '-6'],
];

sharedPageTest(
  'hermite: a drag, a typed value and Reset are three steps; Ctrl+Z, Ctrl+Shift+Z and the buttons walk them',
  async ({ page }) => {
    await openApp(page, 'scene=hermite');
    await expect(undoButton(page)).toHaveAttribute('aria-disabled', 'true');
    await expect(redoButton(page)).toHaveAttribute('aria-disabled', 'true');
    expect(await readMatrix(page, 'G')).toEqual(HERMITE_DEFAULT);

    // Step 1: drag P4 (one step, however many moves).
    await drag(page, 'P4', 40, -30);
    const dragged = await readMatrix(page, 'G');
    expect(dragged[1], 'P4 moved').not.toEqual(['4', '0']);
    expect([dragged[0], dragged[2], dragged[3]]).toEqual([
      HERMITE_DEFAULT[0],
      HERMITE_DEFAULT[2],
      HERMITE_DEFAULT[3],
    ]);
    await expect(undoButton(page)).toHaveAttribute('aria-label', 'Undo: move P4');
    await expect(undoButton(page)).toHaveAttribute('aria-disabled', 'false');

    // Step 2: type into P1 x, keystroke by keystroke; it commits when the field is left.
    const p1x = page.getByLabel('P1 x', { exact: true });
    await p1x.click();
    await p1x.press('Control+a');
    await p1x.pressSequentially('1.25');
    await expect.poll(async () => (await readMatrix(page, 'G'))[0]).toEqual(['1.25', '0']);
    const typed = await readMatrix(page, 'G');

    // Step 3: Reset (its click commits the typing first).
    await page.getByRole('button', { name: 'Reset', exact: true }).click();
    await expect.poll(() => readMatrix(page, 'G')).toEqual(HERMITE_DEFAULT);
    await expect(undoButton(page)).toHaveAttribute('aria-label', 'Undo: reset');

    // Ctrl+Z three times: the typed state, the dragged state, the start.
    await page.keyboard.press('Control+z');
    await expect.poll(() => readMatrix(page, 'G')).toEqual(typed);
    await expect(status(page)).toHaveText('Undone: reset.');
    await expect(undoButton(page)).toHaveAttribute('aria-label', 'Undo: set P1 x to 1.25');
    await expect(redoButton(page)).toHaveAttribute('aria-label', 'Redo: reset');
    // The table and the URL follow too.
    await expect(p1x).toHaveValue('1.25');
    await expect.poll(() => param(page, 'g')).toBe(typed.map((r) => r.join(',')).join(';'));

    await page.keyboard.press('Control+z');
    await expect.poll(() => readMatrix(page, 'G')).toEqual(dragged);
    await expect(status(page)).toHaveText('Undone: set P1 x to 1.25.');
    await expect(p1x).toHaveValue('0');

    await page.keyboard.press('Control+z');
    await expect.poll(() => readMatrix(page, 'G')).toEqual(HERMITE_DEFAULT);
    await expect(status(page)).toHaveText('Undone: move P4.');
    await expect(undoButton(page)).toHaveAttribute('aria-disabled', 'true');
    await expect(undoButton(page)).toHaveAttribute('aria-label', 'Undo');
    await expect.poll(() => param(page, 'g')).toBe('0,0;4,0;3,6;3,-6');

    // A fourth Ctrl+Z has nothing to undo and changes nothing.
    await page.keyboard.press('Control+z');
    await settled(page);
    expect(await readMatrix(page, 'G')).toEqual(HERMITE_DEFAULT);

    // Ctrl+Shift+Z redoes the drag; the Redo button the typing and the Reset.
    await page.keyboard.press('Control+Shift+z');
    await expect.poll(() => readMatrix(page, 'G')).toEqual(dragged);
    await expect(status(page)).toHaveText('Redone: move P4.');
    await redoButton(page).click();
    await expect.poll(() => readMatrix(page, 'G')).toEqual(typed);
    await redoButton(page).click();
    await expect.poll(() => readMatrix(page, 'G')).toEqual(HERMITE_DEFAULT);
    await expect(redoButton(page)).toHaveAttribute('aria-disabled', 'true');
    // The Redo button keeps the focus, though it has nothing left to redo.
    await expect(redoButton(page)).toBeFocused();

    // The Undo button walks back as Ctrl+Z did; Ctrl+Y redoes.
    await undoButton(page).click();
    await expect.poll(() => readMatrix(page, 'G')).toEqual(typed);
    await undoButton(page).click();
    await expect.poll(() => readMatrix(page, 'G')).toEqual(dragged);
    await page.keyboard.press('Control+y');
    await expect.poll(() => readMatrix(page, 'G')).toEqual(typed);

    // A new change clears what was left to redo.
    await drag(page, 'R1', -20, 20);
    await expect(redoButton(page)).toHaveAttribute('aria-disabled', 'true');
    await expect(undoButton(page)).toHaveAttribute('aria-label', 'Undo: move R1');
  },
);

/** Every handle's accessible name, which carries its position: the figure's state, read out. */
const handleNames = (page: Page): Promise<string[]> =>
  page
    .locator('.scene-host .handle')
    .evaluateAll((els) => els.map((el) => el.getAttribute('aria-label') ?? ''));

/** Each scene with handles: one handle to drag, and the URL parameter holding what it moves. */
const SCENES: readonly { scene: string; handle: string; within?: string; url: string }[] = [
  { scene: 'spline', handle: 'D3', url: 'p' },
  { scene: 'representations', handle: 'P', url: 'probe' },
  { scene: 'cubic', handle: 'd', url: 'C' },
  { scene: 'constraints', handle: 'Q(1)', url: 'g' },
  { scene: 'blending', handle: 'P2', within: '[data-figure="bezier"]', url: 'g' },
  { scene: 'continuity', handle: 'P2', url: 'g' },
  { scene: 'bezier', handle: 'P3', url: 'g' },
  { scene: 'lab', handle: 'P2', url: 'g' },
];

for (const { scene, handle: name, within, url } of SCENES) {
  sharedPageTest(
    `${scene}: a drag is one step; Ctrl+Z puts it back exactly, Redo moves it again`,
    async ({ page }) => {
      await openApp(page, `scene=${scene}`);
      const before = await handleNames(page);
      const urlBefore = await urlParam(page, url);
      await expect(undoButton(page)).toHaveAttribute('aria-disabled', 'true');

      await drag(page, name, 30, -25, within);
      const after = await handleNames(page);
      expect(after, 'the drag moved something').not.toEqual(before);
      // Written once the handle is let go and the page is idle: later under load.
      await expect.poll(() => param(page, url)).not.toBe(urlBefore);
      const urlAfter = await urlParam(page, url);
      await expect(undoButton(page)).toHaveAttribute('aria-label', `Undo: move ${name}`);

      await page.keyboard.press('Control+z');
      await expect.poll(() => handleNames(page)).toEqual(before);
      await expect.poll(() => param(page, url)).toBe(urlBefore);
      await expect(undoButton(page)).toHaveAttribute('aria-disabled', 'true');
      await expect(status(page)).toHaveText(`Undone: move ${name}.`);

      await redoButton(page).click();
      await expect.poll(() => handleNames(page)).toEqual(after);
      await expect.poll(() => param(page, url)).toBe(urlAfter);
      await expect(redoButton(page)).toHaveAttribute('aria-disabled', 'true');
    },
  );
}

sharedPageTest(
  'lab: a run of arrow presses on one handle is one step; Escape mid-drag makes none; t is not a step',
  async ({ page }) => {
    await openApp(page, 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25');
    const start = await readMatrix(page, 'G');

    // Moving t (slider) changes no geometry: nothing to undo.
    await page.getByRole('slider', { name: 't', exact: true }).fill('0.6');
    await settled(page);
    await expect(undoButton(page)).toHaveAttribute('aria-disabled', 'true');

    // Four presses in a row: one step, undone at once even before the pause ends it.
    await handle(page, 'P2').focus();
    for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowRight');
    await settled(page);
    const moved = await readMatrix(page, 'G');
    expect(Number(moved[1]![0])).toBeGreaterThan(1);
    await page.keyboard.press('Control+z');
    await expect.poll(() => readMatrix(page, 'G')).toEqual(start);
    await expect(status(page)).toHaveText('Undone: move P2.');
    // t stays where it was put: it is not in the history.
    expect((await readMatrix(page, 'T'))[0]![2]).toBe('0.6');
    await page.keyboard.press('Control+Shift+z');
    await expect.poll(() => readMatrix(page, 'G')).toEqual(moved);

    // After a pause, the next presses are a step of their own.
    await page.waitForTimeout(1000);
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowUp');
    await settled(page);
    const up = await readMatrix(page, 'G');
    await page.waitForTimeout(1000);
    await expect(undoButton(page)).toHaveAttribute('aria-label', 'Undo: move P2');
    await page.keyboard.press('Control+z');
    await expect.poll(() => readMatrix(page, 'G')).toEqual(moved);
    await redoButton(page).click();
    await expect.poll(() => readMatrix(page, 'G')).toEqual(up);

    // A drag put back with Escape changed nothing: no step, and Redo is still empty.
    const p3 = await centre(handle(page, 'P3'));
    await page.mouse.move(p3.x, p3.y);
    await page.mouse.down();
    await page.mouse.move(p3.x + 40, p3.y + 30, { steps: 5 });
    await page.keyboard.press('Escape');
    await page.mouse.up();
    await settled(page);
    expect(await readMatrix(page, 'G')).toEqual(up);
    await page.keyboard.press('Control+z');
    await expect.poll(() => readMatrix(page, 'G')).toEqual(moved);
  },
);

sharedPageTest(
  'lab: a basis switch is one step, undone with the shape and the basis menu',
  async ({ page }) => {
    await openApp(page, 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25');
    const start = await readMatrix(page, 'G');
    await page.getByLabel('Basis').selectOption('catmull-rom');
    await expect.poll(() => readMatrix(page, 'G')).not.toEqual(start);
    await expect(undoButton(page)).toHaveAttribute('aria-label', 'Undo: switch to Catmull-Rom');
    await undoButton(page).click();
    await expect.poll(() => readMatrix(page, 'G')).toEqual(start);
    await expect(page.getByLabel('Basis')).toHaveValue('bezier');
    await expect.poll(() => param(page, 'basis')).toBe('bezier');
  },
);

sharedPageTest(
  'in a text field Ctrl+Z is the browser’s own text undo, not the scene’s',
  async ({ page }) => {
    await openApp(page, 'scene=hermite');
    await drag(page, 'P4', 30, 20);
    const dragged = await readMatrix(page, 'G');
    const field = page.getByLabel('R1 y', { exact: true });
    await field.click();
    await field.press('End');
    await field.pressSequentially('5');
    await expect.poll(async () => (await readMatrix(page, 'G'))[2]).toEqual(['3', '65']);
    await field.press('Control+z');
    // The field's typing is taken back (and with it R1 y); the drag is not undone.
    await expect(field).toHaveValue('6');
    await expect.poll(() => readMatrix(page, 'G')).toEqual(dragged);
    await expect(undoButton(page)).toHaveAttribute('aria-label', 'Undo: move P4');
    await expect(redoButton(page)).toHaveAttribute('aria-disabled', 'true');
  },
);

sharedPageTest('continuity: a change of level is one step', async ({ page }) => {
  await openApp(page, 'scene=continuity');
  const before = await handleNames(page);
  await page.getByRole('radio', { name: 'C1', exact: true }).check();
  await expect.poll(() => handleNames(page)).not.toEqual(before);
  await expect(undoButton(page)).toHaveAttribute('aria-label', 'Undo: hold C1');
  await page.keyboard.press('Control+z');
  await expect(page.getByRole('radio', { name: 'C0', exact: true })).toBeChecked();
  await expect.poll(() => handleNames(page)).toEqual(before);
  await expect.poll(() => param(page, 'level')).toBe('C0');
});

sharedPageTest('spline: adding a duck is one step', async ({ page }) => {
  await openApp(page, 'scene=spline');
  const before = await handleNames(page);
  await expect(page.locator('.duck-count')).toHaveText('6 ducks');
  await page.getByRole('button', { name: '+ Add duck' }).click();
  await expect(page.locator('.duck-count')).toHaveText('7 ducks');
  await expect(undoButton(page)).toHaveAttribute('aria-label', 'Undo: add a duck');
  await undoButton(page).click();
  await expect(page.locator('.duck-count')).toHaveText('6 ducks');
  expect(await handleNames(page)).toEqual(before);
});

sharedPageTest('bernstein: a change of degree is one step', async ({ page }) => {
  await openApp(page, 'scene=bernstein');
  await page.getByRole('button', { name: 'Raise the degree' }).click();
  await page.getByRole('button', { name: 'Raise the degree' }).click();
  await expect(page.locator('.degree-value')).toHaveText('n = 6');
  await expect(undoButton(page)).toHaveAttribute('aria-label', 'Undo: set the degree to 6');
  await page.keyboard.press('Control+z');
  await expect(page.locator('.degree-value')).toHaveText('n = 5');
  await page.keyboard.press('Control+z');
  await expect(page.locator('.degree-value')).toHaveText('n = 4');
  await expect.poll(() => param(page, 'n')).toBe('4');
});

sharedPageTest(
  'an embedded figure (embed.html, a <curves-figure>) has its own Undo and Redo, and Ctrl+Z inside it',
  async ({ page }) => {
    await page.goto('./embed.html?scene=hermite&g=0,0;4,0;3,6;3,-6&t=0.3');
    await page.waitForSelector('html[data-ready="true"]');
    const figure = page.locator('curves-figure');
    const start = await readMatrix(page, 'G', 'curves-figure');
    const p4 = await centre(figure.locator('[data-handle="P4"]'));
    await page.mouse.move(p4.x, p4.y);
    await page.mouse.down();
    await page.mouse.move(p4.x + 30, p4.y - 20, { steps: 6 });
    await page.mouse.up();
    await expect.poll(() => readMatrix(page, 'G', 'curves-figure')).not.toEqual(start);
    const moved = await readMatrix(page, 'G', 'curves-figure');
    const undo = figure.locator('.history-button.undo');
    await expect(undo).toHaveAttribute('aria-label', 'Undo: move P4');

    // The focus is on the handle, inside the figure: Ctrl+Z undoes there.
    await page.keyboard.press('Control+z');
    await expect.poll(() => readMatrix(page, 'G', 'curves-figure')).toEqual(start);
    await expect.poll(() => figure.getAttribute('g')).toBe('0,0;4,0;3,6;3,-6');
    await figure.locator('.history-button.redo').click();
    await expect.poll(() => readMatrix(page, 'G', 'curves-figure')).toEqual(moved);
    await expect(undo).toHaveAttribute('aria-label', 'Undo: move P4');
  },
);
