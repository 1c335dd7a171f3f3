/**
 * The 3D view (src/ui/parts/spaceView.ts) as a test reaches it on the page: its stages, each
 * view's camera from its stage's `data-camera`, where a world point is drawn, and a drag.
 */
import type { Locator, Page } from '@playwright/test';
import type { OrbitCamera } from '../src/render/camera3d';
import { project } from '../src/render/camera3d';
import { expect, settled } from './fixtures';

export type Vec3 = [number, number, number];
export type View = 'main' | 'top' | 'front' | 'side';

export const stage = (page: Page, view: View): Locator =>
  page.locator(`.space-stage[data-view="${view}"]`);

/** The camera a view was last drawn with (a view just shown is waited for: its first frame). */
export async function camera(page: Page, view: View): Promise<OrbitCamera> {
  await expect(stage(page, view)).toHaveAttribute('data-camera', /./);
  const text = await stage(page, view).getAttribute('data-camera');
  if (!text) throw new Error(`no camera on the ${view} view`);
  return JSON.parse(text) as OrbitCamera;
}

/** Where a world point is drawn, in page px. */
export async function onPage(page: Page, view: View, p: Vec3): Promise<{ x: number; y: number }> {
  const cam = await camera(page, view);
  const box = await stage(page, view).locator('canvas').boundingBox();
  if (!box) throw new Error('no canvas box');
  const at = project(cam, p);
  return { x: box.x + at.x, y: box.y + at.y };
}

/** A mouse drag by (dx, dy) px in eight moves, and the frame after it. */
export async function dragBy(page: Page, from: { x: number; y: number }, dx: number, dy: number) {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(from.x + (dx * i) / 8, from.y + (dy * i) / 8);
  await page.mouse.up();
  await settled(page);
}

/**
 * Presses the mouse on `handle`'s button in the 3D view and holds it: the button, its
 * coordinates before (`data-world`) and where the mouse went down, for a drag to go on from.
 */
export async function holdHandle(page: Page, handle: string) {
  const grip = stage(page, 'main').locator(`[data-handle="${handle}"]`);
  const before = await grip.getAttribute('data-world');
  const box = await grip.boundingBox();
  if (!box) throw new Error(`no ${handle} in the 3D view`);
  const from = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  return { grip, before, from };
}
