import { describe, expect, it } from 'vitest';
import { worldToScreen } from '../../src/render/camera';
import { LIGHT_THEME, projectorTheme } from '../../src/render/palette';
import {
  allInView,
  fittedCamera,
  followPan,
  IN_VIEW_MARGIN,
  refitsOnResize,
  refitsOnTheme,
  typeOf,
} from '../../src/ui/parts/plane/fitPolicy';

const cam = { centerX: 0, centerY: 0, scale: 10, width: 400, height: 300 };
const at = (x: number, y: number) => ({ position: [x, y] as [number, number] });

describe('fittedCamera: the view "Fit view" gives', () => {
  it('frames every point with 8 % of the shorter side to spare', () => {
    const c = fittedCamera(
      [
        [0, 0],
        [10, 5],
      ],
      1000,
      500,
    );
    const pad = 500 * 0.08;
    const [x0, y0] = worldToScreen(c, 0, 0);
    const [x1, y1] = worldToScreen(c, 10, 5);
    expect(Math.min(x0, y1, 1000 - x1, 500 - y0)).toBeCloseTo(pad, 9);
    expect(Math.min(x0, 1000 - x1)).toBeGreaterThanOrEqual(pad - 1e-9);
  });

  it('spares at least 36 px on a small canvas', () => {
    const c = fittedCamera(
      [
        [0, 0],
        [1, 1],
      ],
      200,
      200,
    );
    expect(worldToScreen(c, 0, 0)[0]).toBeCloseTo(36, 9);
  });
});

describe('allInView and followPan', () => {
  it('counts a handle in view only at least the margin inside every edge', () => {
    expect(allInView(cam, [at(0, 0), at(19, 14)], IN_VIEW_MARGIN)).toBe(true);
    // x = 19.5 → 395 px, 5 px from the right edge.
    expect(allInView(cam, [at(0, 0), at(19.5, 0)], IN_VIEW_MARGIN)).toBe(false);
    expect(allInView(cam, [], IN_VIEW_MARGIN)).toBe(true);
  });

  it('pans a handle walked off the canvas back the margin inside, and leaves one inside alone', () => {
    // 25 → 450 px: 400 − 12 − 450 = −62 px.
    expect(followPan(cam, [25, 0], 12)).toEqual([-62, 0]);
    // −20 in y → 350 px below the 300 px canvas.
    expect(followPan(cam, [0, -20], 12)).toEqual([0, 300 - 12 - 350]);
    expect(followPan(cam, [-21, 16], 12)).toEqual([12 - -10, 12 - -10]);
    expect(followPan(cam, [1, 1], 12)).toBeUndefined();
    expect(followPan(cam, [NaN, 0], 12)).toBeUndefined();
    expect(followPan(cam, [Infinity, 0], 12)).toBeUndefined();
  });
});

describe('when a view refits by itself', () => {
  const fitted = { fitted: true, holding: false };

  it('after a resize: a fitted view on a new window or type, or when a handle would be cut off', () => {
    expect(refitsOnResize(fitted, true, () => true)).toBe(true);
    expect(refitsOnResize(fitted, false, () => false)).toBe(true);
    // The page's own small reflow keeps the picture where it is.
    expect(refitsOnResize(fitted, false, () => true)).toBe(false);
  });

  it('never while a point is in hand, never once the student panned or zoomed', () => {
    for (const view of [
      { fitted: true, holding: true },
      { fitted: false, holding: false },
    ]) {
      expect(refitsOnResize(view, true, () => false)).toBe(false);
      expect(refitsOnTheme(view, 'a', 'b')).toBe(false);
    }
  });

  it('asks whether the handles are in view only when that decides', () => {
    let asked = 0;
    const inView = (): boolean => (asked++, true);
    refitsOnResize(fitted, true, inView);
    refitsOnResize({ fitted: false, holding: false }, false, inView);
    expect(asked).toBe(0);
    refitsOnResize(fitted, false, inView);
    expect(asked).toBe(1);
  });

  it('after a theme change: only when the type size or the stroke scale changed (projector)', () => {
    const light = typeOf(LIGHT_THEME);
    expect(refitsOnTheme(fitted, typeOf(projectorTheme(LIGHT_THEME)), light)).toBe(true);
    // Dark and light share their type: a scheme switch only repaints.
    expect(refitsOnTheme(fitted, light, light)).toBe(false);
  });
});
