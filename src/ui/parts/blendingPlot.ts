/**
 * The blending plot: B(t) = T(t)·M, the four weights of the geometry rows,
 * over t ∈ [0, 1], with a draggable t cursor and the weights at t as bars.
 */
import { drawBlendingCurves } from '../../render/blendingCurves';
import { drawPlotFrame } from '../../render/plotFrame';
import type { BasisId, BlendingSamples } from '../../math';
import { basis, blendingValues, formatDecimal, sampleBlending } from '../../math';
import { GEOMETRY_DASH_NAMES } from '../../render/palette';
import type { Pen } from '../../render/pen';
import { createSurface } from '../../render/surface';
import { blendingLegendTex } from '../../tex/blendingTex';
import type { CurveFigureState } from './curveState';
import { Disposer, h } from '../kit/dom';
import { registerFigurePart } from '../kit/exportSources';
import { scrubT } from './plotScrub';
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

/** The plot of one basis's blending functions; `basisOf` picks which (the figure's own, or a fixed one to compare). */
export function createBlendingPlot<S extends CurveFigureState>(
  store: Store<S>,
  figureTheme: FigureTheme,
  basisOf: (s: S) => BasisId = (s) => s.basis,
): BlendingPlot {
  const disposer = new Disposer();
  const theme = (): ReturnType<FigureTheme['current']> => figureTheme.current();
  const title = h('h3', { class: 'part-title' });
  const canvas = h('canvas', { class: 'plot-canvas', 'aria-hidden': 'true' });
  const cursor = h('div', {
    class: 'plot-slider',
    role: 'slider',
    tabindex: 0,
    'aria-valuemin': 0,
    'aria-valuemax': 1,
    'aria-label': 't on the blending plot',
  });
  const stage = h('div', { class: 'plot-stage' }, canvas, cursor);
  const legend = h('ul', { class: 'plot-legend' });
  const element = h('section', { class: 'part blending-plot' }, title, stage, legend);

  let legendValues: HTMLElement[] = [];
  let shownBasis: BasisId | undefined;

  // The legend exists from the start, so the figure's height is known before the first frame.
  shownBasis = basisOf(store.get());
  rebuildLegend(shownBasis);
  const surface = createSurface(canvas, () => draw());
  disposer.add(() => surface.destroy());
  registerFigurePart(canvas, {
    size: () => ({ width: surface.width, height: surface.height }),
    draw: (pen) => drawPlot(pen, basisOf(store.get()), store.get().t),
    caption: () => title.textContent ?? '',
  });

  function rebuildLegend(id: BasisId): void {
    const b = basis(id);
    title.textContent = `${b.name} blending functions B(t) = T(t)·M`;
    legend.replaceChildren();
    legendValues = b.labels.map((_, j) => {
      const color = theme().geometry[j]!;
      const formula = h('span', { class: 'legend-formula' });
      renderTex(formula, blendingLegendTex(id, j, color));
      const value = h('span', { class: 'legend-value' });
      legend.append(
        h(
          'li',
          {
            'aria-label': `weight of ${b.labels[j as 0 | 1 | 2 | 3]}, ${GEOMETRY_DASH_NAMES[j]} line`,
          },
          lineSwatch(j, color),
          formula,
          value,
        ),
      );
      return value;
    });
  }

  function layout(): { x0: number; x1: number; y0: number; y1: number; barsX: number } {
    const th = theme();
    // Room for at least the word "weights" under the bars, even in a narrow plot.
    const barsW = Math.min(120, Math.max(surface.width * 0.22, th.fontSize * 4.2));
    return {
      x0: th.fontSize * 3.2,
      x1: surface.width - barsW - 16,
      y0: surface.height - th.fontSize * 2.2,
      y1: th.fontSize * 1.2,
      barsX: surface.width - barsW,
    };
  }

  function draw(): void {
    const s = store.get();
    const id = basisOf(s);
    if (id !== shownBasis) {
      shownBasis = id;
      rebuildLegend(id);
    }
    const pen = surface.begin();
    pen.clearRect(0, 0, surface.width, surface.height);
    drawPlot(pen, id, s.t);
    const values = blendingValues(basis(id).matrix, s.t);
    legendValues.forEach((el, j) => (el.textContent = `= ${formatDecimal(values[j] ?? NaN)}`));
    cursor.setAttribute('aria-valuenow', formatDecimal(s.t));
    cursor.setAttribute(
      'aria-valuetext',
      `t = ${formatDecimal(s.t)}; weights ${values.map(formatDecimal).join(', ')}`,
    );
  }

  function drawPlot(pen: Pen, id: BasisId, t: number): void {
    const th = theme();
    const k = th.strokeScale;
    const data = plotData(id);
    const { x0, x1, y0, y1, barsX } = layout();
    const lo = Math.min(0, data.min - 0.05);
    const hi = Math.max(1, data.max + 0.05);
    const X = (u: number): number => x0 + u * (x1 - x0);
    const Y = (v: number): number => y0 - ((v - lo) / (hi - lo)) * (y0 - y1);

    pen.fillStyle = th.background;
    pen.fillRect(0, 0, surface.width, surface.height);
    // Grid: t in tenths, weights in quarters.
    drawPlotFrame(pen, { x0, x1, y0, y1, X, Y, lo, hi }, th, 0.25);
    pen.fillStyle = th.label;
    pen.font = `${th.fontSize}px ${th.fontFamily}`;
    pen.textAlign = 'center';
    pen.textBaseline = 'top';
    for (const u of [0, 0.5, 1]) pen.fillText(formatDecimal(u), X(u), y0 + 4);
    pen.font = `italic ${th.fontSize + 1}px ${th.fontFamily}`;
    pen.fillText('t', X(0.75), y0 + 4);
    pen.font = `${th.fontSize}px ${th.fontFamily}`;
    pen.textAlign = 'right';
    pen.textBaseline = 'middle';
    for (const v of [0, 0.5, 1])
      if (v >= lo && v <= hi) pen.fillText(formatDecimal(v), x0 - 5, Y(v));

    // The four functions.
    drawBlendingCurves(pen, data.values, { X, Y }, th);

    // The t cursor and the weights at t.
    const values = blendingValues(basis(id).matrix, t);
    const cx = X(t);
    pen.save();
    pen.strokeStyle = th.curve;
    pen.lineWidth = 1.5 * k;
    pen.beginPath();
    pen.moveTo(cx, y1 - 4);
    pen.lineTo(cx, y0);
    pen.stroke();
    values.forEach((v, j) => {
      pen.fillStyle = th.geometry[j]!;
      pen.strokeStyle = th.background;
      pen.lineWidth = 2;
      pen.beginPath();
      pen.arc(cx, Y(v), 4.5 * k, 0, Math.PI * 2);
      pen.fill();
      pen.stroke();
    });
    pen.fillStyle = th.curve;
    pen.font = `600 ${th.fontSize}px ${th.fontFamily}`;
    pen.textAlign = cx > (x0 + x1) / 2 ? 'right' : 'left';
    pen.textBaseline = 'top';
    pen.fillText(`t = ${formatDecimal(t)}`, cx + (cx > (x0 + x1) / 2 ? -6 : 6), y1 - 4);
    pen.restore();

    // Bars: the weights at t, each from zero, in the row's colour and pattern.
    const bw = (surface.width - barsX - 8) / 4;
    values.forEach((v, j) => {
      const bx = barsX + j * bw;
      const top = Y(Math.max(0, v));
      const bottom = Y(Math.min(0, v));
      pen.save();
      pen.fillStyle = th.geometry[j]!;
      pen.globalAlpha = 0.85;
      pen.fillRect(bx + 3, top, bw - 6, Math.max(1, bottom - top));
      pen.globalAlpha = 1;
      if (j % 2 === 1) {
        // A hatch on alternate bars: a cue besides colour.
        pen.strokeStyle = th.background;
        pen.lineWidth = 1.5;
        pen.beginPath();
        for (let yy = top + 4; yy < bottom; yy += 5) {
          pen.moveTo(bx + 3, yy);
          pen.lineTo(bx + bw - 3, yy);
        }
        pen.stroke();
      }
      pen.restore();
    });
    pen.strokeStyle = th.axis;
    pen.lineWidth = 1;
    pen.beginPath();
    pen.moveTo(barsX, Math.round(Y(0)) + 0.5);
    pen.lineTo(surface.width - 8, Math.round(Y(0)) + 0.5);
    pen.stroke();
    pen.fillStyle = th.label;
    pen.font = `${th.fontSize}px ${th.fontFamily}`;
    pen.textAlign = 'center';
    pen.textBaseline = 'top';
    const barsLabel = surface.width - barsX - 8 >= th.fontSize * 6.8 ? 'weights at t' : 'weights';
    pen.fillText(barsLabel, barsX + (surface.width - barsX - 8) / 2, y0 + 4);
  }

  // Drag on the plot, or the keys on its cursor, move t.
  scrubT(disposer, {
    stage,
    cursor,
    tAt(x) {
      const { x0, x1 } = layout();
      return (x - x0) / (x1 - x0);
    },
    tMax: () => 1,
    setT: (next) => store.set((s) => ({ ...s, playing: false, t: next(s.t) })),
  });

  disposer.add(
    store.subscribe((s, prev) => {
      if (s.t !== prev.t || basisOf(s) !== basisOf(prev)) draw();
    }),
  );
  disposer.add(
    figureTheme.onChange(() => {
      // The legend's TeX carries the colours of the scheme: build it again.
      shownBasis = undefined;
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
