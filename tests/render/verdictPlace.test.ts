import { describe, expect, it } from 'vitest';
import type { Box } from '../../src/render/labelPlacement';
import { placeVerdict } from '../../src/render/plots/verdictPlace';

const panel = { x0: 50, x1: 550, y0: 10, y1: 110 };

describe('placeVerdict', () => {
  it('takes the top right when nothing is there', () => {
    expect(placeVerdict(100, 18, panel, 200, () => 0)).toEqual({ x: 448, y: 12, w: 100, h: 18 });
  });
  it('moves left along the top, never over the title, then to the bottom', () => {
    const busyRight = (b: Box): number => (b.x + b.w > 400 ? 5 : 0);
    const left = placeVerdict(100, 18, panel, 200, busyRight);
    expect(left.y).toBe(12);
    expect(left.x + left.w).toBeLessThanOrEqual(400);
    expect(left.x).toBeGreaterThanOrEqual(208);
    const busyTop = (b: Box): number => (b.y < 50 ? 1 : 0);
    expect(placeVerdict(100, 18, panel, 200, busyTop)).toEqual({ x: 448, y: 90, w: 100, h: 18 });
  });
  it('settles for the least busy spot when every one is', () => {
    const busy = (b: Box): number => (b.y > 50 ? 1 : 3);
    expect(placeVerdict(100, 18, panel, 200, busy).y).toBe(90);
  });
});
