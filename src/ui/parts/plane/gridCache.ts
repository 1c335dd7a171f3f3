/**
 * The plane's grid, kept as a bitmap. The grid changes with the camera, the size and the theme
 * only: while a point is dragged it is copied from a bitmap drawn once, instead of stroking and
 * labelling every line again. A grid painted only once (a figure opened and looked at) is drawn
 * straight on screen: the bitmap, as large as the canvas, is made when the same grid is painted
 * a second time. The bitmap's keeping is the 3D view's too (backdropCache.ts).
 */
import type { Camera } from '../../../render/camera';
import { drawGrid } from '../../../render/drawGrid';
import type { Theme } from '../../../render/palette';
import { createBackdropCache } from '../backdropCache';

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

/** The grid cache of `canvas`, drawn at the ratio `dpr()` says (a backdrop, backdropCache.ts). */
export function createGridCache(canvas: HTMLCanvasElement, dpr: () => number): GridCache {
  const backdrop = createBackdropCache();
  return {
    draw(screen, cam, th) {
      const ratio = dpr();
      const key = gridKey(cam, th, ratio, [canvas.width, canvas.height]);
      backdrop.paint(screen, key, ratio, (pen) => drawGrid(pen, cam, th));
    },
    destroy: () => backdrop.destroy(),
  };
}
