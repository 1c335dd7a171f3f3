/**
 * Reference screenshots of the lab (desktop, phone, projector) and of every scene (desktop,
 * projector), taken after the fonts are ready. They are made on this machine kind, one set for
 * Debian's chromium-headless-shell and one for its chromium (their text sits a subpixel
 * apart), and compared in CI; after a deliberate visual change refresh both with
 * `npm run test:e2e -- screenshots --update-snapshots` (and again with
 * CHROMIUM_PATH=/usr/bin/chromium), and look at them before committing.
 */
import { expect, openApp, test } from './fixtures';
import { SCENE_ORDER } from './sceneOrder';

const LAB = 'scene=lab&basis=bezier&g=0,0;1,3;5,4;6,1&t=0.3';
/** The same curve in space (issue 18): the lab in 3D. */
const LAB_3D = 'scene=lab&dim=3&basis=bezier&g=0,0,0;1,3,2;5,4,4;6,1,1&t=0.3';

async function settle(page: import('@playwright/test').Page): Promise<void> {
  await page.evaluate(() => document.fonts.ready);
  // Two frames: the store's render and the canvases' resize redraw.
  await page.evaluate(
    () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
  );
}

test.describe('reference screenshots', () => {
  test('lab, desktop 1280×800', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 800 });
    await openApp(page, LAB);
    await settle(page);
    await expect(page).toHaveScreenshot('lab-desktop.png');
  });

  test('lab, Hermite, projector 1920×1080', async ({ page }) => {
    await page.addInitScript(() =>
      localStorage.setItem('curves-lab:settings', '{"projector":true}'),
    );
    await page.setViewportSize({ width: 1920, height: 1080 });
    await openApp(page, 'scene=lab&basis=hermite&g=0,0;6,1;3,9;3,-9&t=0.3');
    await settle(page);
    await expect(page).toHaveScreenshot('lab-projector.png');
  });

  test('lab in 3D, desktop 1280×800', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 800 });
    await openApp(page, LAB_3D);
    await settle(page);
    await expect(page).toHaveScreenshot('lab-3d-desktop.png');
  });

  test('lab in 3D, projector 1920×1080', async ({ page }) => {
    await page.addInitScript(() =>
      localStorage.setItem('curves-lab:settings', '{"projector":true}'),
    );
    await page.setViewportSize({ width: 1920, height: 1080 });
    await openApp(page, LAB_3D);
    await settle(page);
    await expect(page).toHaveScreenshot('lab-3d-projector.png');
  });
});

test.describe('reference screenshots on a phone', () => {
  test.use({
    viewport: { width: 390, height: 844 },
    deviceScaleFactor: 2,
    isMobile: true,
    hasTouch: true,
  });
  test('lab, phone 390×844', async ({ page }) => {
    await openApp(page, LAB);
    await settle(page);
    await expect(page).toHaveScreenshot('lab-phone.png', { fullPage: true });
  });
  test('lab in 3D, phone 390×844', async ({ page }) => {
    await openApp(page, LAB_3D);
    await settle(page);
    await expect(page).toHaveScreenshot('lab-3d-phone.png', { fullPage: true });
  });
});

/** Every scene in lecture order, opened at its default state by the arrow key, as in a lecture. */
const SCENES = SCENE_ORDER;

for (const setting of ['desktop', 'projector'] as const) {
  test(`every scene, ${setting}`, async ({ page }) => {
    // Eleven screenshots, each compared until stable: more than the default minute.
    test.setTimeout(180_000);
    const projector = setting === 'projector';
    await page.setViewportSize(
      projector ? { width: 1920, height: 1080 } : { width: 1280, height: 800 },
    );
    await page.addInitScript(
      (on) => localStorage.setItem('curves-lab:settings', JSON.stringify({ projector: on })),
      projector,
    );
    await openApp(page, `scene=${SCENES[0]}`);
    for (const [i, id] of SCENES.entries()) {
      if (i > 0) {
        await page.locator('body').press('ArrowRight');
        await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', id);
        await page.waitForSelector('html[data-ready="true"]');
      }
      await settle(page);
      await expect(page, `${id}, ${setting}`).toHaveScreenshot(`scene-${id}-${setting}.png`);
    }
  });
}
