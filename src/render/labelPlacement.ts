/**
 * Where a point's name goes beside it: up and to the right as a rule, in another corner when
 * that one would leave the canvas or cover one of the view's own words (the axis names).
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
  offset: { readonly dx: number; readonly dy: number },
  view: { readonly width: number; readonly height: number },
  avoid: readonly Box[] = [],
): LabelSpot {
  const [ax, ay] = at;
  const { dx, dy } = offset;
  const corners: Vec2[] = [
    [ax + dx, ay - dy],
    [ax - dx - w, ay - dy],
    [ax + dx, ay + dy + h],
    [ax - dx - w, ay + dy + h],
  ];
  const spot = ([x, y]: Vec2): LabelSpot => ({ x, y, box: { x, y: y - h, w, h } });
  const inside = (s: LabelSpot): boolean =>
    s.box.x >= 2 && s.box.y >= 2 && s.box.x + w <= view.width - 2 && s.box.y + h <= view.height - 2;
  const spots = corners.map(spot);
  const clear = spots.find((s) => inside(s) && !avoid.some((b) => overlaps(s.box, b)));
  if (clear) return clear;
  const within = spots.find(inside);
  if (within) return within;
  const x = Math.min(Math.max(corners[0]![0], 2), Math.max(2, view.width - 2 - w));
  const y = Math.min(Math.max(corners[0]![1], h + 2), Math.max(h + 2, view.height - 2));
  return spot([x, y]);
}
