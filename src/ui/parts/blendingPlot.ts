/**
 * The blending plot: B(t) = T(t)·M, the four weights of the geometry rows, over t ∈ [0, 1]
 * (drawn by render/plots/blendingPlot.ts), with a draggable t cursor, and a legend with each
 * function's formula and its weight at t.
 */
import type { BasisId, BlendingSamples } from '../../math';
import { basis, blendingValues, formatDecimal, sampleBlending } from '../../math';
import { GEOMETRY_DASH_NAMES } from '../../render/palette';
import type { Pen } from '../../render/pen';
import type { BlendingPlotBox } from '../../render/plots/blendingPlot';
import { blendingPlotBox, drawBlendingPlot } from '../../render/plots/blendingPlot';
import { createSurface } from '../../render/surface';
import { blendingLegendTex } from '../../tex/blendingTex';
import type { CurveFigureState } from './curveState';
import { appendChildren, clearChildren, Disposer, h, setChildren } from '../kit/dom';
import { registerFigurePart } from '../kit/exportSources';
import { plotCursor, scrubT, showCursorValue } from './plotScrub';
import { renderTex } from '../kit/katexView';
import { lineSwatch } from './lineSwatch';
import type { FigureTheme } from '../kit/figureTheme';
import type { Store } from '../kit/store';

export interface BlendingPlot {
  readonly element: HTMLElement;
  destroy(): void;
}

const PLOT_SAMPLES = 121;

/** Each basis's curves, sampled once: the plot redraws on every change of t. */
const plotCache = new Map<BasisId, BlendingSamples>();

function plotData(id: BasisId): BlendingSamples {
  let data = plotCache.get(id);
  if (!data) plotCache.set(id, (data = sampleBlending(basis(id).matrix, PLOT_SAMPLES)));
  return data;
}

/** The legend's TeX of basis `id` (for the warm-up before a basis switch). */
export function legendTex(id: BasisId, colors: readonly string[]): string[] {
  return basis(id).labels.map((_, j) => blendingLegendTex(id, j, colors[j]!));
}

/** One line of the legend: its line's swatch, its function's formula, its weight at t. */
interface LegendItem {
  readonly item: HTMLElement;
  readonly swatch: HTMLElement;
  readonly formula: HTMLElement;
  readonly value: HTMLElement;
}

const legendLabel = (id: BasisId, j: number): string =>
  `weight of ${basis(id).labels[j as 0 | 1 | 2 | 3]}, ${GEOMETRY_DASH_NAMES[j]} line`;

/**
 * The legend of basis `id`: for each row of G its line, its function in TeX, and a place for
 * its weight at t (written on every change of t).
 */
function fillLegend(legend: HTMLElement, id: BasisId, colors: readonly string[]): LegendItem[] {
  clearChildren(legend);
  return basis(id).labels.map((_, j) => {
    const color = colors[j]!;
    const formula = h('span', { class: 'legend-formula' });
    renderTex(formula, blendingLegendTex(id, j, color));
    const value = h('span', { class: 'legend-value' });
    const swatch = lineSwatch(j, color);
    const item = h('li', { 'aria-label': legendLabel(id, j) }, swatch, formula, value);
    appendChildren(legend, item);
    return { item, swatch, formula, value };
  });
}

/**
 * The legend of another basis with as many rows, written into the lines there are: the lines
 * and swatches stay, and each formula keeps what it shares with the last (kit/morph.ts).
 */
function refillLegend(items: readonly LegendItem[], id: BasisId, colors: readonly string[]) {
  items.forEach(({ item, swatch, formula }, j) => {
    const color = colors[j]!;
    const label = legendLabel(id, j);
    if (item.getAttribute('aria-label') !== label) item.setAttribute('aria-label', label);
    swatch.style.setProperty('--swatch-color', color);
    renderTex(formula, blendingLegendTex(id, j, color));
  });
}

/** The plot's part of the page: its title, the canvas with its t cursor, the legend. */
function plotElements() {
  const title = h('h2', { class: 'part-title' });
  const canvas = h('canvas', { class: 'plot-canvas', 'aria-hidden': 'true' });
  const cursor = plotCursor('t on the blending plot', 1);
  const stage = h('div', { class: 'plot-stage' }, canvas, cursor);
  const legend = h('ul', { class: 'plot-legend' });
  const element = h('section', { class: 'part blending-plot' }, title, stage, legend);
  return { element, title, canvas, cursor, stage, legend };
}

/** The weights at t, in the legend and on the cursor for screen readers. */
function showWeights(items: readonly LegendItem[], cursor: HTMLElement, id: BasisId, t: number) {
  const values = blendingValues(basis(id).matrix, t);
  items.forEach(({ value }, j) => (value.textContent = `= ${formatDecimal(values[j] ?? NaN)}`));
  const weights = values.map(formatDecimal).join(', ');
  showCursorValue(cursor, formatDecimal(t), `t = ${formatDecimal(t)}; weights ${weights}`);
}

/** The plot of one basis's blending functions; `basisOf` picks which (the figure's own, or a fixed one to compare). */
/** Drag on the plot, or the keys on its cursor, move t. */
function scrubPlot<S extends CurveFigureState>(
  disposer: Disposer,
  store: Store<S>,
  parts: { readonly stage: HTMLElement; readonly cursor: HTMLElement },
  layout: () => BlendingPlotBox,
): void {
  scrubT(disposer, {
    ...parts,
    tAt(x) {
      const { x0, x1 } = layout();
      return (x - x0) / (x1 - x0);
    },
    tMax: () => 1,
    setT: (next) => store.set((s) => ({ ...s, playing: false, t: next(s.t) })),
  });
}

export function createBlendingPlot<S extends CurveFigureState>(
  store: Store<S>,
  figureTheme: FigureTheme,
  basisOf: (s: S) => BasisId = (s) => s.basis,
): BlendingPlot {
  const disposer = new Disposer();
  const theme = (): ReturnType<FigureTheme['current']> => figureTheme.current();
  const { element, title, canvas, cursor, stage, legend } = plotElements();

  let legendItems: LegendItem[] = [];
  // The legend exists from the start, so the figure's height is known before the first frame.
  let shownBasis: BasisId | undefined = basisOf(store.get());
  rebuildLegend(shownBasis);
  const surface = createSurface(canvas, () => draw());
  disposer.add(() => surface.destroy());
  registerFigurePart(canvas, {
    size: () => ({ width: surface.width, height: surface.height }),
    draw: (pen) => drawPlot(pen, basisOf(store.get()), store.get().t),
    caption: () => title.textContent ?? '',
  });

  function rebuildLegend(id: BasisId): void {
    setChildren(title, `${basis(id).name} blending functions B(t) = T(t)·M`);
    const colors = theme().geometry;
    if (legendItems.length === basis(id).labels.length) refillLegend(legendItems, id, colors);
    else legendItems = fillLegend(legend, id, colors);
  }

  const layout = (): BlendingPlotBox => blendingPlotBox(surface.width, surface.height, theme());

  function draw(): void {
    const s = store.get();
    const id = basisOf(s);
    // The canvas first: a canvas's font waits for the page's styles, so text drawn after the
    // new legend is in would restyle it from inside this script (3–7 ms of a basis switch),
    // rather than once, in the frame's own style pass.
    const pen = surface.clear();
    drawPlot(pen, id, s.t);
    if (id !== shownBasis) {
      shownBasis = id;
      rebuildLegend(id);
    }
    showWeights(legendItems, cursor, id, s.t);
  }

  function drawPlot(pen: Pen, id: BasisId, t: number): void {
    const weights = blendingValues(basis(id).matrix, t);
    drawBlendingPlot(pen, surface.width, surface.height, theme(), {
      data: plotData(id),
      weights,
      t,
    });
  }

  scrubPlot(disposer, store, { stage, cursor }, layout);

  const changed = (s: S, p: S): boolean => s.t !== p.t || basisOf(s) !== basisOf(p);
  disposer.add(store.subscribe((s, p) => (changed(s, p) ? draw() : undefined)));
  disposer.add(
    figureTheme.onChange(() => {
      shownBasis = undefined; // the legend's TeX carries the scheme's colours: build it again
      draw();
    }),
  );

  return {
    element,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
