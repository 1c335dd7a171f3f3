/**
 * The movement-paths scene, end to end: Play rides both darts — the constant-speed one's measured
 * speed stays put while the constant-dt one's changes, each matching the path computed here; a
 * URL is read back to the same path, time and toggles, and written again after a drag; bad URL
 * parts are refused politely; the Frenet panel gives the frame, or says why it has none.
 */
import type { Page } from '@playwright/test';
import { pathJet, spacePath } from '../src/math';
import { UNDEFINED_WHY } from '../src/math/frenet';
import type { Vec3 } from '../src/math';
import { defaultJoints, segmentsOf } from '../src/ui/scenes/paths/pathState';
import { expect, openApp, settled, sharedPageTest as test } from './fixtures';

test.describe.configure({ timeout: 60_000 });

const RIDE_SECONDS = 12;

async function speeds(page: Page): Promise<{ dt: number; speed: number; at: number }> {
  return page.evaluate(() => {
    const read = (mode: string) =>
      Number(
        document.querySelector<HTMLElement>(`.paths-speed-row[data-ride="${mode}"]`)!.dataset.speed,
      );
    return {
      dt: read('constant-dt'),
      speed: read('constant-speed'),
      at: Number(document.querySelector<HTMLElement>('.paths-time-value')!.dataset.at),
    };
  });
}

const worldOf = async (page: Page, label: string): Promise<Vec3> =>
  (await page
    .locator(`.space-stage[data-view="main"] [data-handle="${label}"]`)
    .getAttribute('data-world'))!
    .split(',')
    .map(Number) as unknown as Vec3;

test.describe('the movement-paths scene', () => {
  test('Play: the constant-speed dart keeps its speed, the constant-dt dart’s follows n·|Q′(u)|', async ({
    page,
  }) => {
    await openApp(page, 'scene=paths');
    const path = spacePath(segmentsOf(defaultJoints()));
    const n = path.segments.length;
    await page.locator('.toolbar .play').click();
    await expect(page.locator('.toolbar .play')).toHaveAttribute('aria-pressed', 'true');
    const seen: { dt: number; speed: number; at: number }[] = [];
    for (let i = 0; i < 12; i++) {
      await page.waitForTimeout(120);
      seen.push(await speeds(page));
    }
    await page.locator('.toolbar .play').click();
    // The ride moved on (about 1.4 s of the 12 s loop).
    const ats = seen.map((s) => s.at);
    expect(Math.max(...ats) - Math.min(...ats)).toBeGreaterThan(0.05);
    // Constant speed: the loop's length over its time, to a millionth, all along.
    for (const s of seen)
      expect(Math.abs(s.speed / (path.length / RIDE_SECONDS) - 1)).toBeLessThan(1e-6);
    // Constant dt: n·|Q'(u)| / T at u = n·φ, and it changes over the ride.
    for (const s of seen) {
      const v = pathJet(path, n * s.at).velocity;
      const expected = (n * Math.hypot(...v)) / RIDE_SECONDS;
      expect(Math.abs(s.dt - expected) / expected).toBeLessThan(1e-3);
    }
    const dts = seen.map((s) => s.dt);
    expect((Math.max(...dts) - Math.min(...dts)) / Math.min(...dts)).toBeGreaterThan(0.05);
  });

  test('a URL is read back: the path, the time, the frame, the beads and the three views', async ({
    page,
  }) => {
    const path = '0,0,1,1,1,0;4,0,2,0,2,1;2,4,3,-2,0,0';
    await openApp(page, `scene=paths&path=${path}&at=0.5&frame=1&steps=0&views=1`);
    await expect(page.locator('.notice')).toHaveCount(0);
    expect(await worldOf(page, 'P1')).toEqual([0, 0, 1]);
    expect(await worldOf(page, 'P2')).toEqual([1, 1, 1]);
    expect(await worldOf(page, 'P3')).toEqual([4, -2, 1]);
    expect(await worldOf(page, 'P4')).toEqual([4, 0, 2]);
    expect(await worldOf(page, 'P9')).toEqual([-1, -1, 1]);
    await expect(page.locator('.paths-time-value')).toHaveText('6.0 s');
    await expect(page.locator('.paths-frame')).toBeVisible();
    await expect(page.locator('.space-grid')).toHaveAttribute('data-views', 'four');
    await expect(page.locator('.space-three-views')).toBeChecked();
    await expect(page.locator('.toolbar .check input').first()).not.toBeChecked();
    // The app's URL says the same.
    await expect.poll(() => new URL(page.url()).searchParams.get('path')).toBe(path);
    // A drag changes the path in the URL, with the handle's mirror (C1) in it.
    const p5 = page.locator('.space-stage[data-view="top"] [data-handle="P5"]');
    const box = (await p5.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 20, box.y + box.height / 2, { steps: 4 });
    await page.mouse.up();
    await settled(page);
    const moved = await worldOf(page, 'P5');
    const joint = await worldOf(page, 'P4');
    await expect
      .poll(() => new URL(page.url()).searchParams.get('path')?.split(';')[1])
      .toBe(
        [...joint, ...moved.map((m, i) => m - joint[i]!)]
          .map((v) => String(Math.round(v * 1e9) / 1e9))
          .join(','),
      );
    expect((await worldOf(page, 'P3')).map((v, i) => 2 * joint[i]! - v)).toEqual(moved);
  });

  test('bad parts of a URL are refused politely, and the rest still applies', async ({ page }) => {
    await openApp(page, 'scene=paths&path=1,2,3&at=7&frame=yes&views=1');
    const notices = page.locator('.notice');
    await expect(notices).toHaveCount(3);
    await expect(notices.nth(0)).toContainText('path=“1,2,3” was ignored');
    await expect(notices.nth(1)).toContainText('at=“7” was ignored');
    await expect(notices.nth(2)).toContainText('frame=“yes” was ignored');
    // Defaults for the refused parts; views=1 still holds.
    expect(await worldOf(page, 'P1')).toEqual(defaultJoints()[0]!.point);
    await expect(page.locator('.space-grid')).toHaveAttribute('data-views', 'four');
    await expect(page.locator('.paths-frame')).toBeHidden();
  });

  test('the Frenet frame: T, N, B and κ where they exist, and why not where the path runs straight', async ({
    page,
  }) => {
    await openApp(page, 'scene=paths&frame=1');
    const frame = page.locator('.paths-frame');
    await expect(frame.locator('dd').nth(0)).toHaveText(/^\(-?[\d.]+, -?[\d.]+, -?[\d.]+\)$/);
    await expect(frame.locator('dd').nth(3)).toContainText('radius');
    await expect(frame.locator('.paths-frame-why')).toBeHidden();
    // A straight first segment: (0,0,1) (1,0,1) (3,0,1) (4,0,1).
    await openApp(page, 'scene=paths&frame=1&at=0.1&path=0,0,1,1,0,0;4,0,1,1,0,0;2,3,1,-1,0,0');
    await expect(frame.locator('.paths-frame-why')).toHaveText(UNDEFINED_WHY['zero-curvature']);
    await expect(frame.locator('dd').nth(1)).toHaveText('undefined here');
    await expect(frame.locator('dd').nth(0)).toHaveText('(1, 0, 0)');
    // Unchecked, the panel goes.
    await page.getByRole('checkbox', { name: 'Frenet frame' }).uncheck();
    await expect(frame).toBeHidden();
  });
});
