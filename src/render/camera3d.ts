/**
 * The 3D view's camera: world points (x, y, z) to screen points, and back for dragging. Pure
 * functions of numbers, no DOM, like camera.ts is for the plane.
 *
 * Conventions, stated once:
 * - World: the lecture's x, y, z, right-handed, **z up**; the ground grid is the plane z = 0.
 * - Screen: CSS pixels, origin top left, x to the right, y **down** (as the canvas has it).
 * - Orbit camera: it looks at `target` from `distance` world units away. `yaw` turns it about
 *   the vertical through the target (counter-clockwise seen from above as yaw grows); `pitch`
 *   raises it above the ground (0 level, π/2 straight down from above, negative from below).
 *   At yaw 0, pitch 0 it looks along +y: x to the right, z up (the front view).
 * - The view's basis: right = (cos yaw, sin yaw, 0); forward (eye to target) =
 *   cos pitch·(−sin yaw, cos yaw, 0) − sin pitch·(0, 0, 1); up = right × forward.
 * - Size: `fov` is the perspective's vertical field of view; at the target's depth one world
 *   unit is `pixelsPerUnit(cam)` = (height/2)/(distance·tan(fov/2)) pixels, and the
 *   orthographic projection uses that same scale everywhere, so switching between the two keeps
 *   the target's neighbourhood the same size. Zooming changes the distance.
 * - Depth: the distance in front of the eye along forward (world units); larger is farther.
 *   Perspective shows only what is at least NEAR_FRACTION·distance in front of the eye.
 * - The draughtsman's views are orthographic: top (x to the right, y up on the screen), front
 *   (x, z), side (y, z; seen from +x). Their angles are multiples of π/2, computed exactly, so
 *   each drops its third coordinate exactly.
 */
import type { Vec3 } from '../math/vector3';

export type Projection = 'perspective' | 'orthographic';

export interface OrbitCamera {
  readonly target: Vec3;
  /** Radians; see the conventions above. */
  readonly yaw: number;
  /** Radians in [−π/2, π/2]. */
  readonly pitch: number;
  /** From the eye to the target, world units (> 0). */
  readonly distance: number;
  /** Vertical field of view of the perspective, radians in (0, π). */
  readonly fov: number;
  readonly projection: Projection;
  /** View size in CSS pixels. */
  readonly width: number;
  readonly height: number;
}

/** The camera's frame in world coordinates: right, up and forward are orthonormal. */
export interface ViewBasis {
  readonly right: Vec3;
  readonly up: Vec3;
  readonly forward: Vec3;
  readonly eye: Vec3;
}

/** A world point on the screen. */
export interface ScreenPoint {
  /** CSS pixels, y down. */
  readonly x: number;
  readonly y: number;
  /** In front of the eye along forward, world units: larger is farther (sort by it). */
  readonly depth: number;
  /** False only in perspective, for points behind the near plane (do not draw them). */
  readonly visible: boolean;
}

/** A ray from the eye (perspective) or from the view plane (orthographic) through a pixel. */
export interface Ray {
  readonly origin: Vec3;
  /** Unit length, into the scene. */
  readonly direction: Vec3;
}

export type DraughtsmanView = 'top' | 'front' | 'side';

/** Perspective shows what is at least this fraction of the distance in front of the eye. */
export const NEAR_FRACTION = 0.01;
export const MIN_DISTANCE = 1e-4;
export const MAX_DISTANCE = 1e7;
export const MAX_PITCH = Math.PI / 2;
/** The field of view a new camera gets: about a 50 mm lens on 35 mm film. */
export const DEFAULT_FOV = (40 * Math.PI) / 180;

const clamp = (x: number, lo: number, hi: number) => Math.min(hi, Math.max(lo, x));
const clampDistance = (d: number) => clamp(d, MIN_DISTANCE, MAX_DISTANCE);

/** cos and sin, exact at multiples of π/2 (so the draughtsman's views drop a coordinate exactly). */
function cosSin(angle: number): readonly [number, number] {
  const quarter = angle / (Math.PI / 2);
  if (Number.isInteger(quarter)) {
    const k = ((quarter % 4) + 4) % 4;
    return (
      [
        [1, 0],
        [0, 1],
        [-1, 0],
        [0, -1],
      ] as const
    )[k]!;
  }
  return [Math.cos(angle), Math.sin(angle)];
}

/** right, up, forward and the eye of the camera. */
export function viewBasis(cam: OrbitCamera): ViewBasis {
  const [cy, sy] = cosSin(cam.yaw);
  const [cp, sp] = cosSin(cam.pitch);
  // + 0 turns the -0 of a product with an exact zero into 0.
  const right: Vec3 = [cy + 0, sy + 0, 0];
  const forward: Vec3 = [-sy * cp + 0, cy * cp + 0, -sp + 0];
  // right × forward, written out: exact zeros stay zeros.
  const up: Vec3 = [-sy * sp + 0, cy * sp + 0, cp + 0];
  const t = cam.target;
  const d = cam.distance;
  const eye: Vec3 = [t[0] - d * forward[0], t[1] - d * forward[1], t[2] - d * forward[2]];
  return { right, up, forward, eye };
}

/** Pixels of focal length: a point at depth D and offset X across is X·focal/D from the centre. */
function focalPixels(cam: OrbitCamera): number {
  return Math.max(1, cam.height) / 2 / Math.tan(cam.fov / 2);
}

/** Pixels per world unit at `depth` (by default the target's): what a size there is drawn at. */
export function pixelsPerUnit(cam: OrbitCamera, depth = cam.distance): number {
  const focal = focalPixels(cam);
  if (cam.projection === 'orthographic') return focal / cam.distance;
  return depth > 0 ? focal / depth : 0;
}

/** What projecting with one camera needs, worked out once: its basis, centre and scale. */
function projection(cam: OrbitCamera) {
  const { right, up, forward } = viewBasis(cam);
  return {
    right,
    up,
    forward,
    focal: focalPixels(cam),
    cx: cam.width / 2,
    cy: cam.height / 2,
    near: NEAR_FRACTION * cam.distance,
    ortho: cam.projection === 'orthographic',
    k: focalPixels(cam) / cam.distance,
  };
}

/**
 * A projector for one camera: the view basis worked out once, then one call per point (the
 * drawing hot path: a curve's samples, the grid's lines).
 */
export function projector(cam: OrbitCamera): (p: Vec3) => ScreenPoint {
  const { right, up, forward, focal, cx, cy, near, ortho, k } = projection(cam);
  const [tx, ty, tz] = cam.target;
  return (p) => {
    const dx = p[0] - tx;
    const dy = p[1] - ty;
    const dz = p[2] - tz;
    const x = dx * right[0] + dy * right[1] + dz * right[2];
    const y = dx * up[0] + dy * up[1] + dz * up[2];
    const depth = cam.distance + dx * forward[0] + dy * forward[1] + dz * forward[2];
    if (ortho) return { x: cx + k * x, y: cy - k * y, depth, visible: true };
    if (!(depth >= near)) return { x: cx, y: cy, depth, visible: false };
    const s = focal / depth;
    return { x: cx + s * x, y: cy - s * y, depth, visible: true };
  };
}

/**
 * Projects `count` world points (x0, y0, z0, x1, …; with `ground`, their shadows on z = 0) into
 * `out` as x, y, depth, visible (1 or 0), four numbers a point: the same numbers as `projector`
 * gives, with no object a point (a drag projects every view's polylines on every frame).
 */
export type ManyProjector = (
  xyz: ArrayLike<number>,
  count: number,
  out: Float64Array,
  ground?: boolean,
) => Float64Array;

export function manyProjector(cam: OrbitCamera): ManyProjector {
  const { right, up, forward, focal, cx, cy, near, ortho, k } = projection(cam);
  const [tx, ty, tz] = cam.target;
  const [r0, r1, r2] = right;
  const [u0, u1, u2] = up;
  const [f0, f1, f2] = forward;
  const distance = cam.distance;
  return (xyz, count, out, ground = false) => {
    for (let i = 0; i < count; i++) {
      const dx = xyz[3 * i]! - tx;
      const dy = xyz[3 * i + 1]! - ty;
      const dz = (ground ? 0 : xyz[3 * i + 2]!) - tz;
      const x = dx * r0 + dy * r1 + dz * r2;
      const y = dx * u0 + dy * u1 + dz * u2;
      const depth = distance + dx * f0 + dy * f1 + dz * f2;
      const o = 4 * i;
      out[o + 2] = depth;
      if (ortho) {
        out[o] = cx + k * x;
        out[o + 1] = cy - k * y;
        out[o + 3] = 1;
      } else if (!(depth >= near)) {
        out[o] = cx;
        out[o + 1] = cy;
        out[o + 3] = 0;
      } else {
        const s = focal / depth;
        out[o] = cx + s * x;
        out[o + 1] = cy - s * y;
        out[o + 3] = 1;
      }
    }
    return out;
  };
}

/** One world point on the screen. */
export function project(cam: OrbitCamera, p: Vec3): ScreenPoint {
  return projector(cam)(p);
}

/** The ray through the pixel (sx, sy): every world point it holds is drawn at that pixel. */
export function screenRay(cam: OrbitCamera, sx: number, sy: number): Ray {
  const { right, up, forward, eye } = viewBasis(cam);
  const focal = focalPixels(cam);
  const [px, py] = [sx - cam.width / 2, cam.height / 2 - sy];
  if (cam.projection === 'orthographic') {
    const k = focal / cam.distance;
    const [a, b] = [px / k, py / k];
    const origin: Vec3 = [0, 1, 2].map(
      (i) => eye[i as 0]! + a * right[i as 0]! + b * up[i as 0]!,
    ) as unknown as Vec3;
    return { origin, direction: forward };
  }
  const [a, b] = [px / focal, py / focal];
  const d: Vec3 = [
    forward[0] + a * right[0] + b * up[0],
    forward[1] + a * right[1] + b * up[1],
    forward[2] + a * right[2] + b * up[2],
  ];
  const n = Math.hypot(d[0], d[1], d[2]);
  return { origin: eye, direction: [d[0] / n, d[1] / n, d[2] / n] };
}

const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const along = (r: Ray, l: number): Vec3 => [
  r.origin[0] + l * r.direction[0],
  r.origin[1] + l * r.direction[1],
  r.origin[2] + l * r.direction[2],
];

/**
 * The world point under the pixel (sx, sy) on the plane through `through` that faces the
 * viewer (perpendicular to forward): a point dragged on it stays under the cursor and keeps
 * its depth. `through` should be in front of the eye (a visible point).
 */
export function unprojectToViewPlane(
  cam: OrbitCamera,
  sx: number,
  sy: number,
  through: Vec3,
): Vec3 {
  const ray = screenRay(cam, sx, sy);
  const { forward } = viewBasis(cam);
  const offset: Vec3 = [
    through[0] - ray.origin[0],
    through[1] - ray.origin[1],
    through[2] - ray.origin[2],
  ];
  // The ray meets the plane where its depth equals that of `through` (d·f > 0 always).
  return along(ray, dot(offset, forward) / dot(ray.direction, forward));
}

/**
 * The point on the line through `through` along `axis` nearest to the ray under the pixel: a
 * drag along one axis (the depth modifier: z, or the axis most along the view), the point
 * staying under the cursor as far as the line allows. Undefined when the line runs along the
 * view ray (it shows as one point: no drag can move along it), or for a zero axis.
 */
export function unprojectToAxis(
  cam: OrbitCamera,
  sx: number,
  sy: number,
  through: Vec3,
  axis: Vec3,
): Vec3 | undefined {
  const ray = screenRay(cam, sx, sy);
  const n = Math.hypot(axis[0], axis[1], axis[2]);
  if (!(n > 0) || !Number.isFinite(n)) return undefined;
  const a: Vec3 = [axis[0] / n, axis[1] / n, axis[2] / n];
  const d = ray.direction;
  const w: Vec3 = [
    through[0] - ray.origin[0],
    through[1] - ray.origin[1],
    through[2] - ray.origin[2],
  ];
  // Closest points of q + μa and o + λd: with a, d unit, 1 - (a·d)² = sin² of their angle.
  const ad = dot(a, d);
  const denominator = 1 - ad * ad;
  if (!(denominator > 1e-12)) return undefined;
  const mu = (ad * dot(d, w) - dot(a, w)) / denominator;
  return [through[0] + mu * a[0], through[1] + mu * a[1], through[2] + mu * a[2]];
}

/** The camera turned by (dYaw, dPitch) radians about its target (pitch kept in [−π/2, π/2]). */
export function orbitBy(cam: OrbitCamera, dYaw: number, dPitch: number): OrbitCamera {
  return { ...cam, yaw: cam.yaw + dYaw, pitch: clamp(cam.pitch + dPitch, -MAX_PITCH, MAX_PITCH) };
}

/** The camera moved towards (factor < 1) or away from (factor > 1) its target. */
export function dollyBy(cam: OrbitCamera, factor: number): OrbitCamera {
  if (!(factor > 0) || !Number.isFinite(factor)) return cam;
  return { ...cam, distance: clampDistance(cam.distance * factor) };
}

/** The view moved so that the picture at the target's depth follows a drag of (dx, dy) px. */
export function panBy3d(cam: OrbitCamera, dx: number, dy: number): OrbitCamera {
  const { right, up } = viewBasis(cam);
  const k = pixelsPerUnit(cam);
  const [a, b] = [-dx / k, dy / k];
  const t = cam.target;
  return {
    ...cam,
    target: [
      t[0] + a * right[0] + b * up[0],
      t[1] + a * right[1] + b * up[1],
      t[2] + a * right[2] + b * up[2],
    ],
  };
}

/** The camera of a draughtsman's view: orthographic, looking down (top), along +y (front), or along −x (side). */
export function draughtsmanView(cam: OrbitCamera, view: DraughtsmanView): OrbitCamera {
  const angles = { top: [0, Math.PI / 2], front: [0, 0], side: [Math.PI / 2, 0] } as const;
  const [yaw, pitch] = angles[view];
  return { ...cam, yaw, pitch, projection: 'orthographic' };
}

/** The two world coordinates a draughtsman's view shows, across and up the screen. */
export const VIEW_AXES: Readonly<Record<DraughtsmanView, readonly [number, number]>> = {
  top: [0, 1],
  front: [0, 2],
  side: [1, 2],
};

/** A camera looking at the origin from the front, a little from above and the side. */
export function defaultOrbitCamera(width: number, height: number): OrbitCamera {
  return {
    target: [0, 0, 0],
    yaw: -Math.PI / 6,
    pitch: Math.PI / 6,
    distance: 20,
    fov: DEFAULT_FOV,
    projection: 'perspective',
    width,
    height,
  };
}

/**
 * The camera with its angles and projection kept and its target and distance chosen so every
 * finite point is drawn at least `padding` px inside the view (like camera.ts fitCamera):
 * orthographic centres the points' extent across the view; perspective aims at the centre of
 * their box and stands back exactly as far as the widest of them needs. Points that show as
 * narrower than a quarter of their box's half diagonal (a line seen end on) are shown as that
 * wide; one point, as camera.ts does, with half its size (at least half a unit) to each side.
 */
export function fitOrbitCamera(
  cam: OrbitCamera,
  points: readonly Vec3[],
  padding = 40,
): OrbitCamera {
  const finite = points.filter((p) => p.every(Number.isFinite));
  const box = boxOf(finite);
  const { right, up, forward } = viewBasis(cam);
  const halfW = Math.max(1, cam.width / 2 - padding);
  const halfH = Math.max(1, cam.height / 2 - padding);
  const focal = focalPixels(cam);
  // What shows as narrower than a quarter of the box's half diagonal (a line seen end on) is
  // shown as that wide; one point (or none), as camera.ts does, half its size or of a unit.
  const floor = box.radius > 0 ? box.radius * 0.25 : 0.5 * Math.max(1, ...box.centre.map(Math.abs));
  const offsets = (centre: Vec3) =>
    finite.map((p) => {
      const d: Vec3 = [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]];
      return [dot(d, right), dot(d, up), dot(d, forward)] as const;
    });
  if (cam.projection === 'orthographic') {
    const o = offsets(box.centre);
    const xs = o.map((v) => v[0]);
    const ys = o.map((v) => v[1]);
    const extent = (v: number[]) => (v.length ? [Math.min(...v), Math.max(...v)] : [0, 0]);
    const [x0, x1] = extent(xs) as [number, number];
    const [y0, y1] = extent(ys) as [number, number];
    const [mx, my] = [(x0 + x1) / 2, (y0 + y1) / 2];
    const c = box.centre;
    const target: Vec3 = [0, 1, 2].map(
      (i) => c[i as 0] + mx * right[i as 0] + my * up[i as 0],
    ) as unknown as Vec3;
    const halfX = Math.max((x1 - x0) / 2, floor);
    const halfY = Math.max((y1 - y0) / 2, floor);
    const scale = Math.min(halfW / halfX, halfH / halfY);
    return { ...cam, target, distance: clampDistance(focal / scale) };
  }
  // Perspective: depth ≥ focal·|x|/halfW and ≥ focal·|y|/halfH for every point, and in front.
  let distance = (focal * floor) / Math.min(halfW, halfH);
  for (const [x, y, z] of offsets(box.centre)) {
    const need = Math.max((focal * Math.abs(x)) / halfW, (focal * Math.abs(y)) / halfH, floor);
    distance = Math.max(distance, need - z, (floor - z) / (1 - NEAR_FRACTION));
  }
  return { ...cam, target: box.centre, distance: clampDistance(distance) };
}

function boxOf(points: readonly Vec3[]): { centre: Vec3; radius: number } {
  if (points.length === 0) return { centre: [0, 0, 0], radius: 0 };
  const lo = [0, 1, 2].map((i) => Math.min(...points.map((p) => p[i as 0])));
  const hi = [0, 1, 2].map((i) => Math.max(...points.map((p) => p[i as 0])));
  const centre = [0, 1, 2].map((i) => (lo[i]! + hi[i]!) / 2) as unknown as Vec3;
  const radius = Math.hypot(...[0, 1, 2].map((i) => (hi[i]! - lo[i]!) / 2));
  return { centre, radius };
}

/**
 * The order to draw items in so the nearer are drawn over the farther (the painter's order):
 * indices, farthest first; equal depths keep their given order, and a NaN depth counts as
 * farthest (drawn first, under everything).
 */
export function paintersOrder(depths: readonly number[]): number[] {
  return depths
    .map((depth, index) => ({ depth: Number.isNaN(depth) ? Infinity : depth, index }))
    .sort((a, b) => b.depth - a.depth || a.index - b.index)
    .map((item) => item.index);
}

/**
 * The item a pointer at (sx, sy) picks among projected points (handles), or -1: of those whose
 * drawn disc (radius `drawnRadius` px) covers the pointer, the nearest to the viewer, as it is
 * drawn on top; else the nearest on screen within `pickRadius` px (a touch's generous reach).
 * Points not visible are never picked.
 */
export function pickNearest(
  points: readonly ScreenPoint[],
  sx: number,
  sy: number,
  pickRadius: number,
  drawnRadius = 0,
): number {
  let onTop = -1;
  let nearest = -1;
  let nearestDistance = Infinity;
  points.forEach((p, i) => {
    if (!p.visible) return;
    const d = Math.hypot(p.x - sx, p.y - sy);
    if (d <= drawnRadius && (onTop < 0 || p.depth < points[onTop]!.depth)) onTop = i;
    if (d <= pickRadius && d < nearestDistance) [nearest, nearestDistance] = [i, d];
  });
  return onTop >= 0 ? onTop : nearest;
}

/**
 * The part of the segment a–b in front of the near plane (perspective), for drawing lines that
 * pass behind the eye (the ground grid seen from close by); undefined if none of it is. The
 * orthographic projection shows every segment whole.
 */
export function clipSegment(cam: OrbitCamera, a: Vec3, b: Vec3): readonly [Vec3, Vec3] | undefined {
  if (cam.projection === 'orthographic') return [a, b];
  const { forward, eye } = viewBasis(cam);
  const near = NEAR_FRACTION * cam.distance;
  const depth = (p: Vec3) => dot([p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]], forward);
  const [da, db] = [depth(a), depth(b)];
  if (da >= near && db >= near) return [a, b];
  if (da < near && db < near) return undefined;
  const t = (near - da) / (db - da);
  const cut: Vec3 = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])];
  return da < near ? [cut, b] : [a, cut];
}
