/** camera.ts's one 1-2-5 rule (grid steps, plot ticks) and its per-coordinate transform. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { gridStep, niceStep, screenX, screenY, worldToScreen } from '../../src/render/camera';

describe('niceStep', () => {
  it('picks 1, 2 or 5 × 10^k near span / count', () => {
    expect(niceStep(10, 3)).toBe(2);
    expect(niceStep(1, 8)).toBe(0.1);
    expect(niceStep(1000, 8)).toBe(100);
    expect(niceStep(7, 1)).toBe(5);
    expect(niceStep(8, 1)).toBe(10);
  });

  it('is the grid step’s rule', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1e-6, max: 1e6, noNaN: true }),
        fc.integer({ min: 1, max: 20 }),
        (span, count) => {
          expect(niceStep(span, count)).toBe(gridStep(count, span));
        },
      ),
    );
  });

  it('falls back to 1 for a span that is no positive number', () => {
    for (const span of [0, -3, NaN, Infinity]) expect(niceStep(span, 3)).toBe(1);
  });
});

describe('screenX and screenY', () => {
  it('are worldToScreen one coordinate at a time', () => {
    const cam = { centerX: 3, centerY: -2, scale: 37.5, width: 640, height: 480 };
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
});
