import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { screenToWorld } from '../../src/render/camera';
import {
  chipZone,
  clampDrag,
  DRAG_MARGIN,
  dragPoint,
  grabOffset,
  isArrowKey,
  keyMove,
  pinchOf,
  reachOf,
  roundTo,
  wheelZoom,
} from '../../src/ui/parts/plane/gestureMath';

const m = DRAG_MARGIN;
const none = { shiftKey: false, altKey: false };

describe('reachOf: where a dragged handle may go', () => {
  it('is the canvas, DRAG_MARGIN inside, when all of it is in the window', () => {
    expect(reachOf({ left: 100, top: 50, width: 600, height: 400 }, 1280, 800)).toEqual([
      m,
      m,
      600 - m,
      400 - m,
    ]);
  });

  it('is cut to the part in the window: a plane scrolled half above the page top or past its right', () => {
    // 150 px of the plane are above the window's top, 100 px past its right edge.
    expect(reachOf({ left: 780, top: -150, width: 600, height: 400 }, 1280, 800)).toEqual([
      m,
      150 + m,
      500 - m,
      400 - m,
    ]);
  });

  it('keeps the whole canvas when hardly any of it is on screen', () => {
    // 20 px visible: less than twice the margin.
    expect(reachOf({ left: 0, top: -380, width: 600, height: 400 }, 1280, 800)).toEqual([
      m,
      m,
      600 - m,
      400 - m,
    ]);
  });

  it('never turns inside out on a canvas smaller than its margins', () => {
    const [x0, y0, x1, y1] = reachOf({ left: 0, top: 0, width: 10, height: 10 }, 1280, 800);
    expect(x1).toBeGreaterThanOrEqual(x0);
    expect(y1).toBeGreaterThanOrEqual(y0);
  });
});

describe('clampDrag and the Fit view chip', () => {
  const reach: [number, number, number, number] = [12, 12, 588, 388];
  // The chip at the plane's bottom right (plane corner at (100, 50)), grown by a 10 px half handle.
  const chip = chipZone(
    { left: 600, top: 380, right: 690, bottom: 430, width: 90, height: 50 },
    [100, 50],
    10,
  );

  it('grows the chip by half a handle, and by a label’s height below', () => {
    expect(chip).toEqual([490, 320, 600, 400]);
    expect(
      chipZone({ left: 0, top: 0, right: 0, bottom: 0, width: 0, height: 0 }, [0, 0], 10),
    ).toBeUndefined();
  });

  it('keeps the point on the visible canvas however far the pointer goes', () => {
    expect(clampDrag(-500, 2000, reach)).toEqual([12, 388]);
    expect(clampDrag(5000, -5, reach)).toEqual([588, 12]);
    expect(clampDrag(300, 200, reach, chip)).toEqual([300, 200]);
  });

  it('stops a point pushed into the chip beside it or under it, whichever is nearer', () => {
    // Entering from the left: beside the chip.
    expect(clampDrag(495, 330, reach, chip)).toEqual([490, 330]);
    // Near its bottom edge: under it (the chip's zone reaches a label's height below the chip).
    expect(clampDrag(590, 385, reach, chip)).toEqual([588, 400]);
  });

  it('never leaves a point inside the reach’s box and the chip at once', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -2000, max: 2000, noNaN: true }),
        fc.double({ min: -2000, max: 2000, noNaN: true }),
        (x, y) => {
          const [cx, cy] = clampDrag(x, y, reach, chip);
          expect(cx).toBeGreaterThanOrEqual(12);
          expect(cy).toBeGreaterThanOrEqual(12);
          expect(cx).toBeLessThanOrEqual(588);
          const inChip = cx > chip![0] && cx < chip![2] && cy > chip![1] && cy < chip![3];
          expect(inChip).toBe(false);
        },
      ),
      { numRuns: 1000 },
    );
  });

  it('keeps where the handle was grabbed, or its centre when it has no place', () => {
    expect(grabOffset([105, 98], 100, 100)).toEqual([5, -2]);
    expect(grabOffset([NaN, 98], 100, 100)).toEqual([0, 0]);
    expect(grabOffset(undefined, 100, 100)).toEqual([0, 0]);
  });
});

describe('rounding a dragged or key-moved point', () => {
  it('rounds to the quantum without binary noise, and never to -0', () => {
    expect(roundTo(0.1 + 0.2, 0.1)).toBe(0.3);
    expect(roundTo(1.23456, 0.01)).toBe(1.23);
    expect(Object.is(roundTo(-0.001, 0.01), 0)).toBe(true);
  });

  it('puts a dragged point on a hundredth of the grid step', () => {
    const cam = { centerX: 0, centerY: 0, scale: 64, width: 640, height: 480 };
    const at = dragPoint(cam, 333, 111, 1);
    const raw = screenToWorld(cam, 333, 111);
    expect(at).toEqual([Math.round(raw[0] * 100) / 100, Math.round(raw[1] * 100) / 100]);
  });

  it('moves a tenth of the grid step per arrow, ten times with Shift, a tenth with Alt, y up', () => {
    expect(keyMove('ArrowRight', none, [1, 2], 1)).toEqual([1.1, 2]);
    expect(keyMove('ArrowUp', none, [1, 2], 1)).toEqual([1, 2.1]);
    expect(keyMove('ArrowDown', { shiftKey: true, altKey: false }, [1, 2], 1)).toEqual([1, 1]);
    expect(keyMove('ArrowLeft', { shiftKey: false, altKey: true }, [1, 2], 1)).toEqual([0.99, 2]);
    expect(keyMove('Enter', none, [1, 2], 1)).toBeUndefined();
    expect(isArrowKey('ArrowLeft')).toBe(true);
    expect(isArrowKey('toString')).toBe(false);
  });

  it('rounds only the axis of the key: a Shift step does not snap the other coordinate', () => {
    expect(keyMove('ArrowRight', { shiftKey: true, altKey: false }, [0.123, 0.456], 0.5)).toEqual([
      0.6, 0.456,
    ]);
  });
});

describe('wheel and pinch', () => {
  it('zooms in on a wheel up, out on a wheel down; a line of scroll counts more than a pixel', () => {
    expect(wheelZoom(-100, 0)).toBeCloseTo(Math.exp(0.15), 12);
    expect(wheelZoom(100, 0)).toBeLessThan(1);
    expect(wheelZoom(3, 1)).toBeCloseTo(Math.exp(-0.15), 12);
    expect(wheelZoom(0, 0)).toBe(1);
  });

  it('measures two pointers: their distance and the point between them', () => {
    expect(pinchOf([0, 0], [30, 40])).toEqual({ distance: 50, middle: [15, 20] });
  });
});
