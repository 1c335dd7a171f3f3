/**
 * When a plane's view fits its figure, and when it keeps the student's own: pure rules over
 * cameras, tested in Node (tests/ui/planeFitPolicy.test.ts). The view itself (view.ts) holds
 * the camera and calls these.
 */
import type { Vec2 } from '../../../math';
import type { Camera } from '../../../render/camera';
import { boundsOf, fitCamera, worldToScreen } from '../../../render/camera';
import type { Theme } from '../../../render/palette';

/** How far inside the canvas's edges a handle must be to count as in view (CSS px). */
export const IN_VIEW_MARGIN = 8;

/** The camera that shows all of `points`: 8 % of the shorter side to spare, at least 36 px. */
export function fittedCamera(points: readonly Vec2[], width: number, height: number): Camera {
  const pad = Math.max(36, Math.min(width, height) * 0.08);
  return fitCamera(boundsOf(points), width, height, pad);
}

/** Whether every handle is on the canvas, at least `margin` px inside its edges. */
export function allInView(
  cam: Camera,
  handles: readonly { readonly position: Vec2 }[],
  margin: number,
): boolean {
  return handles.every((hd) => {
    const [x, y] = worldToScreen(cam, hd.position[0], hd.position[1]);
    return x >= margin && y >= margin && x <= cam.width - margin && y <= cam.height - margin;
  });
}

/**
 * The pan (CSS px) that brings a handle at world `position` back `margin` px inside the canvas;
 * undefined when it is there already, or has no place on screen.
 */
export function followPan(cam: Camera, position: Vec2, margin: number): Vec2 | undefined {
  const [x, y] = worldToScreen(cam, position[0], position[1]);
  const m = margin;
  const dx = x < m ? m - x : x > cam.width - m ? cam.width - m - x : 0;
  const dy = y < m ? m - y : y > cam.height - m ? cam.height - m - y : 0;
  if ((dx === 0 && dy === 0) || !Number.isFinite(dx) || !Number.isFinite(dy)) return undefined;
  return [dx, dy];
}

/** What a fitted view was fitted for, of the theme: its type size and stroke scale. */
export const typeOf = (th: Theme): string => `${th.fontSize} ${th.strokeScale}`;

/**
 * Whether a view is still a fitted one (the student has not panned or zoomed since) with no
 * point in hand: only such a view ever refits by itself, so the whole figure stays framed.
 */
export interface FitState {
  readonly fitted: boolean;
  readonly holding: boolean;
}

/**
 * After the canvas changed size: a fitted view refits when the window or the type changed
 * (`outerChanged`), or when the page's own reflow would cut a handle off; otherwise it keeps
 * the picture where it is (a legend a line longer after a basis switch). `inView` is asked
 * only when it decides.
 */
export function refitsOnResize(
  view: FitState,
  outerChanged: boolean,
  inView: () => boolean,
): boolean {
  return view.fitted && !view.holding && (outerChanged || !inView());
}

/** After a theme change: a fitted view refits when the type it was fitted for changed. */
export function refitsOnTheme(view: FitState, type: string, fittedType: string): boolean {
  return view.fitted && !view.holding && type !== fittedType;
}
