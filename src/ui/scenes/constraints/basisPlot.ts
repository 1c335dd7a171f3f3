/**
 * The blending functions of the student's basis, B(t) = T(t)·M: one polynomial per
 * geometry row, plotted over 0 ≤ t ≤ 1 with the constraints' t marked, and written
 * exactly in the legend. At a value constraint's t its own function is 1, the others 0.
 */
import { drawBlendingCurves } from '../../../render/blendingCurves';
import { drawPlotFrame } from '../../../render/plotFrame';
import type { RationalMatrix } from '../../../math';
import { blendingPolynomials, formatDecimal, sampleBlending, toNumbers } from '../../../math';
import { GEOMETRY_DASH_NAMES } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import { createSurface } from '../../../render/surface';
import { blendingFunctionTex } from '../../../tex/blendingTex';
import { Disposer, h } from '../../kit/dom';
import { registerFigurePart } from '../../kit/exportSources';
import { renderTex } from '../../kit/katexView';
import { lineSwatch } from '../../parts/lineSwatch';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
import { slotLabel, slotT } from './constraintSet';
import type { ConstraintsState } from './state';
import { derive } from './state';

export interface BasisPlot {
  readonly element: HTMLElement;
  destroy(): void;
}

const SAMPLES = 121;
const TITLE = 'Your blending functions B(t) = T(t)·M';

export function createBasisPlot(store: Store<ConstraintsState>, theme: FigureTheme): BasisPlot {
  const disposer = new Disposer();
  const canvas = h('canvas', { class: 'plot-canvas', 'aria-hidden': 'true' });
  const stage = h('div', { class: 'plot-stage cs-plot-stage' }, canvas);
  const legend = h('ul', { class: 'plot-legend cs-plot-legend' });
  const empty = h('p', {
    class: 'cs-empty',
    text: 'No blending functions: without M = A⁻¹ there is nothing to plot.',
  });
  const element = h(
    'section',
    { class: 'part blending-plot cs-plot' },
    h('h2', { class: 'part-title', text: TITLE }),
    stage,
    legend,
    empty,
  );

  const surface = createSurface(canvas, () => draw());
  disposer.add(() => surface.destroy());
  registerFigurePart(canvas, {
    size: () => ({ width: surface.width, height: surface.height }),
    draw(pen) {
      const s = store.get();
      const d = derive(s);
      // A singular choice has no plot (its stage is hidden, so no export asks for it).
      if (d.result.kind === 'inverse')
        paint(pen, surface.width, surface.height, s, d.result.inverse);
    },
    caption: () => TITLE,
  });

  let shownInverse: RationalMatrix | undefined;
  let shownSlots: ConstraintsState['slots'] | undefined;

  function rebuildLegend(s: ConstraintsState, m: RationalMatrix | undefined): void {
    legend.replaceChildren();
    stage.hidden = !m;
    empty.hidden = !!m;
    if (!m) return;
    blendingPolynomials(m).forEach((p, j) => {
      // The scheme's own colours, as the curves have: the legend is built again when it changes.
      const color = theme.current().geometry[j]!;
      const formula = h('span', { class: 'legend-formula' });
      renderTex(formula, blendingFunctionTex(j, p, color));
      const what = h('span', {
        class: 'legend-value',
        text: `weight of G${j + 1} = ${slotLabel(s.slots[j as 0])}`,
      });
      legend.append(
        h(
          'li',
          { 'aria-label': `B${j + 1}, the weight of G${j + 1}, ${GEOMETRY_DASH_NAMES[j]} line` },
          lineSwatch(j, color),
          formula,
          what,
        ),
      );
    });
  }

  function draw(): void {
    const s = store.get();
    const d = derive(s);
    const inverse = d.result.kind === 'inverse' ? d.result.inverse : undefined;
    if (inverse !== shownInverse || s.slots !== shownSlots) {
      shownInverse = inverse;
      shownSlots = s.slots;
      rebuildLegend(s, inverse);
    }
    if (!inverse || surface.width < 2) return;
    const pen = surface.begin();
    pen.clearRect(0, 0, surface.width, surface.height);
    paint(pen, surface.width, surface.height, s, inverse);
  }

  /** The plot of the basis functions M = `inverse` of the constraints in `s`. */
  function paint(
    pen: Pen,
    width: number,
    height: number,
    s: ConstraintsState,
    inverse: RationalMatrix,
  ): void {
    const m = toNumbers(inverse);
    const th = theme.current();
    const k = th.strokeScale;
    pen.fillStyle = th.background;
    pen.fillRect(0, 0, width, height);

    const { values, min, max } = sampleBlending(m, SAMPLES);
    const lo = min - 0.05;
    const hi = max + 0.05;
    const x0 = th.fontSize * 3.2;
    const x1 = width - 14;
    const y0 = height - th.fontSize * 2.2;
    const y1 = th.fontSize * 1.6;
    const X = (u: number): number => x0 + u * (x1 - x0);
    const Y = (v: number): number => y0 - ((v - lo) / (hi - lo)) * (y0 - y1);

    // Grid: t in tenths; weights at every half (quarters when the range is small).
    const stepV = hi - lo > 4 ? 1 : hi - lo > 2 ? 0.5 : 0.25;
    drawPlotFrame(pen, { x0, x1, y0, y1, X, Y, lo, hi }, th, stepV);

    pen.fillStyle = th.label;
    pen.font = `${th.fontSize}px ${th.fontFamily}`;
    pen.textAlign = 'right';
    pen.textBaseline = 'middle';
    for (let v = Math.ceil(lo); v <= hi; v += 1) pen.fillText(formatDecimal(v), x0 - 5, Y(v));
    pen.textAlign = 'center';
    pen.textBaseline = 'top';
    pen.fillText('0', X(0), y0 + 4);
    pen.fillText('1', X(1), y0 + 4);
    pen.font = `italic ${th.fontSize + 1}px ${th.fontFamily}`;
    pen.fillText('t', X(0.5), y0 + 4);

    // The constraints' t: where the basis was told something.
    const ts = [...new Map(s.slots.map((x) => [slotT(x).toString(), slotT(x)])).values()];
    pen.save();
    pen.strokeStyle = th.axis;
    pen.setLineDash([3, 4]);
    pen.lineWidth = 1.25 * k;
    pen.font = `600 ${th.fontSize}px ${th.fontFamily}`;
    pen.fillStyle = th.label;
    pen.textBaseline = 'bottom';
    for (const t of ts) {
      const x = Math.round(X(t.toNumber())) + 0.5;
      pen.beginPath();
      pen.moveTo(x, y1);
      pen.lineTo(x, y0);
      pen.stroke();
      pen.textAlign = t.toNumber() < 0.05 ? 'left' : t.toNumber() > 0.95 ? 'right' : 'center';
      pen.fillText(`t = ${t.toString()}`, x, y1 - 2);
    }
    pen.restore();

    drawBlendingCurves(pen, values, { X, Y }, th);
  }

  disposer.add(
    store.subscribe((s, prev) => {
      if (s.slots !== prev.slots) draw();
    }),
  );
  disposer.add(
    theme.onChange(() => {
      // The legend's TeX carries the colours of the scheme: build it again.
      shownInverse = undefined;
      draw();
    }),
  );
  draw();

  return {
    element,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
