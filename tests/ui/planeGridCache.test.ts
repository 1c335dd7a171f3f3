import { afterEach, describe, expect, it, vi } from 'vitest';
import { LIGHT_THEME, DARK_THEME } from '../../src/render/palette';
import { createGridCache, gridKey } from '../../src/ui/parts/plane/gridCache';
import { recordingPen } from '../render/recordingPen';

const cam = { centerX: 0, centerY: 0, scale: 40, width: 300, height: 200 };

/** A screen context of `canvas`: a recording pen that also takes the calls of a blit. */
function screen(canvas: Pick<HTMLCanvasElement, 'width' | 'height'>) {
  const pen = recordingPen() as ReturnType<typeof recordingPen> & Record<string, unknown>;
  const blits: unknown[] = [];
  Object.assign(pen, {
    canvas,
    clearRect: () => undefined,
    setTransform: () => undefined,
    drawImage: (img: unknown) => blits.push(img),
  });
  return { pen: pen as unknown as CanvasRenderingContext2D, blits, log: pen };
}

/** An OffscreenCanvas whose context records what is drawn into it. */
class FakeOffscreen {
  static made = 0;
  readonly context = Object.assign(recordingPen(), {
    setTransform: () => undefined,
    clearRect: () => undefined,
  });
  constructor(
    public width: number,
    public height: number,
  ) {
    FakeOffscreen.made++;
  }
  getContext() {
    return this.context;
  }
}

afterEach(() => vi.unstubAllGlobals());

describe('the plane’s grid cache', () => {
  it('keys a grid by camera, size, ratio and theme', () => {
    const k = gridKey(cam, LIGHT_THEME, 2, [600, 400]);
    expect(gridKey({ ...cam }, LIGHT_THEME, 2, [600, 400])).toBe(k);
    expect(gridKey({ ...cam, centerX: 0.5 }, LIGHT_THEME, 2, [600, 400])).not.toBe(k);
    expect(gridKey(cam, DARK_THEME, 2, [600, 400])).not.toBe(k);
    expect(gridKey(cam, LIGHT_THEME, 1, [300, 200])).not.toBe(k);
  });

  it('draws a grid seen once straight on screen; the same grid again makes the bitmap and copies it', () => {
    vi.stubGlobal('OffscreenCanvas', FakeOffscreen);
    FakeOffscreen.made = 0;
    const canvas = { width: 600, height: 400 } as HTMLCanvasElement;
    const cache = createGridCache(canvas, () => 2);
    const first = screen(canvas);
    cache.draw(first.pen, cam, LIGHT_THEME);
    expect(first.log.calls('stroke').length).toBeGreaterThan(0);
    expect(first.blits).toHaveLength(0);
    expect(FakeOffscreen.made).toBe(0);

    const second = screen(canvas);
    cache.draw(second.pen, cam, LIGHT_THEME);
    expect(FakeOffscreen.made).toBe(1);
    expect(second.log.calls('stroke')).toHaveLength(0);
    expect(second.blits).toHaveLength(1);

    // A drag frame: copied, not drawn again.
    const third = screen(canvas);
    cache.draw(third.pen, cam, LIGHT_THEME);
    expect(third.blits).toEqual(second.blits);
    const bitmap = second.blits[0] as FakeOffscreen;
    const drawnInto = bitmap.context.calls('stroke').length;
    expect(drawnInto).toBeGreaterThan(0);

    // Another camera is drawn straight once more; the bitmap stays as it was.
    const panned = screen(canvas);
    cache.draw(panned.pen, { ...cam, centerX: 1 }, LIGHT_THEME);
    expect(panned.blits).toHaveLength(0);
    expect(bitmap.context.calls('stroke')).toHaveLength(drawnInto);

    cache.destroy();
    expect([bitmap.width, bitmap.height]).toEqual([0, 0]);
  });

  it('copies the bitmap’s pixels as an ImageBitmap where it can, and lets the old one go', () => {
    const taken: { closed: boolean }[] = [];
    class Transferable extends FakeOffscreen {
      transferToImageBitmap() {
        const image = { closed: false, close: () => (image.closed = true) };
        taken.push(image);
        return image;
      }
    }
    vi.stubGlobal('OffscreenCanvas', Transferable);
    const canvas = { width: 600, height: 400 } as HTMLCanvasElement;
    const cache = createGridCache(canvas, () => 2);
    cache.draw(screen(canvas).pen, cam, LIGHT_THEME);
    const second = screen(canvas);
    cache.draw(second.pen, cam, LIGHT_THEME);
    const third = screen(canvas);
    cache.draw(third.pen, cam, LIGHT_THEME);
    // Taken once, copied on both frames.
    expect(taken).toHaveLength(1);
    expect(second.blits).toEqual([taken[0]]);
    expect(third.blits).toEqual([taken[0]]);
    // Another camera, seen twice: a new ImageBitmap, the old one closed.
    cache.draw(screen(canvas).pen, { ...cam, centerX: 1 }, LIGHT_THEME);
    cache.draw(screen(canvas).pen, { ...cam, centerX: 1 }, LIGHT_THEME);
    expect(taken.map((t) => t.closed)).toEqual([true, false]);
    cache.destroy();
    expect(taken[1]!.closed).toBe(true);
  });

  it('draws straight where there is no OffscreenCanvas, or no canvas pixels yet', () => {
    vi.stubGlobal('OffscreenCanvas', undefined);
    const canvas = { width: 600, height: 400 } as HTMLCanvasElement;
    const cache = createGridCache(canvas, () => 2);
    for (let i = 0; i < 3; i++) {
      const s = screen(canvas);
      cache.draw(s.pen, cam, LIGHT_THEME);
      expect(s.blits).toHaveLength(0);
      expect(s.log.calls('stroke').length).toBeGreaterThan(0);
    }
  });
});
