/**
 * The first paint is the header (issue 20: first contentful paint). index.html carries a copy
 * of the app's header (scripts/header-shell.mjs), painted as soon as the page's stylesheet is
 * in, in the look the app will give the page (dark, projector, paper: the async scene preload
 * script, mostly before that paint; a dark system's from the stylesheet alone); the app
 * replaces it with its live header, box for box the same.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, test } from './fixtures';

test.use({ serviceWorkers: 'block' });

/** The page as it paints before the app has run: its entry never arrives. */
async function withoutTheApp(page: Page, query: string): Promise<void> {
  await page.route(/\/assets\/index-[\w-]+\.js$/, (route) =>
    route.fulfill({ contentType: 'text/javascript', body: '// held back' }),
  );
  await page.goto(`./?${query}`);
  await expect(page.locator('.app-header[data-shell]')).toBeAttached();
}

/** Where each visible part of the header is, and how big. */
function headerBoxes(page: Page): Promise<string[]> {
  return page.locator('.app-header *').evaluateAll((els) =>
    els
      .map((el) => ({ el, r: el.getBoundingClientRect() }))
      .filter(({ r }) => r.width > 0 && r.height > 0)
      .map(({ el, r }) => `${el.tagName}.${el.className} ${r.x},${r.y} ${r.width}×${r.height}`),
  );
}

test('before the app runs, the page shows its header, inert, naming no scene', async ({ page }) => {
  await withoutTheApp(page, 'scene=lab');
  const shell = page.locator('.app-header[data-shell]');
  await expect(shell).toBeVisible();
  await expect(shell.locator('.brand')).toHaveText('Curves Lab');
  await expect(shell).toHaveAttribute('inert', '');
  // Inert: none of its controls takes the focus.
  const focusable = await shell
    .locator('a, button, select')
    .evaluateAll((els) =>
      els.filter(
        (el) => (el as HTMLElement).focus() === undefined && document.activeElement === el,
      ),
    );
  expect(focusable).toHaveLength(0);
  expect(await shell.locator('a, button, select').count()).toBeGreaterThan(10);
  // It names no scene: its menu shows an empty first option (the page is every URL's).
  await expect(shell.locator('.scene-select')).toHaveValue('');
  await expect(shell.locator('.scene-select option').first()).toHaveText('');
  // Its exports look as the live header's do while a scene loads.
  expect(
    await shell
      .locator('[data-export]')
      .evaluateAll((els) => els.map((el) => el.getAttribute('aria-disabled'))),
  ).toEqual(Array(7).fill('true'));
});

for (const size of [
  { name: 'desktop', width: 1280, height: 800 },
  { name: 'phone', width: 390, height: 844 },
]) {
  test(`${size.name}: the app's live header takes the shell's place box for box`, async ({
    page,
  }) => {
    await page.setViewportSize(size);
    await withoutTheApp(page, 'scene=bezier');
    const shell = await headerBoxes(page);
    expect(shell.length).toBeGreaterThan(size.name === 'phone' ? 5 : 15);
    await page.unrouteAll();
    await openApp(page, 'scene=bezier');
    await expect(page.locator('.app-header')).toHaveCount(1);
    await expect(page.locator('[data-shell]')).toHaveCount(0);
    expect(await headerBoxes(page)).toEqual(shell);
    await expect(page.locator('.scene-select')).toHaveValue('bezier');
  });
}

test('the shell paints in the look the app will give the page: dark, projected', async ({
  page,
}) => {
  await page.emulateMedia({ colorScheme: 'dark' });
  await page.addInitScript(() =>
    localStorage.setItem('curves-lab:settings', JSON.stringify({ projector: true })),
  );
  await withoutTheApp(page, 'scene=lab');
  await expect(page.locator('html')).toHaveClass(/\bdark\b/);
  await expect(page.locator('html')).toHaveClass(/\bprojector\b/);
  // The header's colours: its panel, its border, an unpressed chip's border and text (the
  // projector's own colours in dark, which the shell's dark rule must not override).
  const headerColours = (): Promise<string[]> =>
    page.evaluate(() => {
      const header = getComputedStyle(document.querySelector('.app-header')!);
      const chip = getComputedStyle(
        document.querySelector('.app-header [aria-label="Keyboard help"]')!,
      );
      return [header.backgroundColor, header.borderBottomColor, chip.borderColor, chip.color];
    });
  const shellColours = await headerColours();
  const shellFont = await page.locator('.brand').evaluate((el) => getComputedStyle(el).fontSize);
  const projectorLook = (): Promise<string[]> =>
    page.locator('.app-header .chip[aria-pressed]').evaluate((el) => {
      const style = getComputedStyle(el);
      return [style.backgroundColor, style.borderColor, style.color];
    });
  const shellProjector = await projectorLook();
  await page.unrouteAll();
  await openApp(page, 'scene=lab');
  expect(await headerColours()).toEqual(shellColours);
  // projector dark's line colour, #4a5461, not dark's #2a313a.
  expect(shellColours[1]).toBe('rgb(74, 84, 97)');
  expect(await page.locator('.brand').evaluate((el) => getComputedStyle(el).fontSize)).toBe(
    shellFont,
  );
  // The Projector button is shown pressed from the first paint.
  await expect(page.locator('.app-header .chip[aria-pressed]')).toHaveAttribute(
    'aria-pressed',
    'true',
  );
  expect(await projectorLook()).toEqual(shellProjector);
});

test('on a dark system the shell is dark before any script has run', async ({ page }) => {
  await page.emulateMedia({ colorScheme: 'dark' });
  // Neither the preload script (which sets the document's classes) nor the entry comes.
  await page.route(/\/assets\/scenePreload-[\w-]+\.js$/, (route) =>
    route.fulfill({ contentType: 'text/javascript', body: '// held back' }),
  );
  await withoutTheApp(page, 'scene=lab');
  await expect(page.locator('html')).not.toHaveClass(/\bdark\b/);
  const colours = (): Promise<string[]> =>
    page.evaluate(() => {
      const header = document.querySelector('.app-header')!;
      const brand = document.querySelector('.brand')!;
      return [
        getComputedStyle(header).backgroundColor,
        getComputedStyle(brand).color,
        getComputedStyle(document.body).backgroundColor,
      ];
    });
  const shell = await colours();
  await page.unrouteAll();
  await openApp(page, 'scene=lab');
  await expect(page.locator('html')).toHaveClass(/\bdark\b/);
  expect(await colours()).toEqual(shell);
  // And dark it is: the panel's colour of :root.dark, not the light one.
  expect(shell[0]).toBe('rgb(21, 25, 31)');
});

test('paper shows no header, before the app runs or after', async ({ page }) => {
  await withoutTheApp(page, 'scene=lab&view=print');
  await expect(page.locator('html')).toHaveClass(/\bpaper-view\b/);
  await expect(page.locator('.app-header')).toBeHidden();
  await page.unrouteAll();
  await openApp(page, 'scene=lab&view=print');
  await expect(page.locator('.app-header')).toHaveCount(0);
});
