/**
 * A drag of a view's background and its wheel: one pointer turns the 3D view (Shift: pans it) or
 * pans a draughtsman's view; two pointers pan and pinch-zoom; the wheel zooms — the 3D view
 * towards its target, a draughtsman's view about the pointer (the point under it stays).
 */
import type { Vec3 } from '../../math';
import type { OrbitCamera } from '../../render/camera3d';
import { dollyBy, panBy3d, screenRay } from '../../render/camera3d';
import { orbitDrag } from './spaceMoves';
import type { SpaceViewId } from './spaceMoves';

/** Pointers down on a canvas's background (view px), and the pinch distance of two. */
export interface BackgroundGesture {
  readonly pointers: Map<number, [number, number]>;
  pinch: number;
}

export function zoomAt(
  view: SpaceViewId,
  cam: OrbitCamera,
  x: number,
  y: number,
  factor: number,
): OrbitCamera {
  const next = dollyBy(cam, factor);
  if (view === 'main') return next;
  const before = screenRay(cam, x, y).origin;
  const after = screenRay(next, x, y).origin;
  const t = next.target;
  const shift: Vec3 = [before[0] - after[0], before[1] - after[1], before[2] - after[2]];
  return { ...next, target: [t[0] + shift[0], t[1] + shift[1], t[2] + shift[2]] };
}

/** The camera after pointer `id` of the gesture moved to `now` (view px); undefined if not its. */
export function backgroundMove(
  view: SpaceViewId,
  cam: OrbitCamera,
  g: BackgroundGesture,
  id: number,
  now: [number, number],
  shiftKey: boolean,
): OrbitCamera | undefined {
  const last = g.pointers.get(id);
  if (!last) return undefined;
  const [dx, dy] = [now[0] - last[0], now[1] - last[1]];
  g.pointers.set(id, now);
  if (g.pointers.size === 1)
    return view === 'main' && !shiftKey ? orbitDrag(cam, dx, dy) : panBy3d(cam, dx, dy);
  if (g.pointers.size !== 2) return undefined;
  const [a, b] = [...g.pointers.values()] as [[number, number], [number, number]];
  const dist = Math.hypot(a[0] - b[0], a[1] - b[1]);
  // Two fingers: the pair's move pans (each finger moves the midpoint by half its own move).
  let next = panBy3d(cam, dx / 2, dy / 2);
  if (g.pinch > 0 && dist > 0)
    next = zoomAt(view, next, (a[0] + b[0]) / 2, (a[1] + b[1]) / 2, g.pinch / dist);
  g.pinch = dist;
  return next;
}

/** A pointer joins the gesture (a second one starts a pinch). */
export function backgroundDown(g: BackgroundGesture, id: number, at: [number, number]): void {
  g.pointers.set(id, at);
  if (g.pointers.size === 2) {
    const [a, b] = [...g.pointers.values()] as [[number, number], [number, number]];
    g.pinch = Math.hypot(a[0] - b[0], a[1] - b[1]);
  }
}

/** A pointer leaves it. */
export function backgroundUp(g: BackgroundGesture, id: number): void {
  g.pointers.delete(id);
  if (g.pointers.size < 2) g.pinch = 0;
}
