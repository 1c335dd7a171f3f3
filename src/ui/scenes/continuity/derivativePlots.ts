/**
 * Small multiples across the joints, on one shared t axis: Q(t), Q'(t) with the speed, Q''(t)
 * (drawn by render/plots/derivativePlots.ts), with their legend and a readout of the values at
 * t. Drag on the plots (or use the arrow keys) to move t.
 */
import { formatDecimal, formatPoint } from '../../../math';
import type { Theme } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import type { PanelVerdict } from '../../../render/plots/derivativePlots';
import { derivativePlotsLayout, drawDerivativePlots } from '../../../render/plots/derivativePlots';
import { createSurface } from '../../../render/surface';
import { Disposer, h } from '../../kit/dom';
import { registerFigurePart } from '../../kit/exportSources';
import { plotCursor, scrubT, showCursorValue } from '../../parts/plotScrub';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
import { textWidth } from '../../kit/textWidth';
import type { ChainCurves } from './chainCurves';
import type { ChainState } from './chainState';
import { locate } from './chainState';
import { jointReports } from './jointReports';

export interface DerivativePlots {
  readonly element: HTMLElement;
  draw(): void;
  destroy(): void;
}

/** How to read the plots: the line styles, the band, the marks at a joint. */
function plotsLegend(): HTMLElement {
  const swatch = (cls: string): HTMLElement =>
    h('span', { class: `swatch ${cls}`, 'aria-hidden': 'true' });
  return h(
    'ul',
    { class: 'plot-legend continuity-plot-legend' },
    h('li', {}, swatch('swatch-x'), 'x: solid'),
    h('li', {}, swatch('swatch-dashed swatch-y'), 'y: dashed'),
    h('li', {}, swatch('swatch-speed'), 'speed |Q′|: grey band'),
    h(
      'li',
      {},
      h('span', { class: 'marker-pair', 'aria-hidden': 'true', text: '● ○' }),
      'at a joint: the left segment’s end (disc) and the right one’s start (ring)',
    ),
  );
}

const value: [number, number] = [0, 0];

/** The values the cursor reads, in words: Q, Q′, the speed and Q″ at t. */
function readoutText(t: number, segment: number, u: number, curves: ChainCurves): string {
  curves.at(segment, u, 0, value);
  const q = formatPoint(value);
  curves.at(segment, u, 1, value);
  const v = formatPoint(value);
  const speed = formatDecimal(Math.hypot(value[0], value[1]));
  curves.at(segment, u, 2, value);
  const a = formatPoint(value);
  return `At t = ${formatDecimal(t)} (segment ${segment + 1}, u = ${formatDecimal(u)}): Q = ${q}, Q′ = ${v}, |Q′| = ${speed}, Q″ = ${a}.`;
}

/**
 * What each panel says, beside the canvas for tests and for authors checking a state (the
 * canvas is hidden from screen readers, whose words come from the badges and the table), and
 * where each verdict was placed (canvas px: x,y,w,h), for the test that no line crosses it.
 */
function keepVerdicts(stage: HTMLElement, canvas: HTMLElement, verdicts: PanelVerdict[]): void {
  const said = verdicts.map((v) => v.said).join('; ');
  if (stage.dataset.verdicts !== said) stage.dataset.verdicts = said;
  const placed = verdicts
    .map(({ box }) => [box.x, box.y, box.w, box.h].map((v) => Math.round(v)).join(','))
    .join(';');
  if (canvas.dataset.verdictBoxes !== placed) canvas.dataset.verdictBoxes = placed;
}

export function createDerivativePlots(
  store: Store<ChainState>,
  curves: ChainCurves,
  figureTheme: FigureTheme,
): DerivativePlots {
  const disposer = new Disposer();
  const canvas = h('canvas', { class: 'plot-canvas', 'aria-hidden': 'true' });
  const cursor = plotCursor('t on the plots');
  const stage = h('div', { class: 'plot-stage continuity-plot-stage' }, canvas, cursor);
  const legend = plotsLegend();
  const readout = h('p', { class: 'plot-readout', 'aria-live': 'off' });
  const element = h('div', { class: 'derivative-plots' }, stage, legend, readout);

  const surface = createSurface(canvas, () => draw());
  disposer.add(() => surface.destroy());
  registerFigurePart(canvas, {
    size: () => ({ width: surface.width, height: surface.height }),
    draw: (pen) => paint(pen),
  });

  const layout = (th: Theme): { left: number; right: number } =>
    derivativePlotsLayout(surface.height, th);

  function draw(): void {
    if (surface.width < 2 || curves.count === 0) return;
    const pen = surface.clear();
    paint(pen);
  }

  /** The three panels at the canvas's size, onto the screen or an export's pen. */
  function paint(pen: Pen): void {
    const s = store.get();
    const n = curves.count;
    if (n === 0) return;
    const values = {
      curves,
      reports: jointReports(s.basis, s.segments),
      t: s.t,
      at: locate(s.t, n),
    };
    const th = figureTheme.current();
    const verdicts = drawDerivativePlots(pen, surface.width, surface.height, th, values, textWidth);
    keepVerdicts(stage, canvas, verdicts);
  }

  function show(s: ChainState): void {
    const n = s.segments.length;
    cursor.setAttribute('aria-valuemax', String(n));
    const { segment, u } = locate(s.t, n);
    const where = `segment ${segment + 1} at u = ${formatDecimal(u)}`;
    showCursorValue(cursor, String(s.t), `t = ${formatDecimal(s.t)}, ${where}`);
    if (curves.count > 0) readout.textContent = readoutText(s.t, segment, u, curves);
  }

  // Drag on the plots, or the keys on their cursor, move t along the whole chain.
  scrubT(disposer, {
    stage,
    cursor,
    tAt(x) {
      const { left, right } = layout(figureTheme.current());
      return ((x - left) / (surface.width - left - right)) * store.get().segments.length;
    },
    tMax: () => store.get().segments.length,
    setT: (next) => store.set((s) => ({ ...s, playing: false, t: next(s.t) })),
  });
  disposer.add(figureTheme.onChange(() => draw()));

  show(store.get());
  return {
    element,
    draw() {
      show(store.get());
      draw();
    },
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
