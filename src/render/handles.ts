/**
 * A plane's movable points as drawn: each a disc (or a tangent's diamond) in its colour with
 * its name beside it, the hovered one and the one in hand emphasised. Past `LABEL_LIMIT` points
 * those on the canvas are drawn in batches of one style and only the hovered or dragged one is
 * named.
 */
import type { Vec2 } from '../math/vector';
import type { Camera } from './camera';
import { worldToScreen } from './camera';
import type { Box } from './labelPlacement';
import { placeLabel } from './labelPlacement';
import type { Theme } from './palette';
import type { Pen } from './pen';
import type { HandleShape, HandleStyle } from './shapes';
import { drawHandle, drawHandles, haloText } from './shapes';

/** What the drawing needs of a handle: its name, place, colour and shape. */
export interface HandleMark {
  readonly label: string;
  readonly position: Vec2;
  readonly color: string;
  readonly shape?: HandleShape;
}

/** Which handles stand out, and the canvas they are drawn on (CSS px). */
export interface HandleScene {
  /** The handle in hand (-1: none). */
  readonly active: number;
  /** The handle under the pointer or focused (-1: none). */
  readonly hovered: number;
  readonly width: number;
  readonly height: number;
  /** Boxes a name keeps off (the axis names, drawGrid's axisNameBoxes). */
  readonly avoid?: readonly Box[];
  /** A text's width in CSS px in `font`; without one, an estimate (an SVG pen measures nothing). */
  readonly measure?: (text: string, font: string) => number;
}

/** Above this many handles only the hovered or dragged one is labelled. */
export const LABEL_LIMIT = 40;

/** A handle's look: its colour and shape; a tangent's diamond a little smaller than a disc. */
function styleOf(hd: HandleMark, th: Theme): Omit<HandleStyle, 'emphasis'> {
  return {
    color: hd.color,
    ring: th.handleRing,
    radius: (hd.shape === 'tangent' ? 6 : 7) * Math.sqrt(th.strokeScale),
    shape: hd.shape ?? 'point',
  };
}

const emphasisOf = (i: number, on: HandleScene): HandleStyle['emphasis'] =>
  i === on.active ? 'active' : i === on.hovered ? 'hover' : 'none';

/**
 * A handle's name: up and to the right of it as a rule, in the first other corner that stays on
 * the canvas and clear of the axis names otherwise (P4 at a phone's right edge, labelPlacement).
 */
export function drawHandleLabel(
  pen: Pen,
  th: Theme,
  hd: HandleMark,
  at: Vec2,
  on: HandleScene,
): void {
  const k = th.strokeScale;
  const size = th.fontSize + 2;
  const font = `700 ${size}px ${th.fontFamily}`;
  const w = on.measure ? on.measure(hd.label, font) : hd.label.length * size * 0.62;
  const spot = placeLabel(at, w, size, { dx: 10 * k, dy: 6 * k }, on, on.avoid ?? []);
  haloText(pen, hd.label, spot.x, spot.y, hd.color, th.background, font);
}

/** One handle, emphasised as `on` says, and its name. */
function drawNamedHandle(
  pen: Pen,
  cam: Camera,
  th: Theme,
  hd: HandleMark,
  i: number,
  on: HandleScene,
): void {
  const at = worldToScreen(cam, hd.position[0], hd.position[1]);
  drawHandle(pen, at, { ...styleOf(hd, th), emphasis: emphasisOf(i, on) });
  drawHandleLabel(pen, th, hd, at, on);
}

/**
 * A plane's handles. Up to `LABEL_LIMIT`, each in order with its name (a later handle lies over
 * an earlier one's name); past it, those on the canvas in batches, then the hovered one and the
 * one in hand on top, the only ones named.
 */
export function drawPlaneHandles(
  pen: Pen,
  cam: Camera,
  th: Theme,
  handles: readonly HandleMark[],
  on: HandleScene,
): void {
  // Past a few dozen points, names would only clutter: name the one in hand.
  if (handles.length > LABEL_LIMIT) {
    drawHandleBatches(pen, cam, th, handles, on);
    for (const i of new Set([on.hovered, on.active])) {
      const hd = handles[i];
      if (hd) drawNamedHandle(pen, cam, th, hd, i, on);
    }
    return;
  }
  handles.forEach((hd, i) => drawNamedHandle(pen, cam, th, hd, i, on));
}

// Screen points of the handles drawn together, grouped by colour and shape; reused.
let batch = new Float64Array(0);

/**
 * Many handles: those on the canvas (but the hovered one and the one in hand, drawn on top
 * after them) in batches of one style, one path each.
 */
function drawHandleBatches(
  pen: Pen,
  cam: Camera,
  th: Theme,
  handles: readonly HandleMark[],
  on: HandleScene,
): void {
  const margin = 16 * th.strokeScale;
  const groups = new Map<string, number[]>();
  handles.forEach((hd, i) => {
    if (i === on.active || i === on.hovered) return;
    const [x, y] = worldToScreen(cam, hd.position[0], hd.position[1]);
    if (!(x > -margin && x < on.width + margin && y > -margin && y < on.height + margin)) return;
    const key = `${hd.shape ?? 'point'} ${hd.color}`;
    let group = groups.get(key);
    if (!group) groups.set(key, (group = []));
    group.push(i);
  });
  for (const group of groups.values()) {
    if (batch.length < 2 * group.length) batch = new Float64Array(4 * group.length);
    group.forEach((i, j) => {
      const hd = handles[i]!;
      const [x, y] = worldToScreen(cam, hd.position[0], hd.position[1]);
      batch[2 * j] = x;
      batch[2 * j + 1] = y;
    });
    drawHandles(pen, batch, group.length, styleOf(handles[group[0]!]!, th));
  }
}
