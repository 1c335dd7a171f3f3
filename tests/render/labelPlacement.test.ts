import { describe, expect, it } from 'vitest';
import { axisNameBoxes } from '../../src/render/drawGrid';
import { overlaps, placeLabel } from '../../src/render/labelPlacement';
import { LIGHT_THEME } from '../../src/render/palette';

const view = { width: 390, height: 300 };
const offset = { dx: 10, dy: 6 };

describe('placeLabel', () => {
  it('puts a name up and to the right of its point when there is room', () => {
    const spot = placeLabel([100, 100], 24, 14, offset, view);
    expect(spot).toEqual({ x: 110, y: 94, box: { x: 110, y: 80, w: 24, h: 14 } });
  });
  it('turns to the left at the right edge, and below at the top', () => {
    expect(placeLabel([380, 100], 24, 14, offset, view).box.x).toBe(380 - 10 - 24);
    const top = placeLabel([100, 8], 24, 14, offset, view);
    expect([top.box.x, top.box.y]).toEqual([110, 14]);
    const corner = placeLabel([385, 5], 24, 14, offset, view);
    expect([corner.box.x, corner.box.y]).toEqual([385 - 34, 11]);
  });
  it('keeps off the boxes it is told to avoid', () => {
    const avoid = [{ x: 105, y: 70, w: 40, h: 20 }];
    const spot = placeLabel([100, 100], 24, 14, offset, view, avoid);
    expect(overlaps(spot.box, avoid[0]!)).toBe(false);
    expect(spot.box.x).toBe(66);
  });
  it('stays inside the view when every corner is blocked or out', () => {
    const spot = placeLabel([200, 150], 500, 14, offset, view);
    expect(spot.box.x).toBe(2);
  });
});

describe('axisNameBoxes', () => {
  it('puts x at the right end above the axis and y at the top beside it', () => {
    const cam = { centerX: 2, centerY: 1, scale: 75, width: 390, height: 300 };
    const [x, y] = axisNameBoxes(cam, LIGHT_THEME);
    const axisY = 150 + 75; // world y = 0
    expect(x.x + x.w).toBe(386);
    expect(x.y + x.h).toBe(axisY - 4);
    expect(y.y).toBe(4);
    expect(y.x).toBe(195 - 150 + 8);
  });
  it('is what a P4 label at the right edge turns away from', () => {
    const cam = { centerX: 2, centerY: 1, scale: 90, width: 390, height: 300 };
    const avoid = axisNameBoxes(cam, LIGHT_THEME);
    // P4 = (4, 0) is 15 px from the right edge: up-right would leave the canvas.
    const at: [number, number] = [195 + 2 * 90, 150 + 90];
    const spot = placeLabel(at, 22, 15, offset, cam, avoid);
    expect(avoid.some((b) => overlaps(spot.box, b))).toBe(false);
    expect(spot.box.x + spot.box.w).toBeLessThanOrEqual(at[0]);
  });
});
