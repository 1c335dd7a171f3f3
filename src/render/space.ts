/**
 * A scene in space drawn through a Pen: the ground grid and the axes, polylines and arrows in
 * space, drop lines to the ground, and marks (handles, the moving point, a glyph) in the
 * painter's order, nearer over farther. Every world point reaches the screen through the view's
 * camera (camera3d.ts, the only place that projects); the views are the orbit view (perspective
 * or orthographic) and the draughtsman's top, front and side views.
 *
 * Conventions (ARCHITECTURE.md, "Space"): x, y, z right-handed, z up, the ground grid on z = 0.
 * Everything here is in CSS px and scales its strokes by the theme's strokeScale, as the plane's
 * drawing does.
 */
import type { Vec3 } from '../math/vector3';
import type { Camera } from './camera';
import { gridStep } from './camera';
import type { DraughtsmanView, OrbitCamera, ScreenPoint } from './camera3d';
import {
  NEAR_FRACTION,
  VIEW_AXES,
  clipSegment,
  paintersOrder,
  pixelsPerUnit,
  projector,
} from './camera3d';
import { drawGrid, labelEvery, tickLabel } from './drawGrid';
import { placeLabel } from './labelPlacement';
import type { Theme } from './palette';
import type { Pen } from './pen';
import type { HandleShape, HandleStyle } from './shapes';
import { drawArrow, drawHandle, drawMovingPoint, fillHalo, haloText } from './shapes';

/** Which view a picture is: the orbit camera's, or one of the draughtsman's. */
export type SpaceViewKind = 'orbit' | DraughtsmanView;

/** One view's projection, worked out once per paint, and what drawing in it needs. */
export interface SpaceFrame {
  readonly kind: SpaceViewKind;
  readonly camera: OrbitCamera;
  readonly project: (p: Vec3) => ScreenPoint;
  readonly theme: Theme;
  /** A label's width in px (a Pen cannot measure text): the UI passes a real measure. */
  readonly measure: (text: string, font: string) => number;
}

/** A label's width from its length: a digit or letter is about 0.6 em. */
function estimateWidth(text: string, font: string): number {
  const size = Number(/(\d+(?:\.\d+)?)px/.exec(font)?.[1] ?? 12);
  return text.length * size * 0.6;
}

export function spaceFrame(
  kind: SpaceViewKind,
  camera: OrbitCamera,
  theme: Theme,
  measure: (text: string, font: string) => number = estimateWidth,
): SpaceFrame {
  return { kind, camera, project: projector(camera), theme, measure };
}

/** The names of a draughtsman's view's two axes, across and up the screen. */
export const VIEW_AXIS_NAMES: Readonly<Record<DraughtsmanView, readonly [string, string]>> = {
  top: ['x', 'y'],
  front: ['x', 'z'],
  side: ['y', 'z'],
};

/**
 * A draughtsman's view as the plane's camera over its two coordinates: the view drops its third
 * coordinate exactly (camera3d.ts), so its picture is the plane's picture of the other two, at the
 * orthographic scale — and the plane's grid, with its labels and axis names, serves it.
 */
export function planeCameraOf(cam: OrbitCamera, view: DraughtsmanView): Camera {
  const [a, b] = VIEW_AXES[view];
  return {
    centerX: cam.target[a as 0],
    centerY: cam.target[b as 0],
    scale: pixelsPerUnit(cam),
    width: cam.width,
    height: cam.height,
  };
}

/** The square of ground the orbit view draws: lines `step` apart, and the z axis's height. */
export interface Ground {
  readonly x0: number;
  readonly x1: number;
  readonly y0: number;
  readonly y1: number;
  readonly step: number;
  /** Where the z axis ends. */
  readonly top: number;
}

/**
 * The ground under a set of points: their box seen from above, with the origin, a line's width
 * more on every side, on lines of a round step about an eighth of its size (1, 2 or 5 × 10^k).
 */
export function groundFor(points: readonly Vec3[]): Ground {
  const finite = points.filter((p) => p.every(Number.isFinite));
  const lo = [0, 0, 0];
  const hi = [0, 0, 0];
  for (const p of finite) {
    for (let i = 0; i < 3; i++) {
      lo[i] = Math.min(lo[i]!, p[i]!);
      hi[i] = Math.max(hi[i]!, p[i]!);
    }
  }
  const span = Math.max(hi[0]! - lo[0]!, hi[1]! - lo[1]!, hi[2]! - lo[2]!, 1e-6);
  const step = gridStep(1, span / 8);
  const down = (v: number) => (Math.floor(v / step) - 1) * step;
  const up = (v: number) => (Math.ceil(v / step) + 1) * step;
  return {
    x0: down(lo[0]!),
    x1: up(hi[0]!),
    y0: down(lo[1]!),
    y1: up(hi[1]!),
    step,
    top: Math.max(2 * step, Math.ceil(hi[2]! / step) * step + step),
  };
}

/** The part of a polygon in front of the near plane (perspective), as screen points. */
function clippedPolygon(frame: SpaceFrame, corners: readonly Vec3[]): ScreenPoint[] {
  const cam = frame.camera;
  const near = NEAR_FRACTION * cam.distance;
  const projected = corners.map(frame.project);
  if (cam.projection === 'orthographic') return projected;
  const out: ScreenPoint[] = [];
  corners.forEach((a, i) => {
    const j = (i + 1) % corners.length;
    const [pa, pb] = [projected[i]!, projected[j]!];
    const b = corners[j]!;
    if (pa.depth >= near) out.push(pa);
    if (pa.depth >= near !== pb.depth >= near) {
      // A hair in front of the plane, so rounding never puts the cut behind it.
      const t = (near * (1 + 1e-9) - pa.depth) / (pb.depth - pa.depth);
      const cut: Vec3 = [
        a[0] + t * (b[0] - a[0]),
        a[1] + t * (b[1] - a[1]),
        a[2] + t * (b[2] - a[2]),
      ];
      out.push(frame.project(cut));
    }
  });
  return out.filter((p) => p.visible);
}

/** Adds the segment a–b, cut at the near plane, to the current path (nothing if none of it shows). */
export function segmentTo(pen: Pen, frame: SpaceFrame, a: Vec3, b: Vec3): void {
  const cut = clipSegment(frame.camera, a, b);
  if (!cut) return;
  // An end cut exactly at the near plane may round to a hair behind it: a hair along the
  // segment brings it back in front, so a line crossing the plane is never lost.
  const seen = (p: Vec3, towards: Vec3) => {
    const at = frame.project(p);
    if (at.visible) return at;
    const t = 1e-9;
    return frame.project([
      p[0] + t * (towards[0] - p[0]),
      p[1] + t * (towards[1] - p[1]),
      p[2] + t * (towards[2] - p[2]),
    ]);
  };
  const p = seen(cut[0], cut[1]);
  const q = seen(cut[1], cut[0]);
  if (!p.visible || !q.visible) return;
  pen.moveTo(p.x, p.y);
  pen.lineTo(q.x, q.y);
}

/** The ground: a faint floor, its lines, and the axes x, y (on it) and z (up from the origin). */
function drawGround(pen: Pen, frame: SpaceFrame, g: Ground): void {
  const th = frame.theme;
  const floor = clippedPolygon(frame, [
    [g.x0, g.y0, 0],
    [g.x1, g.y0, 0],
    [g.x1, g.y1, 0],
    [g.x0, g.y1, 0],
  ]);
  pen.save();
  if (floor.length >= 3) {
    pen.fillStyle = th.gridMinor;
    pen.globalAlpha = 0.6;
    pen.beginPath();
    floor.forEach((p, i) => (i === 0 ? pen.moveTo(p.x, p.y) : pen.lineTo(p.x, p.y)));
    pen.closePath();
    pen.fill();
    pen.globalAlpha = 1;
  }
  pen.strokeStyle = th.gridMajor;
  pen.lineWidth = 1;
  pen.beginPath();
  const count = (a: number, b: number) => Math.round((b - a) / g.step);
  for (let i = 0; i <= count(g.x0, g.x1); i++) {
    const x = g.x0 + i * g.step;
    if (Math.abs(x) < g.step / 2) continue;
    segmentTo(pen, frame, [x, g.y0, 0], [x, g.y1, 0]);
  }
  for (let i = 0; i <= count(g.y0, g.y1); i++) {
    const y = g.y0 + i * g.step;
    if (Math.abs(y) < g.step / 2) continue;
    segmentTo(pen, frame, [g.x0, y, 0], [g.x1, y, 0]);
  }
  pen.stroke();
  pen.restore();
  drawSpaceAxes(pen, frame, g);
}

/** The axes through the origin with arrow heads, their names, and numbers along x, y and z. */
function drawSpaceAxes(pen: Pen, frame: SpaceFrame, g: Ground): void {
  const th = frame.theme;
  const k = th.strokeScale;
  const ends: readonly [Vec3, Vec3, string][] = [
    [[g.x0, 0, 0], [g.x1, 0, 0], 'x'],
    [[0, g.y0, 0], [0, g.y1, 0], 'y'],
    [[0, 0, 0], [0, 0, g.top], 'z'],
  ];
  pen.save();
  pen.strokeStyle = th.axis;
  pen.lineWidth = 1.25 * k;
  pen.beginPath();
  for (const [from, to] of ends) segmentTo(pen, frame, from, to);
  pen.stroke();
  const font = `italic ${th.fontSize + 1}px ${th.fontFamily}`;
  const numbers = `${th.fontSize}px ${th.fontFamily}`;
  ends.forEach(([, to, name], axis) => {
    const unit: Vec3 = [axis === 0 ? 1 : 0, axis === 1 ? 1 : 0, axis === 2 ? 1 : 0];
    const at = (s: number): Vec3 => [unit[0] * s, unit[1] * s, unit[2] * s];
    const length = to[axis]!;
    const tip = frame.project(to);
    const back = frame.project(at(length - g.step * 0.5));
    if (tip.visible && back.visible)
      drawArrow(pen, [back.x, back.y], [tip.x, tip.y], th.axis, 1.25 * k);
    const label = frame.project(at(length + g.step * 0.35));
    if (label.visible) {
      const w = frame.measure(name, font);
      haloText(
        pen,
        name,
        label.x - w / 2,
        label.y + th.fontSize / 2,
        th.label,
        th.background,
        font,
      );
    }
    tickNumbers(pen, frame, g, axis, at, numbers);
  });
  pen.restore();
}

/** Numbers at the ground lines along one axis (z: at each step up), as many as fit. */
function tickNumbers(
  pen: Pen,
  frame: SpaceFrame,
  g: Ground,
  axis: number,
  at: (s: number) => Vec3,
  font: string,
): void {
  const th = frame.theme;
  const o = frame.project([0, 0, 0]);
  const one = frame.project(at(g.step));
  if (!o.visible || !one.visible) return;
  const spacing = Math.hypot(one.x - o.x, one.y - o.y);
  const [lo, hi] = axis === 0 ? [g.x0, g.x1] : axis === 1 ? [g.y0, g.y1] : [0, g.top];
  const widest = Math.max(tickLabel(lo, g.step).length, tickLabel(hi, g.step).length);
  const every = labelEvery(spacing, widest * th.fontSize * 0.6);
  pen.fillStyle = th.label;
  pen.font = font;
  pen.textAlign = axis === 2 ? 'right' : 'center';
  pen.textBaseline = axis === 2 ? 'middle' : 'top';
  const first = Math.ceil(lo / g.step);
  // The last line is the arrow's and the name's.
  const last = Math.floor(hi / g.step) - 1;
  for (let i = first; i <= last; i++) {
    if (i === 0 || i % every !== 0) continue;
    const p = frame.project(at(i * g.step));
    if (!p.visible) continue;
    if (axis === 2) pen.fillText(tickLabel(i * g.step, g.step), p.x - 6, p.y);
    else pen.fillText(tickLabel(i * g.step, g.step), p.x, p.y + 4);
  }
}

/**
 * The view's backdrop: in the orbit view the ground and the axes; in a draughtsman's view the
 * plane's grid of its two coordinates, with their names.
 */
export function drawSpaceBackdrop(pen: Pen, frame: SpaceFrame, ground: Ground): void {
  const th = frame.theme;
  const cam = frame.camera;
  if (frame.kind !== 'orbit') {
    drawGrid(pen, planeCameraOf(cam, frame.kind), th, VIEW_AXIS_NAMES[frame.kind]);
    return;
  }
  pen.save();
  pen.fillStyle = th.background;
  pen.fillRect(0, 0, cam.width, cam.height);
  pen.restore();
  drawGround(pen, frame, ground);
}

/** The view's name in its top left corner ("Top  x, y"). */
export function drawViewName(pen: Pen, frame: SpaceFrame, text: string): void {
  const th = frame.theme;
  const font = `600 ${th.fontSize}px ${th.fontFamily}`;
  haloText(pen, text, 8, 8 + th.fontSize + 2, th.label, th.background, font);
}

/**
 * Adds a polyline through world points (x0, y0, z0, x1, …) to a fresh path and strokes it:
 * pieces behind the near plane are left out, each cut exactly where it crosses. With `ground`,
 * the points' shadow on z = 0 instead.
 */
export function strokePolyline3(
  pen: Pen,
  frame: SpaceFrame,
  xyz: ArrayLike<number>,
  count = Math.floor(xyz.length / 3),
  ground = false,
): void {
  const point = (i: number): Vec3 => [xyz[3 * i]!, xyz[3 * i + 1]!, ground ? 0 : xyz[3 * i + 2]!];
  pen.beginPath();
  let previous: ScreenPoint | undefined;
  let down = false;
  for (let i = 0; i < count; i++) {
    const p = frame.project(point(i));
    if (p.visible && previous?.visible) {
      if (!down) pen.moveTo(previous.x, previous.y);
      pen.lineTo(p.x, p.y);
      down = true;
    } else if (i > 0 && (p.visible || previous?.visible)) {
      // One end behind the eye: the part in front, cut at the near plane.
      segmentTo(pen, frame, point(i - 1), point(i));
      down = false;
    }
    previous = p;
  }
  pen.stroke();
}

/** A point or handle that drops a line to the ground. */
export interface DropPoint {
  readonly position: Vec3;
  readonly color: string;
}

/**
 * Dashed lines from each point straight down (or up) to the ground z = 0, with a small ring
 * where it lands: what lets the eye read a depth the picture flattens. None in the top view,
 * where each line is seen end on.
 */
export function drawDropLines(pen: Pen, frame: SpaceFrame, points: readonly DropPoint[]): void {
  if (frame.kind === 'top') return;
  const th = frame.theme;
  const k = th.strokeScale;
  pen.save();
  pen.lineWidth = 1.25 * k;
  pen.setLineDash([4 * k, 3 * k]);
  for (const { position: p, color } of points) {
    if (!(p[2] !== 0) || !p.every(Number.isFinite)) continue;
    pen.strokeStyle = color;
    pen.globalAlpha = 0.75;
    pen.beginPath();
    segmentTo(pen, frame, p, [p[0], p[1], 0]);
    pen.stroke();
    const foot = frame.project([p[0], p[1], 0]);
    if (!foot.visible) continue;
    pen.setLineDash([]);
    pen.beginPath();
    pen.arc(foot.x, foot.y, 3 * k, 0, Math.PI * 2);
    pen.stroke();
    pen.setLineDash([4 * k, 3 * k]);
  }
  pen.restore();
}

/** An arrow between two world points (a tangent, a frame vector); nothing if an end is hidden. */
export function drawArrow3(
  pen: Pen,
  frame: SpaceFrame,
  from: Vec3,
  to: Vec3,
  color: string,
  width: number,
  dash: readonly number[] = [],
): void {
  const a = frame.project(from);
  const b = frame.project(to);
  if (a.visible && b.visible) drawArrow(pen, [a.x, a.y], [b.x, b.y], color, width, dash);
}

/** Something drawn at a point, in the painter's order with the rest (a handle, Q(t), a glyph). */
export interface DepthItem {
  readonly position: Vec3;
  /** Draws the item at its projected point (always a visible one). */
  draw(pen: Pen, at: ScreenPoint): void;
}

/**
 * Draws the items farthest first, so the nearer are drawn over the farther; items behind the
 * eye are left out. Returns the indices in the order drawn.
 */
export function drawInDepthOrder(
  pen: Pen,
  frame: SpaceFrame,
  items: readonly DepthItem[],
): number[] {
  const at = items.map((item) => frame.project(item.position));
  const order = paintersOrder(at.map((p) => (p.visible ? p.depth : NaN))).filter(
    (i) => at[i]!.visible,
  );
  for (const i of order) items[i]!.draw(pen, at[i]!);
  return order;
}

/** A handle as the picture shows it. */
export interface SpaceMark {
  readonly position: Vec3;
  readonly label: string;
  readonly color: string;
  readonly shape?: HandleShape;
  readonly emphasis?: HandleStyle['emphasis'];
  /** Leave the name out (many handles: only the one in hand is named). */
  readonly unlabelled?: boolean;
}

/** A handle's radius in px: the plane's, grown a little with projector strokes. */
export function markRadius(theme: Theme, shape: HandleShape = 'point'): number {
  return (shape === 'tangent' ? 6 : 7) * Math.sqrt(theme.strokeScale);
}

/** A name to write beside a point, on top of every mark (drawLabels). */
export interface SpaceLabel {
  readonly text: string;
  readonly color: string;
  /** The point's place on the screen. */
  readonly x: number;
  readonly y: number;
}

/**
 * A handle as a depth item: its disc (or diamond); its name, unless it is unlabelled, is handed
 * to `labels` for drawLabels to write over every mark.
 */
export function markItem(frame: SpaceFrame, mark: SpaceMark, labels?: SpaceLabel[]): DepthItem {
  const th = frame.theme;
  return {
    position: mark.position,
    draw(pen, at) {
      drawHandle(pen, [at.x, at.y], {
        color: mark.color,
        ring: th.handleRing,
        radius: markRadius(th, mark.shape),
        shape: mark.shape ?? 'point',
        emphasis: mark.emphasis ?? 'none',
      });
      if (!mark.unlabelled) labels?.push({ text: mark.label, color: mark.color, x: at.x, y: at.y });
    },
  };
}

/**
 * Points' names, up and to the right of each as a rule (labelPlacement.ts keeps them inside the
 * view), with a halo in the background colour (shapes.ts fillHalo, as haloText draws one) — all in one font,
 * set once: a drag writes every name of every view on every frame, and each change of a
 * canvas's font is parsed anew.
 */
export function drawLabels(pen: Pen, frame: SpaceFrame, labels: readonly SpaceLabel[]): void {
  if (labels.length === 0) return;
  const th = frame.theme;
  const k = th.strokeScale;
  const font = `700 ${th.fontSize + 2}px ${th.fontFamily}`;
  const spots = labels.map((l) =>
    placeLabel(
      [l.x, l.y],
      frame.measure(l.text, font),
      th.fontSize + 2,
      { dx: 10 * k, dy: 6 * k },
      frame.camera,
    ),
  );
  pen.save();
  pen.font = font;
  pen.textAlign = 'left';
  pen.textBaseline = 'bottom';
  pen.fillStyle = th.background;
  labels.forEach((l, i) => fillHalo(pen, l.text, spots[i]!.x, spots[i]!.y));
  labels.forEach((l, i) => {
    pen.fillStyle = l.color;
    pen.fillText(l.text, spots[i]!.x, spots[i]!.y);
  });
  pen.restore();
}

/** The moving point Q(t) as a depth item: the plane's ring and label. */
export function movingPointItem(frame: SpaceFrame, position: Vec3, label: string): DepthItem {
  const th = frame.theme;
  return {
    position,
    draw: (pen, at) => drawMovingPoint(pen, [at.x, at.y], label, th, th.strokeScale, 6, -8),
  };
}

/** How a glyph sits: forward along the path, right level with the ground, top up. */
export interface GlyphPose {
  readonly forward: Vec3;
  readonly right: Vec3;
  readonly top: Vec3;
}

/**
 * A dart riding a path, `size` px long at its own depth: a body pointing forward with a fin on
 * its top, so which way it flies and which way is up both read in any view.
 */
export function glyphItem(
  frame: SpaceFrame,
  position: Vec3,
  pose: GlyphPose,
  color: string,
  size: number,
): DepthItem {
  const th = frame.theme;
  return {
    position,
    draw(pen, at) {
      const l = size / Math.max(1e-9, pixelsPerUnit(frame.camera, at.depth));
      const { forward: f, right: r, top: u } = pose;
      const p = (a: number, b: number, c: number): Vec3 => [
        position[0] + l * (a * f[0] + b * r[0] + c * u[0]),
        position[1] + l * (a * f[1] + b * r[1] + c * u[1]),
        position[2] + l * (a * f[2] + b * r[2] + c * u[2]),
      ];
      const body = [p(0.6, 0, 0), p(-0.4, 0.42, 0), p(-0.2, 0, 0), p(-0.4, -0.42, 0)];
      const fin = [p(0.1, 0, 0), p(-0.4, 0, 0), p(-0.4, 0, 0.38)];
      pen.save();
      pen.lineJoin = 'round';
      pen.lineWidth = 1.5 * th.strokeScale;
      pen.strokeStyle = th.handleRing;
      for (const [shape, alpha] of [
        [body, 1],
        [fin, 0.8],
      ] as const) {
        const pts = shape.map(frame.project);
        if (!pts.every((q) => q.visible)) continue;
        pen.globalAlpha = alpha;
        pen.fillStyle = color;
        pen.beginPath();
        pts.forEach((q, i) => (i === 0 ? pen.moveTo(q.x, q.y) : pen.lineTo(q.x, q.y)));
        pen.closePath();
        pen.fill();
        pen.globalAlpha = 1;
        pen.stroke();
      }
      pen.restore();
    },
  };
}

/** A circle in space: centre, radius, and two orthonormal directions of its plane. */
export function strokeCircle3(
  pen: Pen,
  frame: SpaceFrame,
  centre: Vec3,
  radius: number,
  u: Vec3,
  v: Vec3,
  segments = 96,
): void {
  const xyz = new Float64Array(3 * (segments + 1));
  for (let i = 0; i <= segments; i++) {
    const a = (2 * Math.PI * i) / segments;
    const [c, s] = [Math.cos(a) * radius, Math.sin(a) * radius];
    for (let j = 0; j < 3; j++) xyz[3 * i + j] = centre[j as 0] + c * u[j as 0] + s * v[j as 0];
  }
  strokePolyline3(pen, frame, xyz, segments + 1);
}
