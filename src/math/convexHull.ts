/** The convex hull of a few points (Andrew's monotone chain), counter-clockwise. */
import type { Vec2 } from './vector.js';

const turn = (o: Vec2, a: Vec2, b: Vec2): number =>
  (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);

/** Hull vertices counter-clockwise, without repeating the first; collinear points dropped. */
export function convexHull(points: readonly Vec2[]): Vec2[] {
  // Sorted, with repeated points dropped (they would otherwise come back twice).
  const sorted = [...points]
    .sort((p, q) => p[0] - q[0] || p[1] - q[1])
    .filter((p, i, all) => i === 0 || p[0] !== all[i - 1]![0] || p[1] !== all[i - 1]![1]);
  if (sorted.length <= 2) return sorted;
  const lower: Vec2[] = [];
  for (const p of sorted) {
    while (lower.length >= 2 && turn(lower[lower.length - 2]!, lower[lower.length - 1]!, p) <= 0) {
      lower.pop();
    }
    lower.push(p);
  }
  const upper: Vec2[] = [];
  for (let i = sorted.length - 1; i >= 0; i--) {
    const p = sorted[i]!;
    while (upper.length >= 2 && turn(upper[upper.length - 2]!, upper[upper.length - 1]!, p) <= 0) {
      upper.pop();
    }
    upper.push(p);
  }
  lower.pop();
  upper.pop();
  return lower.concat(upper);
}
