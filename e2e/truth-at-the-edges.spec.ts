/**
 * Truth at the edges: the continuity badges, the plots' labels, the joint table and the note
 * agree with each other and do not change when the same chain is moved a million units; a
 * sentence that compares a number with 0 prints the digits that show its sign; a link
 * restores the state it was made from, digit for digit.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, sharedPageTest as test } from './fixtures';

const badge = (page: Page, level: string) =>
  page.locator(`.continuity-badges .badge[data-level="${level}"]`);

/** The chain of the URL `g` moved by (dx, dy), every row a point (Bezier). */
function moved(g: string, d: number): string {
  return g
    .split('|')
    .map((segment) =>
      segment
        .split(';')
        .map((p) => {
          const [x, y] = p.split(',').map(Number) as [number, number];
          return `${x + d},${y + d}`;
        })
        .join(';'),
    )
    .join('|');
}

async function verdicts(page: Page): Promise<Record<string, string>> {
  const holds: Record<string, string> = {};
  for (const level of ['C0', 'G1', 'C1', 'G2', 'C2']) {
    holds[level] = (await badge(page, level).getAttribute('data-holds')) ?? '';
  }
  holds.plots = (await page.locator('.continuity-plot-stage').getAttribute('data-verdicts')) ?? '';
  holds.velocityGap = await page.locator('[data-joint-gap="velocity"]').innerText();
  return holds;
}

test('a velocity gap of 0.003: G1 and C1 fail at the origin and 999990 away, as the Q′ plot says', async ({
  page,
}) => {
  const g = '0,0;1,2;3,2;4,0|4,0;5.001,-2;7,-1;8,0';
  const seen: Record<string, string>[] = [];
  for (const d of [0, 999990]) {
    await openApp(page, `scene=continuity&level=C0&basis=bezier&g=${moved(g, d)}`);
    await expect(badge(page, 'C1')).toHaveAttribute('data-holds', 'false');
    seen.push(await verdicts(page));
  }
  expect(seen[1]).toEqual(seen[0]);
  expect(seen[0]).toMatchObject({ C0: 'true', G1: 'false', C1: 'false' });
  expect(seen[0]!.plots).toContain('Q′(t), |Q′|: ✗ jumps at t = 1');
  expect(seen[0]!.plots).toContain('Q(t): ✓ continuous');
  expect(seen[0]!.velocityGap).toMatch(/^0\.003 \(/);
});

test('holding G2 keeps segment 2 its own speed, near and far', async ({ page }) => {
  const g = '0,0;1,2;3,2;4,0|4.5,0;5,-2;7,-1;8,0';
  const seen: Record<string, string>[] = [];
  for (const d of [0, 999990]) {
    await openApp(page, `scene=continuity&level=G2&basis=bezier&g=${moved(g, d)}`);
    await expect(badge(page, 'G2')).toHaveAttribute('data-holds', 'true');
    seen.push(await verdicts(page));
  }
  expect(seen[0]).toMatchObject({ G1: 'true', G2: 'true', C1: 'false', C2: 'false' });
  expect(seen[1]).toEqual(seen[0]);
});

test('velocities (3000, 0) and (−3, −3000) far out: no note of zero velocity', async ({ page }) => {
  await openApp(
    page,
    'scene=continuity&level=none&basis=bezier&g=996000,0;997000,500;999000,0;1000000,0|1000000,0;999999,-1000;998000,-500;996000,0',
  );
  await expect(page.locator('[data-joint-value="velocity-end"]')).toHaveText('(3000, 0)');
  await expect(page.locator('[data-joint-value="velocity-start"]')).toHaveText('(-3, -3000)');
  await expect(page.locator('[data-joint-note]')).toBeHidden();
  await expect(badge(page, 'G1')).toHaveAttribute('data-holds', 'false');
});

test('a gap of 1.5e-8: badges and plots agree, and the link keeps every digit', async ({
  page,
}) => {
  const g = '0,0;1,2;3,2;4,0|4,0;5.000000005,-2;7,-1;8,0';
  await openApp(page, `scene=continuity&level=none&basis=bezier&g=${g}&t=0.5`);
  const first = await verdicts(page);
  // 1.5e-8 against a joint 4.5 wide is 3e-9 of it: below τ·W₁, so no jump anywhere.
  expect(first).toMatchObject({ C1: 'true', C2: 'false' });
  expect(first.plots).toContain('Q′(t), |Q′|: ✓ continuous');
  expect(first.velocityGap).toBe('0');
  // The scene writes its URL again: the same digits come back.
  await page.getByRole('radio', { name: /C0/ }).first().check();
  await expect.poll(() => new URL(page.url()).searchParams.get('level')).toBe('C0');
  expect(new URL(page.url()).searchParams.get('g')).toContain('5.000000005');
});

test('sentences print the digits that show the sign they state', async ({ page }) => {
  await openApp(page, 'scene=representations&c=2.0001');
  await expect(page.locator('[data-explicit="count"]')).toHaveText('0');
  await expect(page.locator('[data-explicit="c"]').first()).toHaveText('2.0001');
  await expect(page.locator('.repr-panel, main').first()).toContainText(
    '4 − x² = -0.0004 is negative',
  );
  await openApp(page, 'scene=representations&probe=2.0001,0');
  await expect(page.locator('[data-implicit="at"]')).toHaveText('(2.0001, 0)');
  await expect(page.locator('[data-implicit="value"]')).toHaveText('0.0004');
  await expect(page.locator('[data-implicit="side"]')).toContainText('> 0: P is outside');
  await openApp(page, 'scene=representations&probe=1.9999,0');
  await expect(page.locator('[data-implicit="at"]')).toHaveText('(1.9999, 0)');
  await expect(page.locator('[data-implicit="value"]')).toHaveText('-0.0004');
  await expect(page.locator('[data-implicit="side"]')).toContainText('< 0: P is inside');
  // No sentence anywhere on the page compares a printed 0 with 0.
  await expect(page.locator('main')).not.toContainText(/= 0 [<>] 0|\b0 is negative/);
});
