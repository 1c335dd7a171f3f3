/**
 * What a gesture in a 3D view does, as pure functions of the camera (no DOM, tested in Node):
 * where a dragged handle goes, what an arrow or Page key moves it by, how a drag of the
 * background or a key turns the orbit camera, and the view in words.
 *
 * - The orbit view ('main'): a drag moves the handle in the plane through it that faces the
 *   viewer (it keeps its depth and stays under the pointer); in 'height' mode (Shift, or the
 *   view's "Drag: height" switch for touch) it moves along z only.
 * - A draughtsman's view (top, front, side): a drag moves the handle in that view's plane; the
 *   coordinate the view does not show is kept exactly.
 * - Keys, in every view: the arrows move along the two world axes nearest to the screen's right
 *   and up; Page Up / Page Down move along the third axis (Page Up increases it).
 */
import type { Vec3 } from '../../math';
import type { DraughtsmanView, OrbitCamera } from '../../render/camera3d';
import {
  MAX_PITCH,
  VIEW_AXES,
  defaultOrbitCamera,
  dollyBy,
  fitOrbitCamera,
  orbitBy,
  panBy3d,
  pixelsPerUnit,
  project,
  unprojectToAxis,
  unprojectToViewPlane,
  viewBasis,
} from '../../render/camera3d';
import { gridSpacing } from '../../render/drawGrid';
import type { Theme } from '../../render/palette';
import { MAX_MAGNITUDE } from '../kit/numberInput';

/** The orbit view, or one of the draughtsman's. */
export type SpaceViewId = 'main' | DraughtsmanView;

export const DRAUGHTSMAN_VIEWS: readonly DraughtsmanView[] = ['top', 'front', 'side'];

/** How a drag in the orbit view moves a handle: across the view, or up and down (z). */
export type DragMode = 'plane' | 'height';

/** The coordinate a draughtsman's view does not show (z from above, y from the front, x from the side). */
export function hiddenAxis(view: DraughtsmanView): 0 | 1 | 2 {
  const [a, b] = VIEW_AXES[view];
  return (3 - a - b) as 0 | 1 | 2;
}

/** A value on a grid of `quantum`, without binary noise (0.30000000000000004 → 0.3). */
export function roundTo(value: number, quantum: number): number {
  if (!(quantum > 0) || !Number.isFinite(quantum)) return value;
  return Number((Math.round(value / quantum) * quantum).toPrecision(12)) || 0;
}

const clampMagnitude = (v: number) => Math.min(MAX_MAGNITUDE, Math.max(-MAX_MAGNITUDE, v));

/** Where a drag started (or last changed mode): the handle in the world and on the screen. */
export interface DragAnchor {
  readonly world: Vec3;
  /** The handle's screen point, px. */
  readonly screen: readonly [number, number];
  /** The pointer's screen point then, px. */
  readonly pointer: readonly [number, number];
}

/** The anchor of a drag grabbed at `pointer` on a handle at `world`. */
export function dragAnchor(
  cam: OrbitCamera,
  world: Vec3,
  pointer: readonly [number, number],
): DragAnchor {
  const at = project(cam, world);
  return { world, screen: [at.x, at.y], pointer };
}

/** Drag precision at a point: a hundredth of the grid step at its depth, as in the plane. */
export function dragQuantum(cam: OrbitCamera, at: Vec3, theme: Theme): number {
  const depth = project(cam, at).depth;
  const ppu = pixelsPerUnit(cam, depth > 0 ? depth : cam.distance);
  return ppu > 0 ? gridSpacing(ppu, theme) / 100 : 0;
}

/**
 * The handle's new place for the pointer at `pointer`: the handle keeps the offset from the
 * pointer it was grabbed with. Coordinates that move are rounded to `quantum`; those the gesture
 * keeps (the hidden one of a draughtsman's view, x and y in height mode) stay exact.
 */
export function dragTo(
  cam: OrbitCamera,
  view: SpaceViewId,
  mode: DragMode,
  anchor: DragAnchor,
  pointer: readonly [number, number],
  quantum: number,
): Vec3 {
  const sx = anchor.screen[0] + pointer[0] - anchor.pointer[0];
  const sy = anchor.screen[1] + pointer[1] - anchor.pointer[1];
  const w = anchor.world;
  if (view !== 'main' || mode === 'plane') {
    const p = unprojectToViewPlane(cam, sx, sy, w);
    const keep = view === 'main' ? -1 : hiddenAxis(view);
    const out = [0, 1, 2].map((i) =>
      i === keep ? w[i as 0] : clampMagnitude(roundTo(p[i as 0], quantum)),
    );
    return out as unknown as Vec3;
  }
  // Height: the point on the vertical through the handle nearest the pointer's ray; seen from
  // straight above (the vertical is the ray), the pointer's rise at the handle's depth instead.
  const onAxis = unprojectToAxis(cam, sx, sy, w, [0, 0, 1]);
  let z: number;
  if (onAxis && Number.isFinite(onAxis[2])) z = onAxis[2];
  else {
    const depth = project(cam, w).depth;
    const ppu = pixelsPerUnit(cam, depth > 0 ? depth : cam.distance);
    z = w[2] + (ppu > 0 ? (anchor.screen[1] - sy) / ppu : 0);
  }
  return [w[0], w[1], clampMagnitude(roundTo(z, quantum))];
}

/** One world axis and the sign that moves along it the way a key says. */
export interface KeyAxis {
  readonly axis: 0 | 1 | 2;
  readonly sign: 1 | -1;
}

/**
 * The axes the keys move along in a view: `across` (← →) the world axis most along the screen's
 * right, `up` (↑ ↓) the one of the other two most along the screen's up, `depth` (Page Up /
 * Page Down) the third, Page Up increasing it. In a draughtsman's view these are its two axes
 * and its hidden one; in the orbit view they follow the camera.
 */
export function keyAxes(cam: OrbitCamera): {
  readonly across: KeyAxis;
  readonly up: KeyAxis;
  readonly depth: KeyAxis;
} {
  const { right, up } = viewBasis(cam);
  const most = (v: Vec3, among: readonly (0 | 1 | 2)[]): KeyAxis => {
    const axis = among.reduce((best, i) => (Math.abs(v[i]) > Math.abs(v[best]) ? i : best));
    return { axis, sign: v[axis] < 0 ? -1 : 1 };
  };
  const across = most(right, [0, 1, 2]);
  const rest = ([0, 1, 2] as const).filter((i) => i !== across.axis);
  const upAxis = most(up, rest);
  const depth = rest.find((i) => i !== upAxis.axis)!;
  return { across, up: upAxis, depth: { axis: depth, sign: 1 } };
}

/** A key press, as much of it as a move needs. */
export interface MoveKey {
  readonly key: string;
  readonly shiftKey: boolean;
  readonly altKey: boolean;
}

/** The keyboard step at a point: a tenth of the grid step there (Shift ×10, Alt ×0.1). */
export function keyStep(cam: OrbitCamera, at: Vec3, theme: Theme, key: MoveKey): number {
  const base = dragQuantum(cam, at, theme) * 10;
  return base * (key.shiftKey ? 10 : key.altKey ? 0.1 : 1);
}

/**
 * The handle's place after a key: an arrow along the view's across or up axis, Page Up / Page
 * Down along its depth axis, by `step`; only the moved coordinate is rounded (to a tenth of the
 * step), so a large step never snaps the others. Undefined for any other key.
 */
export function keyMove(cam: OrbitCamera, key: MoveKey, at: Vec3, step: number): Vec3 | undefined {
  const axes = keyAxes(cam);
  const moves: Record<string, [KeyAxis, number]> = {
    ArrowRight: [axes.across, 1],
    ArrowLeft: [axes.across, -1],
    ArrowUp: [axes.up, 1],
    ArrowDown: [axes.up, -1],
    PageUp: [axes.depth, 1],
    PageDown: [axes.depth, -1],
  };
  const move = moves[key.key];
  if (!move) return undefined;
  const [{ axis, sign }, direction] = move;
  const out = [...at] as [number, number, number];
  out[axis] = clampMagnitude(roundTo(at[axis] + sign * direction * step, step / 10));
  return out;
}

/** Radians of orbit per pixel of a background drag. */
export const ORBIT_PER_PX = 0.008;

/** The orbit camera after a drag of the background by (dx, dy) px: sideways turns, down looks from higher. */
export function orbitDrag(cam: OrbitCamera, dx: number, dy: number): OrbitCamera {
  return orbitBy(cam, -dx * ORBIT_PER_PX, dy * ORBIT_PER_PX);
}

/** What a key on the focused orbit view asks for: a new camera, a fit, a reset, or nothing. */
export type OrbitKeyAction =
  { readonly camera: OrbitCamera } | { readonly fit: true } | { readonly reset: true } | undefined;

/** Arrows turn the view 15° (Shift 45°), + and − zoom, 0 or Home resets it, F… is the app's. */
export function orbitKey(cam: OrbitCamera, key: MoveKey): OrbitKeyAction {
  const turn = ((key.shiftKey ? 45 : 15) * Math.PI) / 180;
  switch (key.key) {
    case 'ArrowLeft':
      return { camera: orbitBy(cam, turn, 0) };
    case 'ArrowRight':
      return { camera: orbitBy(cam, -turn, 0) };
    case 'ArrowUp':
      return { camera: orbitBy(cam, 0, turn) };
    case 'ArrowDown':
      return { camera: orbitBy(cam, 0, -turn) };
    case '+':
    case '=':
      return { camera: dollyBy(cam, 1 / 1.25) };
    case '-':
    case '_':
      return { camera: dollyBy(cam, 1.25) };
    case '0':
    case 'Home':
      return { reset: true };
    default:
      return undefined;
  }
}

/** The standard view a reset returns to: from the front left, 30° above the ground. */
export function standardCamera(cam: OrbitCamera): OrbitCamera {
  const d = defaultOrbitCamera(cam.width, cam.height);
  return { ...cam, yaw: d.yaw, pitch: d.pitch };
}

/** Where the eye stands, in words: "front left", "right", "back" … (front is −y, right is +x). */
function sideOf(yaw: number): string {
  // The eye stands at (sin yaw, −cos yaw) from the target, seen from above: yaw is its bearing
  // from the front (−y) towards the right (+x).
  const names = [
    'front',
    'front right',
    'right',
    'back right',
    'back',
    'back left',
    'left',
    'front left',
  ];
  const sector = Math.round(yaw / (Math.PI / 4));
  return names[((sector % 8) + 8) % 8]!;
}

/** The orbit view in words: projection, side and height ("perspective, from the front left, 30° above the ground"). */
export function describeOrbit(cam: OrbitCamera): string {
  const degrees = Math.round((cam.pitch * 180) / Math.PI);
  const projection = cam.projection === 'perspective' ? 'perspective' : 'orthographic';
  if (Math.abs(cam.pitch) >= MAX_PITCH - 1e-9 || Math.abs(degrees) >= 89)
    return `${projection}, straight ${degrees > 0 ? 'down from above' : 'up from below'}`;
  const height =
    degrees === 0
      ? 'level with the ground'
      : `${Math.abs(degrees)}° ${degrees > 0 ? 'above' : 'below'} the ground`;
  return `${projection}, from the ${sideOf(cam.yaw)}, ${height}`;
}

/**
 * The camera fitted to the points (camera3d fitOrbitCamera), then its picture centred and
 * grown to fill the view inside `padding`: a perspective fit aims at the centre of the points'
 * box, and near points draw larger than far ones, so the picture leans to one side and leaves a
 * margin on the other. A few steps of pan and dolly balance it; every point stays inside.
 */
export function fitBalanced(
  cam: OrbitCamera,
  points: readonly Vec3[],
  padding: number,
): OrbitCamera {
  const finite = points.filter((p) => p.every(Number.isFinite));
  let c = fitOrbitCamera(cam, finite, padding);
  if (finite.length < 2) return c;
  const box = (k: OrbitCamera) => {
    const at = finite.map((p) => project(k, p));
    if (!at.every((p) => p.visible)) return undefined;
    const xs = at.map((p) => p.x);
    const ys = at.map((p) => p.y);
    return { x0: Math.min(...xs), x1: Math.max(...xs), y0: Math.min(...ys), y1: Math.max(...ys) };
  };
  const inside = (b: NonNullable<ReturnType<typeof box>>) =>
    b.x0 >= padding - 0.5 &&
    b.y0 >= padding - 0.5 &&
    b.x1 <= c.width - padding + 0.5 &&
    b.y1 <= c.height - padding + 0.5;
  const fitted = c;
  for (let i = 0; i < 6; i++) {
    const b = box(c);
    if (!b) break;
    const moved = panBy3d(c, c.width / 2 - (b.x0 + b.x1) / 2, c.height / 2 - (b.y0 + b.y1) / 2);
    const w = Math.max(1, c.width - 2 * padding);
    const h = Math.max(1, c.height - 2 * padding);
    const fill = Math.max((b.x1 - b.x0) / w, (b.y1 - b.y0) / h);
    c = fill > 0 ? dollyBy(moved, fill) : moved;
  }
  // Dolly out until every point is inside again (the steps only approximate perspective).
  for (let i = 0; i < 30; i++) {
    const b = box(c);
    if (b && inside(b)) return c;
    c = dollyBy(c, 1.04);
  }
  return fitted;
}
