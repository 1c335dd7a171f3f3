import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { convexHull, cross, sub, type Vec2 } from '../../src/math';

describe('convexHull', () => {
  it('returns the corners counter-clockwise, dropping inner and collinear points', () => {
    const hull = convexHull([
      [0, 0],
      [2, 0],
      [1, 0],
      [2, 2],
      [0, 2],
      [1, 1],
    ]);
    expect(hull).toEqual([
      [0, 0],
      [2, 0],
      [2, 2],
      [0, 2],
    ]);
  });
  it('handles fewer than three points and repeated points', () => {
    expect(convexHull([])).toEqual([]);
    expect(convexHull([[1, 2]])).toEqual([[1, 2]]);
    expect(
      convexHull([
        [3, 3],
        [1, 1],
      ]),
    ).toEqual([
      [1, 1],
      [3, 3],
    ]);
    expect(
      convexHull([
        [1, 1],
        [1, 1],
        [1, 1],
      ]),
    ).toEqual([[1, 1]]);
  });
  it('contains every input point (property)', () => {
    const point = fc.tuple(fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 }));
    fc.assert(
      fc.property(fc.array(point, { minLength: 3, maxLength: 12 }), (pts) => {
        const hull = convexHull(pts as Vec2[]);
        if (hull.length < 3) return;
        for (const p of pts as Vec2[]) {
          for (let i = 0; i < hull.length; i++) {
            const a = hull[i]!;
            const b = hull[(i + 1) % hull.length]!;
            expect(cross(sub(b, a), sub(p, a))).toBeGreaterThanOrEqual(0);
          }
        }
      }),
      { numRuns: 1000 },
    );
  });
});
