/**
 * The view's camera: world coordinates with y pointing up (as in the lecture)
 * mapped to canvas CSS pixels with y pointing down.
 */
import type { Vec2 } from '../math/vector';

export interface Camera {
  /** World point shown at the centre of the view. */
  readonly centerX: number;
  readonly centerY: number;
  /** CSS pixels per world unit. */
  readonly scale: number;
  /** View size in CSS pixels. */
  readonly width: number;
  readonly height: number;
}

export interface Bounds {
  readonly minX: number;
  readonly minY: number;
  readonly maxX: number;
  readonly maxY: number;
}

/** Scales outside this range make grids and labels meaningless; zoom stops there. */
export const MIN_SCALE = 1e-4;
export const MAX_SCALE = 1e6;

const clampScale = (s: number): number => Math.min(MAX_SCALE, Math.max(MIN_SCALE, s));

export function worldToScreen(cam: Camera, x: number, y: number): Vec2 {
  return [screenX(cam, x), screenY(cam, y)];
}

/**
 * worldToScreen one coordinate at a time, for loops over thousands of samples (a long chain,
 * a spline of 1000 ducks) that must allocate nothing per point.
 */
export function screenX(cam: Camera, x: number): number {
  return cam.width / 2 + (x - cam.centerX) * cam.scale;
}

export function screenY(cam: Camera, y: number): number {
  return cam.height / 2 - (y - cam.centerY) * cam.scale;
}

/**
 * worldToScreen for a buffer of world points x0,y0,x1,y1,… (a curve's samples), written into
 * `out` in the same layout and returned: one pass with no array per point, for the thousands of
 * points a frame draws. The same map, written as an offset and a scale.
 */
export function worldToScreenMany(
  cam: Camera,
  points: ArrayLike<number>,
  count: number,
  out: Float64Array,
): Float64Array {
  const { width, height, scale, centerX, centerY } = cam;
  const ox = width / 2 - centerX * scale;
  const oy = height / 2 + centerY * scale;
  for (let i = 0; i < count; i++) {
    out[2 * i] = ox + points[2 * i]! * scale;
    out[2 * i + 1] = oy - points[2 * i + 1]! * scale;
  }
  return out;
}

export function screenToWorld(cam: Camera, sx: number, sy: number): Vec2 {
  return [
    cam.centerX + (sx - cam.width / 2) / cam.scale,
    cam.centerY - (sy - cam.height / 2) / cam.scale,
  ];
}

/** The smallest box holding all the given points (a unit box around a single point). */
export function boundsOf(points: readonly Vec2[]): Bounds {
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (const [x, y] of points) {
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    minX = Math.min(minX, x);
    minY = Math.min(minY, y);
    maxX = Math.max(maxX, x);
    maxY = Math.max(maxY, y);
  }
  if (minX > maxX) return { minX: -1, minY: -1, maxX: 1, maxY: 1 };
  return { minX, minY, maxX, maxY };
}

/**
 * The corners of the points' box grown by `fraction` of its longer side: fitted with the points,
 * they leave room around them (for the labels beside handles).
 */
export function roomAround(points: readonly Vec2[], fraction: number): [Vec2, Vec2] {
  const b = boundsOf(points);
  const pad = Math.max(b.maxX - b.minX, b.maxY - b.minY) * fraction;
  return [
    [b.maxX + pad, b.maxY + pad],
    [b.minX - pad, b.minY - pad],
  ];
}

/** A camera that shows `bounds` with `padding` CSS px to spare on every side. */
export function fitCamera(bounds: Bounds, width: number, height: number, padding = 40): Camera {
  const spanX = bounds.maxX - bounds.minX;
  const spanY = bounds.maxY - bounds.minY;
  // Degenerate geometry (all points equal, or on a line) still gets a sensible view.
  const span = Math.max(spanX, spanY);
  const minSpan =
    span > 0 ? span * 0.25 : Math.max(1, Math.abs(bounds.minX), Math.abs(bounds.minY)) * 0.5;
  const usableW = Math.max(1, width - 2 * padding);
  const usableH = Math.max(1, height - 2 * padding);
  const scale = clampScale(
    Math.min(usableW / Math.max(spanX, minSpan), usableH / Math.max(spanY, minSpan)),
  );
  return {
    centerX: (bounds.minX + bounds.maxX) / 2,
    centerY: (bounds.minY + bounds.maxY) / 2,
    scale,
    width,
    height,
  };
}

/** Zooms by `factor` keeping the world point under (sx, sy) fixed. */
export function zoomAt(cam: Camera, sx: number, sy: number, factor: number): Camera {
  const scale = clampScale(cam.scale * factor);
  const [wx, wy] = screenToWorld(cam, sx, sy);
  return {
    ...cam,
    scale,
    centerX: wx - (sx - cam.width / 2) / scale,
    centerY: wy + (sy - cam.height / 2) / scale,
  };
}

/** Moves the view so the picture follows a drag of (dx, dy) CSS px. */
export function panBy(cam: Camera, dx: number, dy: number): Camera {
  return { ...cam, centerX: cam.centerX - dx / cam.scale, centerY: cam.centerY + dy / cam.scale };
}

/**
 * Keeps the scale and the world point at the top-left corner when the view is
 * resized, so a box that grows or shrinks at its bottom or right edge leaves
 * the picture where it was.
 */
export function resizeCamera(cam: Camera, width: number, height: number): Camera {
  return {
    ...cam,
    width,
    height,
    centerX: cam.centerX + (width - cam.width) / (2 * cam.scale),
    centerY: cam.centerY - (height - cam.height) / (2 * cam.scale),
  };
}

/**
 * A "nice" step, 1, 2 or 5 × 10^k, near `span / count`: `count` steps cover about `span`.
 * The one rounding of every grid and axis step (the plane's grid, the plots' value axes);
 * 1 where `span / count` is no positive finite number.
 */
export function niceStep(span: number, count: number): number {
  const raw = span / count;
  if (!(raw > 0) || !Number.isFinite(raw)) return 1;
  const power = Math.pow(10, Math.floor(Math.log10(raw)));
  const mantissa = raw / power;
  const nice = mantissa < 1.5 ? 1 : mantissa < 3.5 ? 2 : mantissa < 7.5 ? 5 : 10;
  return nice * power;
}

/** A "nice" grid step (1, 2 or 5 × 10^k world units) about `targetPx` pixels apart. */
export function gridStep(scale: number, targetPx = 64): number {
  // A step of targetPx / scale world units is targetPx px on screen.
  return niceStep(targetPx, scale);
}
