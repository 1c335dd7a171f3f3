/**
 * Where a derivative plot's verdict ("✓ continuous", "✗ jumps at t = 1") goes: in the top or
 * bottom band of its panel, where its curves are not — the top right as a rule, else further
 * left along the top (clear of the title), then along the bottom.
 */
import type { Box } from '../labelPlacement';
import type { ChainSamples } from '../pictures/chain';

const value = new Float64Array(2);
const other = new Float64Array(2);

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

/**
 * How many pixel columns of `box` a line of the panel passes through, 3 px of room around
 * it: x, y, the speed in the velocity panel, a joint's dashed line and its jump.
 */
export function curvePixelsIn(
  curves: ChainSamples,
  box: Box,
  plot: {
    n: number;
    left: number;
    plotWidth: number;
    order: 0 | 1 | 2;
    Y: (v: number) => number;
  },
): number {
  const { n, left, plotWidth, order, Y } = plot;
  const room = 3;
  const lo = box.y - room;
  const hi = box.y + box.h + room;
  let count = 0;
  for (let px = Math.floor(box.x - room); px <= box.x + box.w + room; px++) {
    const t = ((px - left) / plotWidth) * n;
    if (t < 0 || t > n) continue;
    const seg = Math.min(n - 1, Math.floor(t));
    curves.at(seg, t - seg, order, value);
    // Beside a joint the left segment's end counts too, and the bridge between the two.
    const joint = Math.round(t);
    const jointX = left + (joint / n) * plotWidth;
    // The joint's dashed line (drawn while there are few enough of them) runs top to bottom.
    if (n <= 200 && joint > 0 && joint < n && Math.abs(px - jointX) < 2) {
      count++;
      continue;
    }
    const nearJoint = joint > 0 && joint < n && Math.abs(px - jointX) < 6;
    if (nearJoint) curves.at(joint - 1, 1, order, other);
    else other.set(value);
    const ys: number[] = [];
    for (let c = 0; c < 2; c++) ys.push(Y(value[c]!), Y(other[c]!));
    if (order === 1) ys.push(Y(Math.hypot(value[0]!, value[1]!)));
    const hit = ys.some((y) => y >= lo && y <= hi);
    const bridged =
      nearJoint &&
      [0, 1].some((c) => {
        const [a, b] = [Y(value[c]!), Y(other[c]!)].sort((p, q) => p - q);
        return a! <= hi && b! >= lo;
      });
    if (hit || bridged) count++;
  }
  return count;
}
