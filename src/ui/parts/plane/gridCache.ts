/**
 * The plane's grid, kept as a bitmap. The grid changes with the camera, the size and the theme
 * only: while a point is dragged it is copied from a bitmap drawn once, instead of stroking and
 * labelling every line again. A grid painted only once (a figure opened and looked at) is drawn
 * straight on screen: the bitmap, as large as the canvas, is made when the same grid is painted
 * a second time.
 */
import type { Camera } from '../../../render/camera';
import { drawGrid } from '../../../render/drawGrid';
import type { Theme } from '../../../render/palette';
import type { Pen } from '../../../render/pen';

export interface GridCache {
  /** Paints the grid of `cam` and `th` onto the canvas's own context. */
  draw(screen: CanvasRenderingContext2D, cam: Camera, th: Theme): void;
  /** Lets the bitmap's pixels go with the figure. */
  destroy(): void;
}

/** Everything a drawn grid depends on, as one string: the same key, the same pixels. */
export function gridKey(cam: Camera, th: Theme, dpr: number, pixels: [number, number]): string {
  return [
    cam.scale,
    cam.centerX,
    cam.centerY,
    cam.width,
    cam.height,
    dpr,
    pixels[0],
    pixels[1],
    th.background,
    th.gridMinor,
    th.gridMajor,
    th.axis,
    th.label,
    th.fontSize,
    th.fontFamily,
    th.strokeScale,
  ].join(' ');
}

/** The grid cache of `canvas`, drawn at the ratio `dpr()` says. */
export function createGridCache(canvas: HTMLCanvasElement, dpr: () => number): GridCache {
  let bitmap: OffscreenCanvas | undefined;
  /** The grid in the bitmap. */
  let cachedKey = '';
  /** The grid painted last: painted again, it is worth a bitmap. */
  let lastKey = '';

  /** The bitmap holding grid `key`, drawn now if it holds another; undefined if none can be. */
  function bitmapOf(key: string, cam: Camera, th: Theme): OffscreenCanvas | undefined {
    if (key === cachedKey && bitmap) return bitmap;
    bitmap ??= new OffscreenCanvas(canvas.width, canvas.height);
    // Resized only when the canvas was (drawGrid paints every pixel, so no clear is needed).
    if (bitmap.width !== canvas.width) bitmap.width = canvas.width;
    if (bitmap.height !== canvas.height) bitmap.height = canvas.height;
    const g = bitmap.getContext('2d');
    if (!g) return undefined;
    g.setTransform(dpr(), 0, 0, dpr(), 0, 0);
    drawGrid(g as unknown as Pen, cam, th);
    cachedKey = key;
    return bitmap;
  }

  return {
    draw(screen, cam, th) {
      // An OffscreenCanvas is no DOM node, so a figure holds no detached element for it.
      if (typeof OffscreenCanvas === 'undefined' || canvas.width === 0 || canvas.height === 0) {
        drawGrid(screen, cam, th);
        return;
      }
      const key = gridKey(cam, th, dpr(), [canvas.width, canvas.height]);
      if ((key !== cachedKey || !bitmap) && key !== lastKey) {
        lastKey = key;
        drawGrid(screen, cam, th);
        return;
      }
      const grid = bitmapOf(key, cam, th);
      if (!grid) {
        drawGrid(screen, cam, th);
        return;
      }
      screen.save();
      screen.setTransform(1, 0, 0, 1, 0, 0);
      screen.drawImage(grid, 0, 0);
      screen.restore();
    },
    destroy() {
      if (bitmap) bitmap.width = bitmap.height = 0;
      bitmap = undefined;
    },
  };
}
