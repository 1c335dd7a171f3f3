/**
 * A canvas that stays crisp: backed at devicePixelRatio, resized with its box,
 * and redrawn when either changes. Drawing code works in CSS px.
 */
import { stampLabels } from './labelSprites';

export interface Surface {
  readonly canvas: HTMLCanvasElement;
  readonly context: CanvasRenderingContext2D;
  /** Current size in CSS px. */
  width: number;
  height: number;
  dpr: number;
  /** Resets the transform to CSS px at the current ratio; call before each draw. */
  begin(): CanvasRenderingContext2D;
  /** begin(), on a cleared canvas: the start of a full redraw. */
  clear(): CanvasRenderingContext2D;
  destroy(): void;
}

export function createSurface(canvas: HTMLCanvasElement, onChange: () => void): Surface {
  const context = canvas.getContext('2d');
  if (!context) throw new Error('Canvas 2D is not available in this browser.');
  // The screen draws its halo labels from bitmaps (a drag redraws the same names every frame).
  stampLabels(context);
  let dprQuery: MediaQueryList | undefined;

  const surface: Surface = {
    canvas,
    context,
    width: 0,
    height: 0,
    dpr: 1,
    begin() {
      context.setTransform(surface.dpr, 0, 0, surface.dpr, 0, 0);
      return context;
    },
    clear() {
      surface.begin().clearRect(0, 0, surface.width, surface.height);
      return context;
    },
    destroy() {
      observer.disconnect();
      dprQuery?.removeEventListener('change', onDprChange);
    },
  };

  const applySize = (width: number, height: number): void => {
    const dpr = Math.min(4, window.devicePixelRatio || 1);
    const w = Math.max(1, Math.round(width));
    const h = Math.max(1, Math.round(height));
    if (w === surface.width && h === surface.height && dpr === surface.dpr) return;
    surface.width = w;
    surface.height = h;
    surface.dpr = dpr;
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
    onChange();
  };

  const observer = new ResizeObserver((entries) => {
    const box = entries[0]?.contentRect;
    if (box) applySize(box.width, box.height);
  });
  observer.observe(canvas);

  // A matchMedia query for the current ratio fires once when it changes
  // (window moved to another screen, browser zoom); then watch the new one.
  function onDprChange(): void {
    watchDpr();
    applySize(surface.width, surface.height);
    onChange();
  }
  function watchDpr(): void {
    dprQuery?.removeEventListener('change', onDprChange);
    dprQuery = window.matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    dprQuery.addEventListener('change', onDprChange);
  }
  watchDpr();
  // The first size arrives from the ResizeObserver once the canvas is laid out.
  return surface;
}
