/**
 * Corrupt saved settings are discarded with a polite message and the app opens normally;
 * storage that throws (a sandboxed frame) costs only the remembering, never an error.
 */
import { expect, openApp, storageThrows, test } from './fixtures';

const KEY = 'curves-lab:settings';
const RESET = 'Saved display settings were unreadable and have been reset.';

const GARBAGE: readonly string[] = [
  '{',
  '<script>window.__pwned=1</script>',
  '{"projector":"yes"}',
  '[true]',
  'null',
  `{"projector":true,"pad":"${'x'.repeat(50_000)}"}`,
];

test('garbage in localStorage: discarded with a message, defaults used, nothing logged', async ({
  page,
}) => {
  // The first value is there before any script of the page runs.
  await page.addInitScript(
    ([key, value]) => {
      if (!sessionStorage.getItem('seeded')) {
        sessionStorage.setItem('seeded', '1');
        localStorage.setItem(key!, value!);
      }
    },
    [KEY, GARBAGE[0]!],
  );
  for (const [i, value] of GARBAGE.entries()) {
    if (i > 0) await page.evaluate(([key, v]) => localStorage.setItem(key!, v!), [KEY, value]);
    await openApp(page, 'scene=lab');
    const notices = page.locator('.notices .notice');
    await expect(notices).toHaveCount(1);
    await expect(notices).toHaveText(new RegExp(`^${RESET}`));
    expect(await page.evaluate((key) => localStorage.getItem(key), KEY), value).toBeNull();
    await expect(page.locator('html')).not.toHaveClass(/projector/);
    // The scene itself opened as usual.
    await expect(page.locator('[data-matrix="G"]')).toHaveCount(1);
  }
  expect(await page.evaluate(() => (window as { __pwned?: unknown }).__pwned)).toBeUndefined();

  // Saved again in good order, read back without a word.
  await page.keyboard.press('p');
  await expect(page.locator('html')).toHaveClass(/projector/);
  expect(await page.evaluate((key) => localStorage.getItem(key), KEY)).toBe('{"projector":true}');
  await openApp(page, 'scene=lab');
  await expect(page.locator('html')).toHaveClass(/projector/);
  await expect(page.locator('.notices .notice')).toHaveCount(0);
});

test('storage that throws, as in a sandboxed iframe: a polite note, and projector mode still works', async ({
  page,
}) => {
  await storageThrows(page, 'localStorage');
  await openApp(page, 'scene=lab');
  const notices = page.locator('.notices[role="status"] .notice');
  await expect(notices).toHaveCount(1);
  await expect(notices).toContainText('projector mode will not be remembered');
  await page.keyboard.press('p');
  await expect(page.locator('html')).toHaveClass(/projector/);
  await page.keyboard.press('p');
  await expect(page.locator('html')).not.toHaveClass(/projector/);
});
