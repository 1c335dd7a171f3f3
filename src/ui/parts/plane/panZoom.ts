/**
 * The plane's background: drag to pan, wheel or pinch to zoom, double-click (or "Fit view") to
 * fit. Panning or zooming hands the view to the student (view.ts): it no longer refits.
 */
import type { Vec2 } from '../../../math';
import type { Camera } from '../../../render/camera';
import { panBy, zoomAt } from '../../../render/camera';
import type { Disposer } from '../../kit/dom';
import { pinchOf, wheelZoom } from './gestureMath';
import type { PlaneView } from './view';

export interface PanZoomTargets {
  readonly canvas: HTMLCanvasElement;
  /** The stage, whose corner the zoom's centre is measured from. */
  readonly element: HTMLElement;
  readonly fitButton: HTMLElement;
}

export function attachPanZoom(
  { canvas, element, fitButton }: PanZoomTargets,
  view: PlaneView,
  requestRender: () => void,
  disposer: Disposer,
): void {
  const pointers = new Map<number, Vec2>();
  /** The distance between two pointers at the last move (0: no pinch yet). */
  let pinch = 0;
  const twoPointers = (): { distance: number; middle: Vec2 } => {
    const [a, b] = [...pointers.values()] as [Vec2, Vec2];
    return pinchOf(a, b);
  };

  disposer.listen(canvas, 'pointerdown', (e) => {
    const ev = e as PointerEvent;
    if (!view.camera()) return;
    canvas.setPointerCapture(ev.pointerId);
    pointers.set(ev.pointerId, [ev.clientX, ev.clientY]);
    if (pointers.size === 2) pinch = twoPointers().distance;
    canvas.classList.add('panning');
  });
  disposer.listen(canvas, 'pointermove', (e) => {
    const ev = e as PointerEvent;
    const last = pointers.get(ev.pointerId);
    const cam = view.camera();
    if (!last || !cam) return;
    const now: Vec2 = [ev.clientX, ev.clientY];
    pointers.set(ev.pointerId, now);
    let next: Camera | undefined;
    if (pointers.size === 1) {
      next = panBy(cam, now[0] - last[0], now[1] - last[1]);
    } else if (pointers.size === 2) {
      const { distance, middle } = twoPointers();
      const rect = element.getBoundingClientRect();
      if (pinch > 0 && distance > 0)
        next = zoomAt(cam, middle[0] - rect.left, middle[1] - rect.top, distance / pinch);
      pinch = distance;
    }
    view.handOver(next);
    requestRender();
  });
  const release = (e: Event): void => {
    pointers.delete((e as PointerEvent).pointerId);
    if (pointers.size < 2) pinch = 0;
    if (pointers.size === 0) canvas.classList.remove('panning');
  };
  disposer.listen(canvas, 'pointerup', release);
  disposer.listen(canvas, 'pointercancel', release);
  disposer.listen(canvas, 'lostpointercapture', release);
  disposer.listen(
    canvas,
    'wheel',
    (e) => {
      const ev = e as WheelEvent;
      const cam = view.camera();
      if (!cam) return;
      ev.preventDefault();
      const rect = element.getBoundingClientRect();
      const factor = wheelZoom(ev.deltaY, ev.deltaMode);
      view.handOver(zoomAt(cam, ev.clientX - rect.left, ev.clientY - rect.top, factor));
      requestRender();
    },
    { passive: false },
  );
  disposer.listen(canvas, 'dblclick', () => view.fit());
  disposer.listen(fitButton, 'click', () => view.fit());
}
