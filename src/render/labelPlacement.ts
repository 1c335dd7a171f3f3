/**
 * Where a point's name goes beside it: up and to the right as a rule, in another corner when
 * that one would leave the canvas or cover one of the view's own words (the axis names). Many
 * names at once (placeLabels) keep off each other and off the points too, trying spots a little
 * farther out when the four corners are taken.
 */
import type { Vec2 } from '../math/vector';

/** A box on the canvas in CSS px, from its top left corner. */
export interface Box {
  readonly x: number;
  readonly y: number;
  readonly w: number;
  readonly h: number;
}

export function overlaps(a: Box, b: Box): boolean {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

export interface LabelSpot {
  /** Left end and baseline-bottom of the text (haloText draws from there). */
  readonly x: number;
  readonly y: number;
  readonly box: Box;
}

type Offset = { readonly dx: number; readonly dy: number };
type View = { readonly width: number; readonly height: number };

const spotAt = ([x, y]: Vec2, w: number, h: number): LabelSpot => ({
  x,
  y,
  box: { x, y: y - h, w, h },
});

const insideView = (box: Box, view: View): boolean =>
  box.x >= 2 && box.y >= 2 && box.x + box.w <= view.width - 2 && box.y + box.h <= view.height - 2;

/**
 * The spots a label may take, nearest first: the four corners `dx`, `dy` px from the point —
 * upper right, upper left, lower right, lower left — and with `rings` > 1 then the four sides
 * (right, left, above, below), and the same again farther out, ring by ring.
 */
export function labelSpots(at: Vec2, w: number, h: number, offset: Offset, rings = 1): LabelSpot[] {
  const [ax, ay] = at;
  const out: LabelSpot[] = [];
  for (let r = 1; r <= rings; r++) {
    const dx = offset.dx * (1 + 1.5 * (r - 1));
    const dy = offset.dy * (1 + 1.5 * (r - 1));
    const corners: Vec2[] = [
      [ax + dx, ay - dy],
      [ax - dx - w, ay - dy],
      [ax + dx, ay + dy + h],
      [ax - dx - w, ay + dy + h],
    ];
    const sides: Vec2[] = [
      [ax + dx, ay + h / 2],
      [ax - dx - w, ay + h / 2],
      [ax - w / 2, ay - dy],
      [ax - w / 2, ay + dy + h],
    ];
    out.push(
      ...(r === 1 && rings === 1 ? corners : [...corners, ...sides]).map((c) => spotAt(c, w, h)),
    );
  }
  return out;
}

/** The first corner pulled inside the view (no corner fits). */
function pulledIn(at: Vec2, w: number, h: number, offset: Offset, view: View): LabelSpot {
  const x = Math.min(Math.max(at[0] + offset.dx, 2), Math.max(2, view.width - 2 - w));
  const y = Math.min(Math.max(at[1] - offset.dy, h + 2), Math.max(h + 2, view.height - 2));
  return spotAt([x, y], w, h);
}

/**
 * The spot for a label `w` × `h` px beside the point `at`: `dx`, `dy` px away from it (the
 * handle's size), in the first corner — upper right, upper left, lower right, lower left —
 * that lies inside the `width` × `height` view, 2 px in, and clear of every `avoid` box.
 * When none is, the first corner inside the view; when none is, the first corner pulled in.
 */
export function placeLabel(
  at: Vec2,
  w: number,
  h: number,
  offset: Offset,
  view: View,
  avoid: readonly Box[] = [],
): LabelSpot {
  const spots = labelSpots(at, w, h, offset);
  const clear = spots.find(
    (s) => insideView(s.box, view) && !avoid.some((b) => overlaps(s.box, b)),
  );
  return clear ?? spots.find((s) => insideView(s.box, view)) ?? pulledIn(at, w, h, offset, view);
}

/** One of many labels to place: its point, its size and how far from the point it starts. */
export interface LabelRequest {
  readonly at: Vec2;
  readonly w: number;
  readonly h: number;
  readonly offset: Offset;
}

/** What many labels keep off: `hard` boxes if they can at all (names, points), `soft` if there is room (numbers). */
export interface LabelObstacles {
  readonly hard: readonly Box[];
  readonly soft?: readonly Box[];
}

/**
 * Where candidate `i` of labelSpots(at, w, h, offset, rings) puts its text, into `to` (left end and
 * baseline-bottom); false past the last. The same spots in the same order, one at a time: many
 * labels try up to 24 spots each in every view on every frame of a drag.
 */
function spotInto(
  to: { x: number; y: number },
  i: number,
  [ax, ay]: Vec2,
  w: number,
  h: number,
  offset: Offset,
  rings: number,
): boolean {
  const perRing = rings === 1 ? 4 : 8;
  const r = Math.floor(i / perRing) + 1;
  if (r > rings) return false;
  const dx = offset.dx * (1 + 1.5 * (r - 1));
  const dy = offset.dy * (1 + 1.5 * (r - 1));
  const k = i % perRing;
  const right = ax + dx;
  const left = ax - dx - w;
  if (k < 4) {
    to.x = k % 2 === 0 ? right : left;
    to.y = k < 2 ? ay - dy : ay + dy + h;
  } else {
    to.x = k === 4 ? right : k === 5 ? left : ax - w / 2;
    to.y = k < 6 ? ay + h / 2 : k === 6 ? ay - dy : ay + dy + h;
  }
  return true;
}

/** Whether the box (x, top, w, h) overlaps none of `boxes` (overlaps(), written out). */
function clearOf(boxes: readonly Box[], x: number, top: number, w: number, h: number): boolean {
  for (let j = 0; j < boxes.length; j++) {
    const b = boxes[j]!;
    if (x < b.x + b.w && b.x < x + w && top < b.y + b.h && b.y < top + h) return false;
  }
  return true;
}

/**
 * Spots for many labels at once, in order, each inside the view and clear of the labels placed
 * before it and of the obstacles: the nearest spot (of `rings` rings, labelSpots) clear of
 * everything, else the nearest clear of the labels and the hard obstacles (over a number), else
 * placeLabel's choice among the four corners.
 */
export function placeLabels(
  requests: readonly LabelRequest[],
  view: View,
  obstacles: LabelObstacles,
  rings = 3,
): LabelSpot[] {
  const placed: Box[] = [];
  const soft = obstacles.soft ?? [];
  const hard = obstacles.hard;
  const at = { x: 0, y: 0 };
  // The first spot inside the view and clear of the hard boxes, the labels placed and (with
  // `softToo`) the soft ones; undefined if none.
  const nearest = (q: LabelRequest, softToo: boolean): LabelSpot | undefined => {
    for (let i = 0; spotInto(at, i, q.at, q.w, q.h, q.offset, rings); i++) {
      const { x, y } = at;
      const { w, h } = q;
      // The box as spotAt makes it (its top y − h), so each test is insideView's and overlaps'.
      const top = y - h;
      if (!(x >= 2 && top >= 2 && x + w <= view.width - 2 && top + h <= view.height - 2)) continue;
      if (!clearOf(hard, x, top, w, h) || !clearOf(placed, x, top, w, h)) continue;
      if (softToo && !clearOf(soft, x, top, w, h)) continue;
      return spotAt([x, y], w, h);
    }
    return undefined;
  };
  return requests.map((q) => {
    const spot =
      nearest(q, true) ??
      nearest(q, false) ??
      placeLabel(q.at, q.w, q.h, q.offset, view, [...hard, ...placed]);
    placed.push(spot.box);
    return spot;
  });
}
