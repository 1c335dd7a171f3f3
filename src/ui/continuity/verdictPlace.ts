/**
 * Where a derivative plot's verdict ("✓ continuous", "✗ jumps at t = 1") goes: in the top or
 * bottom band of its panel, where its curves are not — the top right as a rule, else further
 * left along the top (clear of the title), then along the bottom.
 */
import type { Box } from '../../render/labelPlacement';

export interface PanelBox {
  readonly x0: number;
  readonly x1: number;
  readonly y0: number;
  readonly y1: number;
}

/**
 * The box, `w` × `h` px, for the verdict in `panel`: the first spot that `busy` (how much of
 * the curves lies in a box) finds empty; failing that, the least busy one. `titleRight` is
 * where the panel's title ends, in the top band.
 */
export function placeVerdict(
  w: number,
  h: number,
  panel: PanelBox,
  titleRight: number,
  busy: (box: Box) => number,
): Box {
  const inset = 2;
  const spots: Box[] = [];
  const along = (y: number, from: number): void => {
    for (let x = panel.x1 - inset - w; x >= from; x -= Math.max(8, w / 3)) {
      spots.push({ x, y, w, h });
    }
  };
  along(panel.y0 + inset, titleRight + 8);
  along(panel.y1 - inset - h, panel.x0 + inset);
  if (spots.length === 0) return { x: panel.x1 - inset - w, y: panel.y0 + inset, w, h };
  let best = spots[0]!;
  let least = Infinity;
  for (const spot of spots) {
    const n = busy(spot);
    if (n === 0) return spot;
    if (n < least) [best, least] = [spot, n];
  }
  return best;
}
