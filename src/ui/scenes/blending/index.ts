/**
 * Scene `blending`: Q(t) = B(t)·G as a weighted sum of the rows of G, built tip
 * to tail from the origin, for the same curve in Hermite and in Bezier terms side
 * by side — one t, one shape, two sets of weights.
 */
import './blending.css';
import { basis } from '../../../math';
import { createBlendingPlot } from '../../parts/blendingPlot';
import { appendChildren, h } from '../../kit/dom';
import { defineScene } from '../../kit/scene';
import { createTControl } from '../../parts/tControl';
import { appendTexText, onScreen } from '../../kit/texText';
import { createFigureView } from '../../parts/figureView';
import { figureStore } from './linkedStores';
import type { BlendingState } from './state';
import { FAMILIES, blendingParams, defaultBlendingState, parseBlendingParams } from './state';
import { createSumPanel } from './sumPanel';
import { drawTipToTail, tipToTailPoints } from './tipToTail';

export const scene = defineScene({
  intro: [
    [
      'Each blending function weighs one row of the geometry vector: $Q(t) = B(t)\\,G = B_1 G_1 + B_2 G_2 + B_3 G_3 + B_4 G_4$. The arrows add the weighted rows tip to tail, from the origin $O$ to the point on the curve — for one curve, in Hermite terms on the left and Bezier terms on the right.',
      onScreen(' Move $t$ or drag a point: both', ' For every $t$ and every point, both'),
      ' sums reach the same $Q(t)$, with different weights.',
    ],
    'The Bernstein weights are never negative and sum to 1 — a convex combination, hence the convex hull property. The Hermite weights of $P_1$ and $P_4$ sum to 1, but the tangents are weighted freely: $R_4$’s weight $t^3 - t^2$ is negative all along the segment.',
  ],
  practice: [{ kind: 'hermite-weights', label: 'the weights at t' }],
  parse: parseBlendingParams,
  defaults: defaultBlendingState,
  params: blendingParams,
  // Undo tracks both figures' G as they were (converting back and forth would add noise).
  history: {
    pick: (s: BlendingState) => ({
      geometries: s.figures.map((f) => f.geometry),
      edited: s.edited,
    }),
    put: (s, v) => ({
      figures: s.figures.map((f, i) => {
        const geometry = v.geometries[i];
        return geometry ? { ...f, geometry } : f;
      }),
      edited: v.edited,
    }),
  },
  build({ store, frame, theme, controls, own }) {
    const stores = FAMILIES.map((_, i) => figureStore(store, i));
    const tControl = own(createTControl(stores[0]!));
    controls(tControl.element);
    const columns = FAMILIES.map((id, i) => {
      const b = basis(id);
      const figure = stores[i]!;
      const view = own(
        createFigureView(figure, {
          label: `${b.name} figure: drag the handles, or focus one and use the arrow keys`,
          theme,
          overlay: drawTipToTail,
          fitPoints: tipToTailPoints,
        }),
      );
      const plot = own(createBlendingPlot(figure, theme));
      const sum = own(createSumPanel(figure));
      const title = appendTexText(
        h('h2', { class: 'family-title' }),
        `${b.name === 'Bezier' ? 'Bezier (Bernstein)' : b.name}: $\\mathbf{Q}(t) = \\mathbf{B}_${b.symbol}(t)\\,\\mathbf{G}_${b.symbol}$`,
      );
      const column = h(
        'section',
        { class: 'family', 'data-figure': id, 'aria-label': `${b.name} figure` },
        title,
        view.element,
        plot.element,
        sum.element,
      );
      return { view, column };
    });
    appendChildren(
      frame.body,
      h('div', { class: 'blending-grid' }, ...columns.map((c) => c.column)),
    );
    return { fit: () => columns.forEach((c) => c.view.fit()) };
  },
});
