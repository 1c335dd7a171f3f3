/**
 * The view fits degenerate geometry too: all points equal, on one line, at ±MAX_MAGNITUDE,
 * or 1e-9 apart — the camera stays finite and every point lands inside the canvas.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Vec2 } from '../../src/math';
import { naturalSpline } from '../../src/math';
import { boundsOf, fitCamera, worldToScreen } from '../../src/render/camera';
import { MAX_MAGNITUDE } from '../../src/ui/kit/numberInput';

const W = 640;
const H = 400;

function expectInside(points: readonly Vec2[]): void {
  const cam = fitCamera(boundsOf(points), W, H);
  for (const v of [cam.centerX, cam.centerY, cam.scale]) expect(Number.isFinite(v)).toBe(true);
  expect(cam.scale).toBeGreaterThan(0);
  for (const [x, y] of points) {
    const [sx, sy] = worldToScreen(cam, x, y);
    expect(sx, `x of (${x}, ${y})`).toBeGreaterThanOrEqual(0);
    expect(sx).toBeLessThanOrEqual(W);
    expect(sy, `y of (${x}, ${y})`).toBeGreaterThanOrEqual(0);
    expect(sy).toBeLessThanOrEqual(H);
  }
}

const M = MAX_MAGNITUDE;
const DEGENERATE: Readonly<Record<string, readonly Vec2[]>> = {
  'all points equal': [
    [3, 4],
    [3, 4],
    [3, 4],
    [3, 4],
  ],
  'all at the origin': [
    [0, 0],
    [0, 0],
  ],
  'all equal, far out': [
    [M, -M],
    [M, -M],
  ],
  'collinear, horizontal': [
    [0, 1],
    [1, 1],
    [5, 1],
  ],
  'collinear, vertical': [
    [2, -3],
    [2, 0],
    [2, 9],
  ],
  'corners of the map': [
    [-M, -M],
    [M, M],
    [-M, M],
    [M, -M],
  ],
  '1e-9 apart': [
    [1, 1],
    [1 + 1e-9, 1],
    [1, 1 + 1e-9],
  ],
  '1e-9 apart, far out': [
    [M, M],
    [M - 1e-9, M],
  ],
};

describe('fitCamera with degenerate geometry', () => {
  for (const [name, points] of Object.entries(DEGENERATE)) {
    it(name, () => expectInside(points));
  }
  it('ignores non-finite points instead of passing them to the camera', () => {
    const cam = fitCamera(
      boundsOf([
        [NaN, 1],
        [Infinity, 0],
        [2, 2],
      ]),
      W,
      H,
    );
    expect([cam.centerX, cam.centerY, cam.scale].every(Number.isFinite)).toBe(true);
  });
  it('fits any handful of points on the map', () => {
    const coordinate = fc.oneof(
      fc.double({ min: -M, max: M, noNaN: true }),
      fc.constantFrom(0, M, -M, 1e-9, -1e-9, 1 + 1e-9),
    );
    fc.assert(
      fc.property(
        fc.array(fc.tuple(coordinate, coordinate), { minLength: 1, maxLength: 8 }),
        (p) => {
          expectInside(p as Vec2[]);
        },
      ),
      { numRuns: 2000 },
    );
  });
});

describe('naturalSpline with degenerate ducks', () => {
  const finite = (pieces: ReturnType<typeof naturalSpline>) =>
    pieces.every((c) => c.every((row) => row.every(Number.isFinite)));
  it('ducks on top of each other, and all ducks at one x, give finite pieces', () => {
    const stacked: Vec2[] = Array.from({ length: 6 }, () => [2, 3]);
    const oneX: Vec2[] = [0, 1, 2, 3, 4].map((y) => [5, y]);
    const pairs: Vec2[] = [
      [0, 0],
      [0, 0],
      [1, 1],
      [1, 1],
    ];
    for (const ducks of [stacked, oneX, pairs]) {
      const pieces = naturalSpline(ducks);
      expect(pieces).toHaveLength(ducks.length - 1);
      expect(finite(pieces)).toBe(true);
    }
    // Stacked ducks: the strip is the one point, not a wiggle.
    for (const c of naturalSpline(stacked)) expect(c[3]).toEqual([2, 3]);
  });
  it('stays finite at the edge of the map and 1e-9 apart', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.constantFrom(-M, 0, M, 1e-9), fc.constantFrom(-M, M, 0, 1e-9)), {
          minLength: 2,
          maxLength: 40,
        }),
        (ducks) => {
          expect(finite(naturalSpline(ducks as Vec2[]))).toBe(true);
        },
      ),
      { numRuns: 1000 },
    );
  });
});
