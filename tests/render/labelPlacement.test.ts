import { describe, expect, it } from 'vitest';
import { axisNameBoxes } from '../../src/render/drawGrid';
import type { Box, LabelObstacles, LabelRequest, LabelSpot } from '../../src/render/labelPlacement';
import { labelSpots, overlaps, placeLabel, placeLabels } from '../../src/render/labelPlacement';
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

describe('placeLabels', () => {
  /** placeLabels as it was written first, from the list labelSpots makes: the reference. */
  function reference(requests: LabelRequest[], obstacles: LabelObstacles, rings = 3) {
    const placed: Box[] = [];
    const soft = obstacles.soft ?? [];
    const inside = (b: Box) =>
      b.x >= 2 && b.y >= 2 && b.x + b.w <= view.width - 2 && b.y + b.h <= view.height - 2;
    return requests.map(({ at, w, h, offset: o }) => {
      const spots = labelSpots(at, w, h, o, rings).filter((s) => inside(s.box));
      const clear = (boxes: readonly Box[]) => (s: LabelSpot) =>
        !boxes.some((b) => overlaps(s.box, b));
      const hard = [...obstacles.hard, ...placed];
      const spot =
        spots.find(clear([...hard, ...soft])) ??
        spots.find(clear(hard)) ??
        placeLabel(at, w, h, o, view, hard);
      placed.push(spot.box);
      return spot;
    });
  }

  it('takes the spots labelSpots lists, one at a time, as the list would (crowded views)', () => {
    // A fixed pseudo-random sequence: crowds of names, points and numbers, some at the edges.
    let seed = 7;
    const random = () => ((seed = (seed * 16807) % 2147483647) - 1) / 2147483646;
    const box = (): Box => ({ x: random() * 380, y: random() * 290, w: 8 + random() * 40, h: 14 });
    for (let round = 0; round < 200; round++) {
      const requests: LabelRequest[] = Array.from(
        { length: 1 + Math.floor(random() * 12) },
        () => ({
          at: [random() * view.width, random() * view.height] as const,
          w: 10 + random() * 50,
          h: 12 + random() * 6,
          offset: { dx: 10 + random() * 4, dy: 6 + random() * 3 },
        }),
      );
      const obstacles = {
        hard: Array.from({ length: Math.floor(random() * 10) }, box),
        soft: Array.from({ length: Math.floor(random() * 10) }, box),
      };
      const rings = round % 5 === 0 ? 1 : 3;
      expect(placeLabels(requests, view, obstacles, rings)).toEqual(
        reference(requests, obstacles, rings),
      );
    }
  });
});
