import { expect, openApp, readMatrix, test } from './fixtures';

test('the app loads and shows the Hermite basis matrix computed by the math core', async ({
  page,
}) => {
  await openApp(page, 'scene=lab&basis=hermite');
  const m = page.locator('[data-matrix="M"]');
  await expect(m.locator('.katex-html')).toBeVisible();
  // M_h of the lecture, derived from Q(0), Q(1), Q'(0), Q'(1) — not typed in anywhere.
  expect(await readMatrix(page, 'M')).toEqual([
    ['2', '-2', '1', '1'],
    ['-3', '3', '-2', '-1'],
    ['0', '0', '1', '0'],
    ['1', '0', '0', '0'],
  ]);
  // The MathML copy is kept for screen readers.
  await expect(m.locator('math')).toHaveCount(1);
});
