import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  boundsOf,
  fitCamera,
  gridStep,
  niceStep,
  panBy,
  screenToWorld,
  screenX,
  screenY,
  worldToScreen,
  worldToScreenMany,
  zoomAt,
} from '../../src/render/camera';

const cam = { centerX: 1, centerY: 2, scale: 50, width: 400, height: 300 };

describe('camera', () => {
  it('puts y up in the world and down on the screen', () => {
    expect(worldToScreen(cam, 1, 2)).toEqual([200, 150]);
    expect(worldToScreen(cam, 1, 3)).toEqual([200, 100]);
    expect(worldToScreen(cam, 2, 2)).toEqual([250, 150]);
  });
  it('inverts exactly (up to rounding)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1e4, max: 1e4, noNaN: true }),
        fc.double({ min: -1e4, max: 1e4, noNaN: true }),
        (x, y) => {
          const [sx, sy] = worldToScreen(cam, x, y);
          const [wx, wy] = screenToWorld(cam, sx, sy);
          expect(wx).toBeCloseTo(x, 6);
          expect(wy).toBeCloseTo(y, 6);
        },
      ),
      { numRuns: 1000 },
    );
  });
  it('fits bounds inside the padding', () => {
    const c = fitCamera({ minX: 0, minY: 0, maxX: 10, maxY: 5 }, 400, 300, 20);
    const [x0, y0] = worldToScreen(c, 0, 0);
    const [x1, y1] = worldToScreen(c, 10, 5);
    expect(x0).toBeGreaterThanOrEqual(20 - 1e-9);
    expect(x1).toBeLessThanOrEqual(380 + 1e-9);
    expect(y1).toBeGreaterThanOrEqual(20 - 1e-9);
    expect(y0).toBeLessThanOrEqual(280 + 1e-9);
  });
  it('gives degenerate geometry a finite view', () => {
    for (const pts of [
      [
        [2, 2],
        [2, 2],
      ],
      [],
      [
        [0, 0],
        [0, 5],
      ],
      [[NaN, 1]],
    ] as [number, number][][]) {
      const c = fitCamera(boundsOf(pts), 400, 300);
      expect(Number.isFinite(c.scale) && c.scale > 0).toBe(true);
      expect(Number.isFinite(c.centerX) && Number.isFinite(c.centerY)).toBe(true);
    }
  });
  it('zooms about the pointer and pans with it', () => {
    const z = zoomAt(cam, 300, 100, 2);
    expect(screenToWorld(z, 300, 100)).toEqual(screenToWorld(cam, 300, 100));
    expect(z.scale).toBe(100);
    const p = panBy(cam, 50, -50);
    expect(worldToScreen(p, 1, 2)).toEqual([250, 100]);
  });
  it('chooses 1-2-5 grid steps', () => {
    expect(gridStep(64)).toBe(1);
    expect(gridStep(32)).toBe(2);
    expect(gridStep(640)).toBe(0.1);
    expect(gridStep(12.8)).toBe(5);
  });
  it('rounds any step to 1, 2 or 5 × 10^k with one rule (niceStep), the grid’s included', () => {
    expect(niceStep(10, 3)).toBe(2); // 3.33…
    expect(niceStep(12, 3)).toBe(5); // 4
    expect(niceStep(1, 3)).toBe(0.2); // 0.33…
    expect(niceStep(0.04, 3)).toBe(0.01); // 0.0133…
    expect(niceStep(70, 10)).toBe(5);
    expect(niceStep(80, 10)).toBe(10);
    expect(niceStep(7, 2)).toBe(5); // 3.5 is past the 2 band
    // No positive finite span per step: a unit step, never NaN or 0.
    for (const [span, count] of [
      [0, 3],
      [-4, 2],
      [NaN, 3],
      [Infinity, 3],
      [5, 0],
    ])
      expect(niceStep(span!, count!)).toBe(1);
    fc.assert(
      fc.property(
        fc.double({ min: 1e-4, max: 1e6, noNaN: true }),
        fc.double({ min: 8, max: 400, noNaN: true }),
        (scale, px) => {
          expect(gridStep(scale, px)).toBe(niceStep(px, scale));
          const step = niceStep(px, scale);
          const raw = px / scale;
          // Within the bands 1 · 2 · 5 · 10 of the raw step: never below 2/3.5, never over 5/3.5.
          expect(step / raw).toBeGreaterThan(2 / 3.5 - 1e-9);
          expect(step / raw).toBeLessThanOrEqual(5 / 3.5 + 1e-9);
        },
      ),
      { numRuns: 1000 },
    );
  });
  it('maps one coordinate at a time exactly as worldToScreen maps the point (screenX, screenY)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1e4, max: 1e4, noNaN: true }),
        fc.double({ min: -1e4, max: 1e4, noNaN: true }),
        (x, y) => {
          expect([screenX(cam, x), screenY(cam, y)]).toEqual(worldToScreen(cam, x, y));
        },
      ),
    );
  });
  it('maps a buffer of world points as worldToScreen maps each (worldToScreenMany)', () => {
    const pts = new Float64Array([1, 2, 3, -4, -0.5, 7.25]);
    const out = worldToScreenMany(cam, pts, 3, new Float64Array(6));
    for (let i = 0; i < 3; i++) {
      const [sx, sy] = worldToScreen(cam, pts[2 * i]!, pts[2 * i + 1]!);
      expect(out[2 * i]).toBeCloseTo(sx, 9);
      expect(out[2 * i + 1]).toBeCloseTo(sy, 9);
    }
    // Only `count` points are written.
    const partial = worldToScreenMany(cam, pts, 1, new Float64Array(6));
    expect([...partial.slice(2)]).toEqual([0, 0, 0, 0]);
  });
});

describe('resizeCamera', () => {
  it('keeps the picture in place when the bottom or right edge moves', async () => {
    const { resizeCamera } = await import('../../src/render/camera');
    const r = resizeCamera(cam, 500, 260);
    expect(worldToScreen(r, 3, 4)).toEqual(worldToScreen(cam, 3, 4));
    expect(r.scale).toBe(cam.scale);
  });
});
