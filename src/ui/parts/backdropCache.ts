/**
 * A canvas's backdrop (a grid, the ground) kept as a bitmap: drawn straight the first time a key
 * is painted, and from its second paint on copied from an OffscreenCanvas drawn once — a drag
 * repaints the same grid every frame, and stroking and labelling every line again costs more
 * than the rest of the picture. The key says what the backdrop depends on (camera, size, pixel
 * ratio, theme); exports draw it afresh through their own pen.
 *
 * With a box, the bitmap holds that part of the canvas alone (a view's name in its corner, drawn
 * over the picture): whole device pixels, so what is drawn in it lands on the pixels, and at the
 * subpixel phase, it would on screen. What is drawn must stay inside the box.
 */
import type { Pen } from '../../render/pen';

/** A part of a canvas, CSS px. */
export interface CanvasBox {
  readonly x: number;
  readonly y: number;
  readonly w: number;
  readonly h: number;
}

export interface BackdropCache {
  /**
   * Paints the backdrop for `key` onto the screen's context (CSS px transform set); with `box`,
   * only what is drawn inside it.
   */
  paint(
    screen: CanvasRenderingContext2D,
    key: string,
    dpr: number,
    draw: (pen: Pen) => void,
    box?: CanvasBox,
  ): void;
  destroy(): void;
}

/** The box's whole device pixels inside a canvas of width × height (the whole canvas without one). */
function devicePixels(width: number, height: number, dpr: number, box?: CanvasBox) {
  if (!box) return { x: 0, y: 0, w: width, h: height };
  const x = Math.max(0, Math.floor(box.x * dpr));
  const y = Math.max(0, Math.floor(box.y * dpr));
  const w = Math.min(width, Math.ceil((box.x + box.w) * dpr)) - x;
  const h = Math.min(height, Math.ceil((box.y + box.h) * dpr)) - y;
  return { x, y, w, h };
}

/** An ImageBitmap's pixels go at once (a canvas's go with its size, in destroy). */
function release(image: OffscreenCanvas | ImageBitmap | undefined): void {
  if (image && 'close' in image) image.close();
}

export function createBackdropCache(): BackdropCache {
  let bitmap: OffscreenCanvas | undefined;
  // What is copied: the bitmap's pixels taken out as an ImageBitmap where the browser can (a
  // copy of a canvas costs Chromium a snapshot of it each frame, ≈ 15 µs; an ImageBitmap ≈ 5).
  let image: OffscreenCanvas | ImageBitmap | undefined;
  let bitmapKey = '';
  let lastKey = '';
  return {
    paint(screen, key, dpr, draw, box) {
      const { width, height } = screen.canvas;
      const part = devicePixels(width, height, dpr, box);
      if (typeof OffscreenCanvas === 'undefined' || part.w <= 0 || part.h <= 0) {
        draw(screen);
        return;
      }
      const full = `${key} ${dpr} ${width}x${height} ${part.x},${part.y},${part.w}x${part.h}`;
      if (full !== bitmapKey || !image) {
        // Painted once: straight on screen (a view opened and looked at needs no bitmap).
        if (full !== lastKey) {
          lastKey = full;
          draw(screen);
          return;
        }
        bitmap ??= new OffscreenCanvas(part.w, part.h);
        if (bitmap.width !== part.w) bitmap.width = part.w;
        if (bitmap.height !== part.h) bitmap.height = part.h;
        const g = bitmap.getContext('2d');
        if (!g) {
          draw(screen);
          return;
        }
        g.setTransform(1, 0, 0, 1, 0, 0);
        g.clearRect(0, 0, part.w, part.h);
        g.setTransform(dpr, 0, 0, dpr, -part.x, -part.y);
        draw(g as unknown as Pen);
        release(image);
        image =
          typeof bitmap.transferToImageBitmap === 'function'
            ? bitmap.transferToImageBitmap()
            : bitmap;
        bitmapKey = full;
      }
      screen.save();
      screen.setTransform(1, 0, 0, 1, 0, 0);
      screen.drawImage(image, part.x, part.y);
      screen.restore();
    },
    destroy() {
      // Let the bitmap's pixels go with the view.
      release(image);
      if (bitmap) bitmap.width = bitmap.height = 0;
      bitmap = image = undefined;
    },
  };
}
