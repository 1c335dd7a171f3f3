/** Lecture mode: the scenes in the lecture's order, by keyboard and clicker, with the URL following. */
import { expect, openApp, sharedPageTest, test } from './fixtures';
import { SCENE_ORDER } from './sceneOrder';

const ORDER = SCENE_ORDER;

const sceneOf = (page: import('@playwright/test').Page) =>
  page.locator('.scene-host').getAttribute('data-scene');

sharedPageTest(
  'arrow keys walk through every scene in lecture order and back',
  async ({ page }) => {
    test.setTimeout(120_000);
    await openApp(page);
    expect(await sceneOf(page)).toBe('contents');
    for (const id of ORDER) {
      await page.locator('body').press('ArrowRight');
      await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', id);
      expect(new URL(page.url()).searchParams.get('scene')).toBe(id);
      // Move focus off any control the scene focused, as a clicker user never clicks.
      await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    }
    // At the end, further steps stay on the last scene.
    await page.locator('body').press('ArrowRight');
    await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'lab');
    for (const id of [...ORDER].reverse().slice(1)) {
      await page.locator('body').press('ArrowLeft');
      await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', id);
      await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    }
    await page.locator('body').press('ArrowLeft');
    await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'contents');
  },
);

test('a presentation clicker (Page Down / Page Up) steps even while a control has focus', async ({
  page,
}) => {
  await openApp(page, 'scene=hermite');
  // A control point (a slider would take Page Down as its large step: t-keys.spec.ts).
  await page.locator('[data-handle="R1"]').focus();
  await page.keyboard.press('PageDown');
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'blending');
  await page.keyboard.press('PageUp');
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'hermite');
  // The browser's back button returns along the same path.
  await page.goBack();
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'blending');
});

sharedPageTest(
  'arrow keys on a control point move the point, not the lecture',
  async ({ page }) => {
    await openApp(page, 'scene=lab');
    await page.locator('[data-handle="P1"]').focus();
    await page.keyboard.press('ArrowRight');
    await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'lab');
    await expect(page.getByLabel('P1 x', { exact: true })).not.toHaveValue('0');
  },
);

test('? opens the keyboard help; the projector setting persists across a reload', async ({
  page,
}) => {
  await openApp(page, 'scene=lab');
  await page.locator('body').press('?');
  await expect(page.getByRole('dialog', { name: 'Keyboard' })).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(page.getByRole('dialog', { name: 'Keyboard' })).toBeHidden();
  await page.getByRole('button', { name: 'Projector' }).click();
  await expect(page.locator('html')).toHaveClass(/projector/);
  const projectorSize = await page.evaluate(() =>
    parseFloat(getComputedStyle(document.documentElement).fontSize),
  );
  await page.reload();
  await page.waitForSelector('html[data-ready="true"]');
  await expect(page.locator('html')).toHaveClass(/projector/);
  await expect(page.getByRole('button', { name: 'Projector' })).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  expect(projectorSize).toBeGreaterThan(15); // 19 px against 15 px without it
});

sharedPageTest(
  'the table of contents lists every scene with a preview, and a card opens its scene',
  async ({ page }) => {
    await openApp(page);
    const ids = await page
      .locator('.card')
      .evaluateAll((cards) => cards.map((c) => c.getAttribute('data-scene')));
    expect(ids).toEqual(ORDER);
    // Each preview was drawn (a blank canvas would be one colour).
    const drawn = await page.locator('.card canvas').evaluateAll((canvases) =>
      canvases.map((c) => {
        const ctx = (c as HTMLCanvasElement).getContext('2d')!;
        const data = ctx.getImageData(
          0,
          0,
          (c as HTMLCanvasElement).width,
          (c as HTMLCanvasElement).height,
        ).data;
        let ink = 0;
        for (let i = 3; i < data.length; i += 4) if (data[i]! > 0) ink++;
        return ink;
      }),
    );
    for (const ink of drawn) expect(ink).toBeGreaterThan(200);
    await page.locator('.card[data-scene="bezier"]').click();
    await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'bezier');
  },
);
