/**
 * The blending functions of the student's basis, B(t) = T(t)·M: one polynomial per
 * geometry row, plotted over 0 ≤ t ≤ 1 with the constraints' t marked, and written
 * exactly in the legend. At a value constraint's t its own function is 1, the others 0.
 */
import type { RationalMatrix } from '../../../math';
import { blendingPolynomials, sampleBlending, toNumbers } from '../../../math';
import type { Theme } from '../../../render/palette';
import { GEOMETRY_DASH_NAMES } from '../../../render/palette';
import { drawBasisPlot } from '../../../render/plots/basisPlot';
import type { Pen } from '../../../render/pen';
import { createSurface } from '../../../render/surface';
import { blendingFunctionTex } from '../../../tex/blendingTex';
import { appendChildren, clearChildren, Disposer, h } from '../../kit/dom';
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

/** A legend line per function: its line, B_j(t) in TeX, and whose weight it is. */
function legendItems(s: ConstraintsState, m: RationalMatrix, th: Theme): HTMLElement[] {
  return blendingPolynomials(m).map((p, j) => {
    // The scheme's own colours, as the curves have: the legend is built again when it changes.
    const color = th.geometry[j]!;
    const formula = h('span', { class: 'legend-formula' });
    renderTex(formula, blendingFunctionTex(j, p, color));
    const what = h('span', {
      class: 'legend-value',
      text: `weight of G${j + 1} = ${slotLabel(s.slots[j as 0])}`,
    });
    return h(
      'li',
      { 'aria-label': `B${j + 1}, the weight of G${j + 1}, ${GEOMETRY_DASH_NAMES[j]} line` },
      lineSwatch(j, color),
      formula,
      what,
    );
  });
}

/** The plot of the basis functions M = `inverse` of the constraints in `s`. */
function paintBasisPlot(
  pen: Pen,
  width: number,
  height: number,
  th: Theme,
  s: ConstraintsState,
  inverse: RationalMatrix,
): void {
  // The constraints' t, each once: where the basis was told something.
  const ts = [...new Map(s.slots.map((x) => [slotT(x).toString(), slotT(x)])).values()];
  const blending = sampleBlending(toNumbers(inverse), SAMPLES);
  drawBasisPlot(pen, width, height, th, { blending, ts });
}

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
    clearChildren(legend);
    stage.hidden = !m;
    empty.hidden = !!m;
    if (m) appendChildren(legend, ...legendItems(s, m, theme.current()));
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
    const pen = surface.clear();
    paint(pen, surface.width, surface.height, s, inverse);
  }

  const paint = (pen: Pen, w: number, hgt: number, s: ConstraintsState, m: RationalMatrix): void =>
    paintBasisPlot(pen, w, hgt, theme.current(), s, m);

  disposer.add(store.subscribe((s, prev) => (s.slots !== prev.slots ? draw() : undefined)));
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
