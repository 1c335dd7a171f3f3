/**
 * A canvas's backdrop (a grid, the ground) kept as a bitmap: drawn straight the first time a key
 * is painted, and from its second paint on copied from an OffscreenCanvas drawn once — a drag
 * repaints the same grid every frame, and stroking and labelling every line again costs more
 * than the rest of the picture. The key says what the backdrop depends on (camera, size, pixel
 * ratio, theme); exports draw it afresh through their own pen.
 */
import type { Pen } from '../../render/pen';

export interface BackdropCache {
  /** Paints the backdrop for `key` onto the screen's context (CSS px transform set). */
  paint(screen: CanvasRenderingContext2D, key: string, dpr: number, draw: (pen: Pen) => void): void;
  destroy(): void;
}

export function createBackdropCache(): BackdropCache {
  let bitmap: OffscreenCanvas | undefined;
  let bitmapKey = '';
  let lastKey = '';
  return {
    paint(screen, key, dpr, draw) {
      const { width, height } = screen.canvas;
      if (typeof OffscreenCanvas === 'undefined' || width === 0 || height === 0) {
        draw(screen);
        return;
      }
      const full = `${key} ${dpr} ${width}x${height}`;
      if (full !== bitmapKey || !bitmap) {
        // Painted once: straight on screen (a view opened and looked at needs no bitmap).
        if (full !== lastKey) {
          lastKey = full;
          draw(screen);
          return;
        }
        bitmap ??= new OffscreenCanvas(width, height);
        if (bitmap.width !== width) bitmap.width = width;
        if (bitmap.height !== height) bitmap.height = height;
        const g = bitmap.getContext('2d');
        if (!g) {
          draw(screen);
          return;
        }
        g.setTransform(1, 0, 0, 1, 0, 0);
        g.clearRect(0, 0, width, height);
        g.setTransform(dpr, 0, 0, dpr, 0, 0);
        draw(g as unknown as Pen);
        bitmapKey = full;
      }
      screen.save();
      screen.setTransform(1, 0, 0, 1, 0, 0);
      screen.drawImage(bitmap, 0, 0);
      screen.restore();
    },
    destroy() {
      // Let the bitmap's pixels go with the view.
      if (bitmap) bitmap.width = bitmap.height = 0;
      bitmap = undefined;
    },
  };
}
