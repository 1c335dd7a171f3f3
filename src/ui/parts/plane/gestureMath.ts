/**
 * The arithmetic of a plane's gestures, apart from the events: where a dragged handle may go,
 * how a drag and an arrow key round the point, how far a wheel notch zooms. Pure, so Node
 * tests it (tests/ui/planeGestures.test.ts).
 */
import type { Vec2 } from '../../../math';
import type { Camera } from '../../../render/camera';
import { screenToWorld } from '../../../render/camera';

/** A box in a plane's CSS px: left, top, right, bottom. */
export type Reach = [number, number, number, number];

/** A rectangle as the page lays it out (a DOMRect's fields), in viewport px. */
export interface Box {
  readonly left: number;
  readonly top: number;
  readonly right: number;
  readonly bottom: number;
  readonly width: number;
  readonly height: number;
}

/** How far inside the visible canvas a dragged (or key-moved) handle's centre stays (CSS px). */
export const DRAG_MARGIN = 12;

/**
 * Where a dragged handle may go, in the plane's px: the canvas `rect`, cut to the part inside
 * the window of `viewWidth` × `viewHeight` (a figure scrolled half off the page keeps its points
 * on the half one can see), `DRAG_MARGIN` inside. A canvas hardly on screen at all keeps the
 * whole canvas.
 */
export function reachOf(
  rect: Pick<Box, 'left' | 'top' | 'width' | 'height'>,
  viewWidth: number,
  viewHeight: number,
): Reach {
  const box: Reach = [
    Math.max(0, -rect.left),
    Math.max(0, -rect.top),
    Math.min(rect.width, viewWidth - rect.left),
    Math.min(rect.height, viewHeight - rect.top),
  ];
  const m = DRAG_MARGIN;
  const usable = (b: Reach): boolean => b[2] - b[0] > 2 * m && b[3] - b[1] > 2 * m;
  const [x0, y0, x1, y1] = usable(box) ? box : [0, 0, rect.width, rect.height];
  return [x0 + m, y0 + m, Math.max(x0 + m, x1 - m), Math.max(y0 + m, y1 - m)];
}

/**
 * The "Fit view" chip as a place no handle may be left, in the plane's px (the plane's corner
 * at `origin`): the chip half a handle (`half`) larger on every side, and a label's height more
 * below it. None when the chip is not laid out.
 */
export function chipZone(chip: Box, origin: Vec2, half: number): Reach | undefined {
  const [left, top] = origin;
  return chip.width > 0
    ? [
        chip.left - left - half,
        chip.top - top - half,
        chip.right - left + half,
        chip.bottom - top + 2 * half,
      ]
    : undefined;
}

/**
 * Where a handle dragged to (x, y) stays: on the visible canvas, however far the pointer goes
 * (a point let go past the edge, or above the page's top, would be out of reach until "Fit
 * view"); pushed into the chip's corner, beside it or under it, where it can be picked up.
 */
export function clampDrag(x: number, y: number, reach: Reach, chip?: Reach): Vec2 {
  const [x0, y0, x1, y1] = reach;
  let cx = Math.min(x1, Math.max(x0, x));
  let cy = Math.min(y1, Math.max(y0, y));
  if (chip && cx > chip[0] && cx < chip[2] && cy > chip[1] && cy < chip[3]) {
    if (cx - chip[0] < chip[3] - cy) cx = chip[0];
    else cy = chip[3];
  }
  return [cx, cy];
}

/** From the pointer at (x, y) to the handle's centre `at` (where it was grabbed); 0 if unknown. */
export function grabOffset(at: Vec2 | undefined, x: number, y: number): Vec2 {
  return at && Number.isFinite(at[0]) && Number.isFinite(at[1]) ? [at[0] - x, at[1] - y] : [0, 0];
}

/** `value` to a multiple of `quantum`, so numbers stay short. */
export function roundTo(value: number, quantum: number): number {
  const r = Math.round(value / quantum) * quantum;
  // Strip binary noise (0.30000000000000004) so the URL and inputs read cleanly.
  return Number(r.toPrecision(12)) || 0;
}

/**
 * The world point of a handle dragged to screen (x, y), to a hundredth of the grid's `spacing`
 * (the view's precision, so the numbers stay short).
 */
export function dragPoint(cam: Camera, x: number, y: number, spacing: number): Vec2 {
  const at = screenToWorld(cam, x, y);
  const q = spacing / 100;
  return [roundTo(at[0], q), roundTo(at[1], q)];
}

/** The world direction of each arrow key (y up). */
const ARROWS: ReadonlyMap<string, Vec2> = new Map([
  ['ArrowLeft', [-1, 0]],
  ['ArrowRight', [1, 0]],
  ['ArrowUp', [0, 1]],
  ['ArrowDown', [0, -1]],
]);

/** Modifier keys held with an arrow. */
export interface StepKeys {
  readonly shiftKey: boolean;
  readonly altKey: boolean;
}

/**
 * Where an arrow key takes a handle at `position`, or undefined for another key: a tenth of the
 * grid's `spacing` (ten times that with Shift, a tenth with Alt), rounded to a tenth of the
 * step on the key's axis only (a Shift step must not snap the other one).
 */
export function keyMove(
  key: string,
  mods: StepKeys,
  position: Vec2,
  spacing: number,
): Vec2 | undefined {
  const d = ARROWS.get(key);
  if (!d) return undefined;
  const step = (spacing / 10) * (mods.shiftKey ? 10 : mods.altKey ? 0.1 : 1);
  const q = step / 10;
  const [x, y] = position;
  return [d[0] ? roundTo(x + d[0] * step, q) : x, d[1] ? roundTo(y + d[1] * step, q) : y];
}

/** Whether `key` moves a handle. */
export const isArrowKey = (key: string): boolean => ARROWS.has(key);

/** The zoom of one wheel event: a line of scroll (deltaMode 1) zooms more than a pixel. */
export function wheelZoom(deltaY: number, deltaMode: number): number {
  return Math.exp(-deltaY * (deltaMode === 1 ? 0.05 : 0.0015));
}

/** How far apart two pointers are, and the point halfway between them. */
export function pinchOf(a: Vec2, b: Vec2): { distance: number; middle: Vec2 } {
  return {
    distance: Math.hypot(a[0] - b[0], a[1] - b[1]),
    middle: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2],
  };
}
