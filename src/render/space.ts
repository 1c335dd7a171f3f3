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
import type { DraughtsmanView, ManyProjector, OrbitCamera, ScreenPoint } from './camera3d';
import {
  NEAR_FRACTION,
  VIEW_AXES,
  clipSegment,
  manyProjector,
  paintersOrder,
  pixelsPerUnit,
  projector,
} from './camera3d';
import { axisNameBoxes, drawGrid, labelEvery, tickLabel } from './drawGrid';
import type { Box, LabelObstacles } from './labelPlacement';
import { placeLabels } from './labelPlacement';
import { labelStampOf } from './labelSprites';
import type { Theme } from './palette';
import type { Pen } from './pen';
import type { HandleShape, HandleStyle } from './shapes';
import { drawArrow, drawHandle, drawMovingRing, fillHalo, haloText } from './shapes';

/** Which view a picture is: the orbit camera's, or one of the draughtsman's. */
export type SpaceViewKind = 'orbit' | DraughtsmanView;

/** One view's projection, worked out once per paint, and what drawing in it needs. */
export interface SpaceFrame {
  readonly kind: SpaceViewKind;
  readonly camera: OrbitCamera;
  readonly project: (p: Vec3) => ScreenPoint;
  /** The same for many points at once, into an array of numbers (camera3d.ts manyProjector). */
  readonly projectMany: ManyProjector;
  readonly theme: Theme;
  /** A label's width in px (a Pen cannot measure text): the UI passes a real measure. */
  readonly measure: (text: string, font: string) => number;
}

/** A label's width from its length: a digit or letter is about 0.6 em. */
function estimateWidth(text: string, font: string): number {
  return text.length * fontSize(font) * 0.6;
}

/** A CSS font's size in px ("700 15px system-ui" → 15). */
const fontSize = (font: string): number => Number(/(\d+(?:\.\d+)?)px/.exec(font)?.[1] ?? 12);

export function spaceFrame(
  kind: SpaceViewKind,
  camera: OrbitCamera,
  theme: Theme,
  measure: (text: string, font: string) => number = estimateWidth,
): SpaceFrame {
  const project = projector(camera);
  return { kind, camera, project, projectMany: manyProjector(camera), theme, measure };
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
  const cam = frame.camera;
  const pa = frame.project(a);
  const pb = frame.project(b);
  // Both ends clear of the near plane (by more than any rounding of the depth): clipSegment
  // would keep the segment whole, and these are its ends' points, without its lists and basis.
  const clear = NEAR_FRACTION * cam.distance * (1 + 1e-9);
  if (cam.projection === 'orthographic' || (pa.depth >= clear && pb.depth >= clear)) {
    pen.moveTo(pa.x, pa.y);
    pen.lineTo(pb.x, pb.y);
    return;
  }
  const cut = clipSegment(cam, a, b);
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

/** A word the 3D view's ground writes: an axis name or a number at a ground line. */
export interface GroundWord {
  readonly text: string;
  /** Where the text is written from, with the alignment and baseline it is written in. */
  readonly x: number;
  readonly y: number;
  readonly align: 'left' | 'center' | 'right';
  readonly baseline: 'top' | 'middle' | 'bottom';
  readonly font: string;
  /** Its box on the canvas (the font's size high). */
  readonly box: Box;
  /** An axis name (x, y, z), drawn with a halo; else a number. */
  readonly name: boolean;
}

function groundWord(
  frame: SpaceFrame,
  text: string,
  at: readonly [number, number],
  look: Pick<GroundWord, 'align' | 'baseline' | 'font' | 'name'>,
  size: number,
): GroundWord {
  const w = frame.measure(text, look.font);
  const [x, y] = at;
  const left = look.align === 'center' ? x - w / 2 : look.align === 'right' ? x - w : x;
  const top = look.baseline === 'top' ? y : look.baseline === 'middle' ? y - size / 2 : y - size;
  return { text, x, y, ...look, box: { x: left, y: top, w, h: size } };
}

/** The unit step along axis 0, 1 or 2 (x, y, z) as a point at distance s from the origin. */
const alongAxis =
  (axis: number) =>
  (s: number): Vec3 => [axis === 0 ? s : 0, axis === 1 ? s : 0, axis === 2 ? s : 0];

/** The far end of each axis: x and y across the ground's square, z up to its top. */
const axisEnds = (g: Ground): readonly [Vec3, Vec3, string][] => [
  [[g.x0, 0, 0], [g.x1, 0, 0], 'x'],
  [[0, g.y0, 0], [0, g.y1, 0], 'y'],
  [[0, 0, 0], [0, 0, g.top], 'z'],
];

/**
 * The words the 3D view's ground writes — each axis's name past its arrow and the numbers at its
 * lines, as many as fit — with their boxes, keeping only those wholly inside the view: a number
 * or a name cut by the view's edge is left out, never half drawn.
 */
export function groundWords(frame: SpaceFrame, g: Ground): GroundWord[] {
  const th = frame.theme;
  const { width, height } = frame.camera;
  const nameLook = {
    align: 'center',
    baseline: 'bottom',
    font: `italic ${th.fontSize + 1}px ${th.fontFamily}`,
    name: true,
  } as const;
  const words: GroundWord[] = [];
  axisEnds(g).forEach(([, to, name], axis) => {
    const label = frame.project(alongAxis(axis)(to[axis]! + g.step * 0.35));
    const at = [label.x, label.y + th.fontSize / 2] as const;
    if (label.visible) words.push(groundWord(frame, name, at, nameLook, th.fontSize + 1));
    words.push(...tickNumbers(frame, g, axis));
  });
  const inside = (b: Box) => b.x >= 0 && b.y >= 0 && b.x + b.w <= width && b.y + b.h <= height;
  return words.filter((w) => inside(w.box));
}

/** The axes through the origin with arrow heads, their names, and numbers along x, y and z. */
function drawSpaceAxes(pen: Pen, frame: SpaceFrame, g: Ground): void {
  const th = frame.theme;
  const k = th.strokeScale;
  const ends = axisEnds(g);
  pen.save();
  pen.strokeStyle = th.axis;
  pen.lineWidth = 1.25 * k;
  pen.beginPath();
  for (const [from, to] of ends) segmentTo(pen, frame, from, to);
  pen.stroke();
  ends.forEach(([, to], axis) => {
    const length = to[axis]!;
    const tip = frame.project(to);
    const back = frame.project(alongAxis(axis)(length - g.step * 0.5));
    if (tip.visible && back.visible)
      drawArrow(pen, [back.x, back.y], [tip.x, tip.y], th.axis, 1.25 * k);
  });
  for (const w of groundWords(frame, g)) {
    if (w.name) {
      // Written from its box's bottom left, as haloText writes.
      haloText(pen, w.text, w.box.x, w.box.y + w.box.h, th.label, th.background, w.font);
      continue;
    }
    pen.fillStyle = th.label;
    pen.font = w.font;
    pen.textAlign = w.align;
    pen.textBaseline = w.baseline;
    pen.fillText(w.text, w.x, w.y);
  }
  pen.restore();
}

/** Numbers at the ground lines along one axis (z: at each step up), as many as fit. */
function tickNumbers(frame: SpaceFrame, g: Ground, axis: number): GroundWord[] {
  const th = frame.theme;
  const at = alongAxis(axis);
  const o = frame.project([0, 0, 0]);
  const one = frame.project(at(g.step));
  if (!o.visible || !one.visible) return [];
  const spacing = Math.hypot(one.x - o.x, one.y - o.y);
  const [lo, hi] = axis === 0 ? [g.x0, g.x1] : axis === 1 ? [g.y0, g.y1] : [0, g.top];
  const widest = Math.max(tickLabel(lo, g.step).length, tickLabel(hi, g.step).length);
  const every = labelEvery(spacing, widest * th.fontSize * 0.6);
  const look = {
    align: axis === 2 ? 'right' : 'center',
    baseline: axis === 2 ? 'middle' : 'top',
    font: `${th.fontSize}px ${th.fontFamily}`,
    name: false,
  } as const;
  const first = Math.ceil(lo / g.step);
  // The last line is the arrow's and the name's.
  const last = Math.floor(hi / g.step) - 1;
  const words: GroundWord[] = [];
  for (let i = first; i <= last; i++) {
    if (i === 0 || i % every !== 0) continue;
    const p = frame.project(at(i * g.step));
    if (!p.visible) continue;
    const place: [number, number] = axis === 2 ? [p.x - 6, p.y] : [p.x, p.y + 4];
    words.push(groundWord(frame, tickLabel(i * g.step, g.step), place, look, th.fontSize));
  }
  return words;
}

/**
 * The view's backdrop: in the orbit view the ground and the axes; in a draughtsman's view the
 * plane's grid of its two coordinates, with their names, kept off the view's name (`viewName`,
 * drawn in the corner later by drawViewName).
 */
export function drawSpaceBackdrop(
  pen: Pen,
  frame: SpaceFrame,
  ground: Ground,
  viewName?: string,
): void {
  const th = frame.theme;
  const cam = frame.camera;
  if (frame.kind !== 'orbit') {
    const corner = viewName === undefined ? undefined : viewNameBox(frame, viewName);
    drawGrid(pen, planeCameraOf(cam, frame.kind), th, VIEW_AXIS_NAMES[frame.kind], corner);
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
  haloText(pen, text, 8, 8 + th.fontSize + 2, th.label, th.background, viewNameFont(th));
}

const viewNameFont = (th: Theme) => `600 ${th.fontSize}px ${th.fontFamily}`;

/** The view's name's box in its corner (drawViewName): points' names and the grid's keep off it. */
export function viewNameBox(frame: SpaceFrame, text: string): Box {
  const th = frame.theme;
  const w = frame.measure(text, viewNameFont(th));
  return { x: 8, y: 8, w, h: th.fontSize + 2 };
}

/**
 * Everything drawViewName may ink: its box with room for the halo and for glyphs that reach
 * past the type's size (the UI keeps the name as a bitmap of this box).
 */
export function viewNameInk(frame: SpaceFrame, text: string): Box {
  const b = viewNameBox(frame, text);
  const pad = 2 + frame.theme.fontSize / 2;
  return { x: b.x - pad, y: b.y - pad, w: b.w + 2 * pad, h: b.h + 2 * pad };
}

/** Screen points of the last polyline (x, y, depth, visible), reused from frame to frame. */
let polylineScreen = new Float64Array(0);

/**
 * Adds a polyline through world points (x0, y0, z0, x1, …) to a fresh path and strokes it:
 * pieces behind the near plane are left out, each cut exactly where it crosses. With `ground`,
 * the points' shadow on z = 0 instead. The points are projected into one reused array: a drag
 * strokes every view's polylines on every frame, and an object a point was most of what a frame
 * allocated.
 */
export function strokePolyline3(
  pen: Pen,
  frame: SpaceFrame,
  xyz: ArrayLike<number>,
  count = Math.floor(xyz.length / 3),
  ground = false,
): void {
  const point = (i: number): Vec3 => [xyz[3 * i]!, xyz[3 * i + 1]!, ground ? 0 : xyz[3 * i + 2]!];
  if (polylineScreen.length < 4 * count) polylineScreen = new Float64Array(4 * count);
  const at = frame.projectMany(xyz, count, polylineScreen, ground);
  pen.beginPath();
  let down = false;
  for (let i = 0; i < count; i++) {
    const seen = at[4 * i + 3] === 1;
    const before = i > 0 && at[4 * i - 1] === 1;
    if (seen && before) {
      if (!down) pen.moveTo(at[4 * i - 4]!, at[4 * i - 3]!);
      pen.lineTo(at[4 * i]!, at[4 * i + 1]!);
      down = true;
    } else if (i > 0 && (seen || before)) {
      // One end behind the eye: the part in front, cut at the near plane.
      segmentTo(pen, frame, point(i - 1), point(i));
      down = false;
    }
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
 * where each line is seen end on. The points of one colour are one dashed path and one path of
 * rings, a stroke each (the dash starts afresh on every line all the same): a drag draws every
 * point's line in three views every frame, two strokes and two dash patterns a point before.
 */
export function drawDropLines(pen: Pen, frame: SpaceFrame, points: readonly DropPoint[]): void {
  if (frame.kind === 'top') return;
  const th = frame.theme;
  const k = th.strokeScale;
  const dropping = points.filter(({ position: p }) => p[2] !== 0 && p.every(Number.isFinite));
  pen.save();
  pen.lineWidth = 1.25 * k;
  pen.globalAlpha = 0.75;
  for (const color of new Set(dropping.map((d) => d.color))) {
    const feet: ScreenPoint[] = [];
    pen.strokeStyle = color;
    pen.setLineDash([4 * k, 3 * k]);
    pen.beginPath();
    for (const { position: p, color: c } of dropping) {
      if (c !== color) continue;
      const ground: Vec3 = [p[0], p[1], 0];
      segmentTo(pen, frame, p, ground);
      const foot = frame.project(ground);
      if (foot.visible) feet.push(foot);
    }
    pen.stroke();
    if (feet.length === 0) continue;
    pen.setLineDash([]);
    pen.beginPath();
    for (const foot of feet) {
      pen.moveTo(foot.x + 3 * k, foot.y);
      pen.arc(foot.x, foot.y, 3 * k, 0, Math.PI * 2);
    }
    pen.stroke();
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
  /** Its name, written after every item by drawLabels, where it keeps off the others. */
  readonly label?: LabelText;
}

/**
 * Draws the items farthest first, so the nearer are drawn over the farther; items behind the
 * eye are left out. The names of those drawn go to `labels`, at their points, for drawLabels.
 * Returns the indices in the order drawn.
 */
export function drawInDepthOrder(
  pen: Pen,
  frame: SpaceFrame,
  items: readonly DepthItem[],
  labels?: SpaceLabel[],
): number[] {
  const at = items.map((item) => frame.project(item.position));
  const order = paintersOrder(at.map((p) => (p.visible ? p.depth : NaN))).filter(
    (i) => at[i]!.visible,
  );
  for (const i of order) {
    const item = items[i]!;
    const p = at[i]!;
    item.draw(pen, p);
    if (item.label) labels?.push({ ...item.label, x: p.x, y: p.y });
  }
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

/** A point's name as written: its text, colour, font and distance from the point. */
export interface LabelText {
  readonly text: string;
  readonly color: string;
  /** Default: the handles' bold type, two px above the theme's size. */
  readonly font?: string;
  /** How far from the point the name starts (default the handles' 10 × 6 px, × strokeScale). */
  readonly offset?: { readonly dx: number; readonly dy: number };
}

/** A name to write beside a point, on top of every mark (drawLabels). */
export interface SpaceLabel extends LabelText {
  /** The point's place on the screen. */
  readonly x: number;
  readonly y: number;
}

/** A handle as a depth item: its disc (or diamond), and its name unless it is unlabelled. */
export function markItem(frame: SpaceFrame, mark: SpaceMark): DepthItem {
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
    },
    label: mark.unlabelled ? undefined : { text: mark.label, color: mark.color },
  };
}

/**
 * What a view's names keep off: the view's own words — in the 3D view the ground's axis names
 * (and, if there is room, its numbers), in a draughtsman's view the plane grid's axis names — the
 * view's name in its corner, and every point's mark.
 */
export function labelObstacles(
  frame: SpaceFrame,
  ground: Ground,
  points: readonly { readonly x: number; readonly y: number }[],
  viewName?: string,
): LabelObstacles {
  return withPoints(frame.theme, viewObstacles(frame, ground, viewName), points);
}

/**
 * The part of labelObstacles that is the view's own (its words and its name): the same while the
 * camera, the ground and the theme are (a drag of a point), so the UI keeps it.
 */
export function viewObstacles(
  frame: SpaceFrame,
  ground: Ground,
  viewName?: string,
): Required<LabelObstacles> {
  const hard: Box[] = [];
  const soft: Box[] = [];
  const corner = viewName === undefined ? undefined : viewNameBox(frame, viewName);
  if (frame.kind === 'orbit') {
    for (const w of groundWords(frame, ground)) (w.name ? hard : soft).push(w.box);
  } else hard.push(...axisNameBoxes(planeCameraOf(frame.camera, frame.kind), frame.theme, corner));
  if (corner) hard.push(corner);
  return { hard, soft };
}

/** A view's own obstacles and a box round every point's mark. */
export function withPoints(
  th: Theme,
  view: Required<LabelObstacles>,
  points: readonly { readonly x: number; readonly y: number }[],
): LabelObstacles {
  const hard = view.hard.slice();
  const r = markRadius(th) + 2;
  for (const p of points) hard.push({ x: p.x - r, y: p.y - r, w: 2 * r, h: 2 * r });
  return { hard, soft: view.soft };
}

/**
 * Points' names, up and to the right of each as a rule, elsewhere near it when that spot would
 * leave the view or cover another name, a point or one of the view's own words (labelPlacement.ts
 * placeLabels; `obstacles`, from labelObstacles), with a halo in the background colour (shapes.ts
 * haloText: on a screen each name is copied from its bitmap). Elsewhere the font is set only when
 * it changes, and the first one is left set: each change of a canvas's font is parsed anew.
 */
export function drawLabels(
  pen: Pen,
  frame: SpaceFrame,
  labels: readonly SpaceLabel[],
  obstacles: LabelObstacles = { hard: [] },
): void {
  if (labels.length === 0) return;
  const th = frame.theme;
  const k = th.strokeScale;
  const handleFont = `700 ${th.fontSize + 2}px ${th.fontFamily}`;
  const fontOf = (l: SpaceLabel) => l.font ?? handleFont;
  const spots = placeLabels(
    labels.map((l) => ({
      at: [l.x, l.y] as const,
      w: frame.measure(l.text, fontOf(l)),
      h: fontSize(fontOf(l)),
      offset: l.offset ?? { dx: 10 * k, dy: 6 * k },
    })),
    frame.camera,
    obstacles,
  );
  // A screen's canvas copies each name with its halo from a bitmap (labelSprites.ts): nine
  // texts a name in every view on every frame of a drag, otherwise.
  if (labelStampOf(pen)) {
    labels.forEach((l, i) => {
      haloText(pen, l.text, spots[i]!.x, spots[i]!.y, l.color, th.background, fontOf(l));
    });
    return;
  }
  // Other pens (the exports) write every halo, then every name over them. The first name's font
  // is set before the save and so stays: a canvas keeps it from frame to frame, and setting the
  // font it has is free, where any other is parsed anew.
  let font = fontOf(labels[0]!);
  pen.font = font;
  pen.save();
  pen.textAlign = 'left';
  pen.textBaseline = 'bottom';
  const write = (l: SpaceLabel, i: number, color: string, ink: typeof fillHalo) => {
    if (font !== fontOf(l)) pen.font = font = fontOf(l);
    pen.fillStyle = color;
    ink(pen, l.text, spots[i]!.x, spots[i]!.y);
  };
  labels.forEach((l, i) => write(l, i, th.background, fillHalo));
  labels.forEach((l, i) => write(l, i, l.color, (p, t, x, y) => p.fillText(t, x, y)));
  pen.restore();
}

/** The moving point Q(t) as a depth item: the plane's ring; its name goes with the others. */
export function movingPointItem(frame: SpaceFrame, position: Vec3, label: string): DepthItem {
  const th = frame.theme;
  const k = th.strokeScale;
  return {
    position,
    draw: (pen, at) => drawMovingRing(pen, [at.x, at.y], th, k, 6),
    label: {
      text: label,
      color: th.point,
      font: `600 ${th.fontSize + 1}px ${th.fontFamily}`,
      offset: { dx: 10 * k, dy: 8 * k },
    },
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
