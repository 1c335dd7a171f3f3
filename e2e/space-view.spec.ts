/**
 * The 3D view (src/ui/parts/spaceView.ts), end to end, in the movement-paths scene: a drag in
 * the 3D view moves a point in the plane facing the viewer (it stays under the pointer and
 * keeps its depth), Shift-drag moves it along z, a drag in the top, front or side view moves it
 * in that view's plane with the others following, the nearest of two points under the pointer is
 * the one taken, orbiting leaves the geometry alone, and the keys move points along the view's
 * axes. Each handle's world point is read from its `data-world`, each view's camera from its
 * stage's `data-camera`, and checked against the projection computed here.
 */
import { readFileSync } from 'node:fs';
import type { Locator, Page } from '@playwright/test';
import { pixelsPerUnit, project } from '../src/render/camera3d';
import { gridStep } from '../src/render/camera';
import { LIGHT_THEME } from '../src/render/palette';
import { expect, openApp, settled, sharedPageTest as test } from './fixtures';
import type { Vec3, View } from './spaceViewPage';
import { camera, dragBy, onPage, stage } from './spaceViewPage';

test.describe.configure({ timeout: 60_000 });

const handle = (page: Page, view: View, label: string): Locator =>
  stage(page, view).locator(`[data-handle="${label}"]`);

async function world(page: Page, view: View, label: string): Promise<Vec3> {
  const text = await handle(page, view, label).getAttribute('data-world');
  if (!text) throw new Error(`no data-world on ${label} in ${view}`);
  return text.split(',').map(Number) as Vec3;
}

/** The drag's rounding: a hundredth of the grid step at that scale (the plane's rule). */
const quantum = (ppu: number): number => gridStep(ppu, 56 + LIGHT_THEME.fontSize * 2) / 100;

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];

/** A loop whose first two joints, P1 = (0, 0, 1) and P4 = (0, 0, 3), are one above the other. */
const STACKED = 'scene=paths&views=1&path=0,0,1,1,0,0;0,0,3,-1,0,0;3,3,2,0,1,0&steps=0';

test.describe('the 3D view', () => {
  test('a drag in the 3D view keeps the point under the pointer and at its depth; its handles come along', async ({
    page,
  }) => {
    await openApp(page, 'scene=paths&steps=0');
    const before = await world(page, 'main', 'P4');
    const p3 = await world(page, 'main', 'P3');
    const p5 = await world(page, 'main', 'P5');
    const cam = await camera(page, 'main');
    expect(cam.projection).toBe('perspective');
    const start = await onPage(page, 'main', before);
    await dragBy(page, start, 40, -30);
    const after = await world(page, 'main', 'P4');
    // Under the pointer: the new point is drawn where the pointer stopped, to the rounding.
    const ppu = pixelsPerUnit(cam, project(cam, before).depth);
    const seen = await onPage(page, 'main', after);
    const slack = 1 + 2 * quantum(ppu) * ppu;
    expect(Math.abs(seen.x - (start.x + 40))).toBeLessThan(slack);
    expect(Math.abs(seen.y - (start.y - 30))).toBeLessThan(slack);
    // In the plane facing the viewer: the depth is the one it had.
    expect(Math.abs(project(cam, after).depth - project(cam, before).depth)).toBeLessThan(
      2 * quantum(ppu),
    );
    expect(after).not.toEqual(before);
    // The joint carried its handles: P3 and P5 moved by the same vector, still mirrored (C1).
    const moved = sub(after, before);
    const p3After = await world(page, 'main', 'P3');
    const p5After = await world(page, 'main', 'P5');
    for (let i = 0; i < 3; i++) {
      expect(p3After[i]! - p3[i]!).toBeCloseTo(moved[i]!, 9);
      expect(p5After[i]! - p5[i]!).toBeCloseTo(moved[i]!, 9);
      expect(p5After[i]! - after[i]!).toBeCloseTo(after[i]! - p3After[i]!, 9);
    }
  });

  test('Shift-drag moves a point along z only, and so does a drag with “Drag: height”', async ({
    page,
  }) => {
    await openApp(page, 'scene=paths&steps=0');
    const before = await world(page, 'main', 'P7');
    const start = await onPage(page, 'main', before);
    await page.keyboard.down('Shift');
    await dragBy(page, start, 15, -40);
    await page.keyboard.up('Shift');
    const after = await world(page, 'main', 'P7');
    expect(after[0]).toBe(before[0]);
    expect(after[1]).toBe(before[1]);
    // Up the screen is up in z: about 40 px at the point's depth.
    const cam = await camera(page, 'main');
    const ppu = pixelsPerUnit(cam, project(cam, before).depth);
    expect(after[2] - before[2]).toBeGreaterThan((0.6 * 40) / ppu);
    expect(after[2] - before[2]).toBeLessThan((1.6 * 40) / ppu);
    // The bar's switch, for touch and pen: the same without a key.
    await page.locator('.space-height-mode').click();
    await expect(page.locator('.space-height-mode')).toHaveAttribute('aria-pressed', 'true');
    await dragBy(page, await onPage(page, 'main', after), -20, 30);
    const down = await world(page, 'main', 'P7');
    expect(down[0]).toBe(before[0]);
    expect(down[1]).toBe(before[1]);
    expect(down[2]).toBeLessThan(after[2]);
  });

  for (const [view, axes, hidden] of [
    ['top', [0, 1], 2],
    ['front', [0, 2], 1],
    ['side', [1, 2], 0],
  ] as const) {
    test(`a drag in the ${view} view moves the point in its plane; the other views follow`, async ({
      page,
    }) => {
      await openApp(page, 'scene=paths&views=1&steps=0');
      await expect(page.locator('.space-grid')).toHaveAttribute('data-views', 'four');
      const before = await world(page, view, 'P10');
      const cam = await camera(page, view);
      const ppu = pixelsPerUnit(cam);
      await dragBy(page, await onPage(page, view, before), 24, -18);
      const after = await world(page, view, 'P10');
      // Across the screen is the view's first axis, up its second; the third stays exactly.
      const q = quantum(ppu);
      expect(Math.abs(after[axes[0]] - (before[axes[0]] + 24 / ppu))).toBeLessThan(q + 1e-9);
      expect(Math.abs(after[axes[1]] - (before[axes[1]] + 18 / ppu))).toBeLessThan(q + 1e-9);
      expect(after[hidden]).toBe(before[hidden]);
      for (const other of ['main', 'top', 'front', 'side'] as const)
        expect(await world(page, other, 'P10'), other).toEqual(after);
    });
  }

  test('of two points under the pointer, the nearer one is taken', async ({ page }) => {
    await openApp(page, STACKED);
    const low = await world(page, 'top', 'P1');
    const high = await world(page, 'top', 'P4');
    // Seen from above they coincide; P4 (z = 3) is nearer the viewer, drawn on top, and taken.
    const a = await onPage(page, 'top', low);
    const b = await onPage(page, 'top', high);
    expect(Math.hypot(a.x - b.x, a.y - b.y)).toBeLessThan(0.5);
    await dragBy(page, a, 30, 0);
    expect(await world(page, 'top', 'P1')).toEqual(low);
    const moved = await world(page, 'top', 'P4');
    expect(moved[0]).toBeGreaterThan(high[0]);
    expect(moved[2]).toBe(3);
  });

  test('turning the view by the background or the keys leaves every point where it was', async ({
    page,
  }) => {
    await openApp(page, 'scene=paths&steps=0');
    const labels = await stage(page, 'main')
      .locator('[data-handle]')
      .evaluateAll((bs) => bs.map((b) => (b as HTMLElement).dataset.handle!));
    const points = async () => Promise.all(labels.map((l) => world(page, 'main', l)));
    const before = await points();
    // The scene writes its state into the URL a moment after it opens.
    await expect.poll(() => new URL(page.url()).searchParams.get('path')).not.toBeNull();
    const url = new URL(page.url()).searchParams.get('path');
    const cam = await camera(page, 'main');
    const box = (await stage(page, 'main').locator('canvas').boundingBox())!;
    // A corner of the ground, away from every point.
    await dragBy(page, { x: box.x + 24, y: box.y + 24 }, 100, 0);
    const turned = await camera(page, 'main');
    expect(turned.yaw).toBeCloseTo(cam.yaw - 100 * 0.008, 6);
    expect(turned.pitch).toBeCloseTo(cam.pitch, 9);
    expect(await points()).toEqual(before);
    // The focused view turns with the arrows, zooms with + and −, and 0 brings it back.
    await stage(page, 'main').focus();
    await page.keyboard.press('ArrowLeft');
    await settled(page);
    expect((await camera(page, 'main')).yaw).toBeCloseTo(turned.yaw + Math.PI / 12, 6);
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('+');
    await settled(page);
    const zoomed = await camera(page, 'main');
    expect(zoomed.pitch).toBeCloseTo(turned.pitch + Math.PI / 12, 6);
    expect(zoomed.distance).toBeCloseTo(turned.distance / 1.25, 6);
    await page.keyboard.press('0');
    await settled(page);
    const reset = await camera(page, 'main');
    expect(reset.yaw).toBeCloseTo(-Math.PI / 6, 9);
    expect(reset.pitch).toBeCloseTo(Math.PI / 6, 9);
    expect(await points()).toEqual(before);
    // Still the same scene (no arrow stepped the lecture) and the same path in the URL.
    await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'paths');
    expect(new URL(page.url()).searchParams.get('path')).toBe(url);
    // Orthographic keeps the view's angles.
    await page.locator('.space-projection').selectOption('orthographic');
    await settled(page);
    const ortho = await camera(page, 'main');
    expect(ortho.projection).toBe('orthographic');
    expect(ortho.yaw).toBeCloseTo(reset.yaw, 9);
    expect(await points()).toEqual(before);
  });

  test('arrows move a point along the view’s axes, Page Up / Page Down along the third, and say so', async ({
    page,
  }) => {
    await openApp(page, 'scene=paths&steps=0');
    const cam = await camera(page, 'main');
    // The standard view: from the front left, 30° up — screen right is +x, screen up is +z.
    expect(cam.yaw).toBeCloseTo(-Math.PI / 6, 9);
    const before = await world(page, 'main', 'P1');
    const step = gridStep(pixelsPerUnit(cam, project(cam, before).depth), 56 + 24) / 10;
    await handle(page, 'main', 'P1').focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('PageUp');
    await settled(page);
    const after = await world(page, 'main', 'P1');
    expect(after[0]).toBeCloseTo(before[0] + step, 9);
    expect(after[2]).toBeCloseTo(before[2] + step, 9);
    expect(after[1]).toBeCloseTo(before[1] + step, 9);
    // Page Up was the point's, not the lecture's.
    await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'paths');
    await page.keyboard.press('Shift+ArrowLeft');
    await settled(page);
    expect((await world(page, 'main', 'P1'))[0]).toBeCloseTo(after[0] - 10 * step, 9);
    const fmt = (v: number) => String(Math.round(v * 1000) / 1000);
    const now = await world(page, 'main', 'P1');
    await expect(page.locator('.paths-figure [aria-live="polite"]')).toHaveText(
      `P1 moved to (${now.map(fmt).join(', ')}); its handles came along.`,
    );
    // The text alternative gives every joint in three coordinates, and the view.
    await expect(page.locator('.space-description')).toContainText(
      'Seen perspective, from the front left, 30° above the ground.',
    );
    await expect(page.locator('.space-description')).toContainText(
      `P1 = (${now.map(fmt).join(', ')})`,
    );
    // In the top view the arrows are x and y, Page Up is z.
    await page.locator('.space-three-views').check();
    await settled(page);
    const top = await world(page, 'top', 'P4');
    const topCam = await camera(page, 'top');
    const topStep = gridStep(pixelsPerUnit(topCam), 56 + 24) / 10;
    await handle(page, 'top', 'P4').focus();
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('PageDown');
    await settled(page);
    const moved = await world(page, 'top', 'P4');
    expect(moved[0]).toBe(top[0]);
    expect(moved[1]).toBeCloseTo(top[1] + topStep, 9);
    expect(moved[2]).toBeCloseTo(top[2] - topStep, 9);
  });

  test('Escape during a drag puts the point back, and Undo takes back a drag', async ({ page }) => {
    await openApp(page, 'scene=paths&steps=0');
    const before = await world(page, 'main', 'P2');
    const start = await onPage(page, 'main', before);
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    await page.mouse.move(start.x + 30, start.y + 10, { steps: 4 });
    await settled(page);
    expect(await world(page, 'main', 'P2')).not.toEqual(before);
    await page.keyboard.press('Escape');
    await page.mouse.up();
    await settled(page);
    expect(await world(page, 'main', 'P2')).toEqual(before);
    await dragBy(page, start, 30, 10);
    expect(await world(page, 'main', 'P2')).not.toEqual(before);
    await page.locator('.history-button.undo').click();
    await settled(page);
    expect(await world(page, 'main', 'P2')).toEqual(before);
  });

  test('the SVG export holds every view as it is turned now (the PNG is drawn by the same code)', async ({
    page,
  }) => {
    await openApp(page, 'scene=paths&views=1');
    const curveIn = async (): Promise<{ parts: number; curve: string[] }> => {
      const [download] = await Promise.all([
        page.waitForEvent('download'),
        page.locator('[data-export="svg"]').click(),
      ]);
      const svg = readFileSync((await download.path())!, 'utf8');
      return page.evaluate(
        ([text, ink]) => {
          const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
          const parts = [...doc.querySelectorAll('g.figure-part')];
          // In each picture, the path drawn in the curve's ink: the loop in that projection.
          const curve = parts.map(
            (g) =>
              [...g.querySelectorAll(`path[stroke="${ink}"]`)]
                .map((p) => p.getAttribute('d') ?? '')
                .sort((a, b) => b.length - a.length)[0] ?? '',
          );
          return { parts: parts.length, curve };
        },
        [svg, LIGHT_THEME.curve] as const,
      );
    };
    const before = await curveIn();
    // The 3D view, the three draughtsman's views and the speed plot.
    expect(before.parts).toBe(5);
    const drawn = before.curve.filter((d) => d.length > 500);
    expect(drawn).toHaveLength(4);
    const box = (await stage(page, 'main').locator('canvas').boundingBox())!;
    await dragBy(page, { x: box.x + 20, y: box.y + 20 }, 80, 30);
    const after = await curveIn();
    // Only the 3D view's picture turned with it.
    const changed = after.curve.map((d, i) => d !== before.curve[i]);
    expect(changed.filter(Boolean)).toHaveLength(1);
  });

  test('the keyboard help says how to move and turn in 3D', async ({ page }) => {
    await openApp(page, 'scene=paths');
    await page.locator('body').press('?');
    const help = page.locator('dialog.help-dialog');
    await expect(help).toContainText('Shift-drag a point: up and down (z)');
    await expect(help).toContainText('Page Up / Page Down: along the third');
    await page.keyboard.press('Escape');
    // And the view's own switch says it too.
    await expect(page.locator('.space-height-mode')).toHaveAttribute('title', /Shift-drag/);
  });
});
