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
import type { FigureTheme } from '../../kit/figureTheme';
import { plotCursor, scrubT, showCursorValue } from '../../parts/plotScrub';
import type { Store } from '../../kit/store';
import type { BernsteinState } from './state';

export interface BernsteinPlot {
  readonly element: HTMLElement;
  render(): void;
  destroy(): void;
}

export function createBernsteinPlot(
  store: Store<BernsteinState>,
  figureTheme: FigureTheme,
): BernsteinPlot {
  const disposer = new Disposer();
  const canvas = h('canvas', { class: 'plot-canvas', 'aria-hidden': 'true' });
  const cursor = plotCursor('t on the Bernstein plot', 1);
  const element = h('div', { class: 'plot-stage bern-stage' }, canvas, cursor);
  const surface = createSurface(canvas, () => render());
  disposer.add(() => surface.destroy());
  // Drawn at the canvas's own size: the layout below reads it from the surface.
  registerFigurePart(canvas, {
    size: () => ({ width: surface.width, height: surface.height }),
    draw: (pen) => draw(pen, figureTheme.current(), store.get()),
  });

  const layout = (th: Theme): PlotBox => bernsteinPlotBox(surface.width, surface.height, th);

  function render(): void {
    if (surface.width < 2) return;
    const s = store.get();
    const th = figureTheme.current();
    const pen = surface.clear();
    draw(pen, th, s);
    const values = Array.from({ length: s.n + 1 }, (_, i) => formatDecimal(bernstein(s.n, i, s.t)));
    showCursorValue(
      cursor,
      formatDecimal(s.t),
      `t = ${formatDecimal(s.t)}; values ${values.join(', ')}`,
    );
  }

  function draw(pen: Pen, th: Theme, s: BernsteinState): void {
    const v = { n: s.n, t: s.t, emphasis: s.hover ?? s.focus, stacked: s.stacked };
    drawBernsteinPlot(pen, surface.width, surface.height, th, v);
  }

  // Pointer: a drag sets t (the one scrubber of every plot); hovering picks the function under it.
  let rect = { left: 0, top: 0 };
  const scrub = scrubT(disposer, {
    stage: element,
    cursor,
    tAt(x) {
      const { x0, x1 } = layout(figureTheme.current());
      return (x - x0) / (x1 - x0);
    },
    tMax: () => 1,
    setT: (next) => store.set((s) => ({ ...s, t: next(s.t) })),
  });
  function pick(clientX: number, clientY: number): number | undefined {
    const { n, stacked } = store.get();
    const th = figureTheme.current();
    const t = Math.min(
      1,
      Math.max(0, (clientX - rect.left - layout(th).x0) / (layout(th).x1 - layout(th).x0)),
    );
    return bernsteinAt(layout(th), th, { n, stacked }, t, clientY - rect.top);
  }
  disposer.listen(element, 'pointermove', (e) => {
    const ev = e as PointerEvent;
    if (scrub.dragging() || ev.pointerType === 'touch') return;
    const r = element.getBoundingClientRect();
    rect = { left: r.left, top: r.top };
    const hover = pick(ev.clientX, ev.clientY);
    if (hover !== store.get().hover) store.set((s) => ({ ...s, hover }));
  });
  disposer.listen(element, 'pointerleave', () => {
    if (store.get().hover !== undefined) store.set((s) => ({ ...s, hover: undefined }));
  });
  disposer.add(figureTheme.onChange(() => render()));

  return {
    element,
    render,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
