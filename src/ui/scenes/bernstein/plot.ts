/**
 * The Bernstein plot's part of the page: its canvas (drawn by render/plots/bernsteinPlot.ts), a
 * t cursor to drag or move by keyboard, and hovering to pick the function under the pointer.
 */
import { bernstein, formatDecimal } from '../../../math';
import type { Theme } from '../../../render/palette';
import type { PlotBox } from '../../../render/plots/bernsteinPlot';
import {
  bernsteinAt,
  bernsteinPlotBox,
  drawBernsteinPlot,
} from '../../../render/plots/bernsteinPlot';
import type { Pen } from '../../../render/pen';
import { createSurface } from '../../../render/surface';
import { Disposer, h } from '../../kit/dom';
import { registerFigurePart } from '../../kit/exportSources';
import { onSettingsChange, theme } from '../../kit/settings';
import { moveValue, sliderMove } from '../../kit/sliderKeys';
import type { Store } from '../../kit/store';
import type { BernsteinState } from './state';

export interface BernsteinPlot {
  readonly element: HTMLElement;
  render(): void;
  destroy(): void;
}

export function createBernsteinPlot(store: Store<BernsteinState>): BernsteinPlot {
  const disposer = new Disposer();
  const canvas = h('canvas', { class: 'plot-canvas', 'aria-hidden': 'true' });
  const cursor = h('div', {
    class: 'plot-slider',
    role: 'slider',
    tabindex: 0,
    'aria-valuemin': 0,
    'aria-valuemax': 1,
    'aria-label': 't on the Bernstein plot',
  });
  const element = h('div', { class: 'plot-stage bern-stage' }, canvas, cursor);
  const surface = createSurface(canvas, () => render());
  disposer.add(() => surface.destroy());
  // Drawn at the canvas's own size: the layout below reads it from the surface.
  registerFigurePart(canvas, {
    size: () => ({ width: surface.width, height: surface.height }),
    draw: (pen) => draw(pen, theme(), store.get()),
  });

  const layout = (th: Theme): PlotBox => bernsteinPlotBox(surface.width, surface.height, th);

  function render(): void {
    if (surface.width < 2) return;
    const s = store.get();
    const th = theme();
    const pen = surface.clear();
    draw(pen, th, s);
    const values = Array.from({ length: s.n + 1 }, (_, i) => formatDecimal(bernstein(s.n, i, s.t)));
    cursor.setAttribute('aria-valuenow', formatDecimal(s.t));
    cursor.setAttribute('aria-valuetext', `t = ${formatDecimal(s.t)}; values ${values.join(', ')}`);
  }

  function draw(pen: Pen, th: Theme, s: BernsteinState): void {
    const v = { n: s.n, t: s.t, emphasis: s.hover ?? s.focus, stacked: s.stacked };
    drawBernsteinPlot(pen, surface.width, surface.height, th, v);
  }

  // Pointer: drag sets t; hovering picks the function under the pointer.
  let dragging = -1;
  let rect = { left: 0, top: 0 };
  const tAt = (clientX: number): number => {
    const { x0, x1 } = layout(theme());
    return Math.min(1, Math.max(0, (clientX - rect.left - x0) / (x1 - x0)));
  };
  const setT = (clientX: number): void => {
    const t = Math.round(tAt(clientX) * 1000) / 1000;
    store.set((s) => ({ ...s, t }));
  };
  function pick(clientX: number, clientY: number): number | undefined {
    const { n, stacked } = store.get();
    const th = theme();
    return bernsteinAt(layout(th), th, { n, stacked }, tAt(clientX), clientY - rect.top);
  }
  disposer.listen(element, 'pointerdown', (e) => {
    const ev = e as PointerEvent;
    if (ev.button !== 0) return;
    dragging = ev.pointerId;
    element.setPointerCapture(ev.pointerId);
    const r = element.getBoundingClientRect();
    rect = { left: r.left, top: r.top };
    cursor.focus({ preventScroll: true });
    setT(ev.clientX);
  });
  disposer.listen(element, 'pointermove', (e) => {
    const ev = e as PointerEvent;
    if (ev.pointerId === dragging) {
      setT(ev.clientX);
      return;
    }
    if (ev.pointerType === 'touch') return;
    const r = element.getBoundingClientRect();
    rect = { left: r.left, top: r.top };
    const hover = pick(ev.clientX, ev.clientY);
    if (hover !== store.get().hover) store.set((s) => ({ ...s, hover }));
  });
  const stop = (e: Event): void => {
    if ((e as PointerEvent).pointerId === dragging) dragging = -1;
  };
  disposer.listen(element, 'pointerup', stop);
  disposer.listen(element, 'pointercancel', stop);
  disposer.listen(element, 'lostpointercapture', stop);
  disposer.listen(element, 'pointerleave', () => {
    if (store.get().hover !== undefined) store.set((s) => ({ ...s, hover: undefined }));
  });
  disposer.listen(cursor, 'keydown', (e) => {
    const move = sliderMove(e as KeyboardEvent);
    if (!move) return;
    e.preventDefault();
    store.set((s) => ({ ...s, t: moveValue(move, s.t, 0, 1) }));
  });
  disposer.add(onSettingsChange(() => render()));

  return {
    element,
    render,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
