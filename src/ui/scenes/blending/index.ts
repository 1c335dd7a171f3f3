/**
 * Scene `blending`: Q(t) = B(t)·G as a weighted sum of the rows of G, built tip
 * to tail from the origin, for the same curve in Hermite and in Bezier terms side
 * by side — one t, one shape, two sets of weights.
 */
import './blending.css';
import type { BasisId, GeometryVector } from '../../../math';
import { basis } from '../../../math';
import { createBlendingPlot } from '../../parts/blendingPlot';
import type { CurveFigureState } from '../../parts/curveState';
import { defaultCurveState, withBasis } from '../../parts/curveState';
import { Disposer, h } from '../../kit/dom';
import type { Scene } from '../../kit/scene';
import { addControl, createSceneFrame } from '../../kit/sceneFrame';
import { createTControl } from '../../parts/tControl';
import { appendTexText } from '../../kit/texText';
import { createUndoHistory } from '../../kit/undoHistory';
import { curveParams, parseCurveParams } from '../../kit/urlState';
import { createFigureView } from '../../parts/figureView';
import { linkStores } from './linkedStores';
import { createSumPanel } from './sumPanel';
import { drawTipToTail, tipToTailPoints } from './tipToTail';

/**
 * An S-bend lifted off the origin, so the first weighted row B1·P1 is an arrow
 * of its own: the lab's curve moved by (1, 1).
 */
const DEFAULT_BEZIER: GeometryVector = [
  [1, 1],
  [2, 4],
  [6, 5],
  [7, 2],
];

function defaultState(): CurveFigureState {
  return { ...defaultCurveState('bezier'), geometry: DEFAULT_BEZIER, showVelocity: false };
}

/** The two figures, left to right. */
const FAMILIES: readonly BasisId[] = ['hermite', 'bezier'];

export const blendingScene: Scene = {
  id: 'blending',
  title: 'Blending functions',
  summary: 'Q(t) = B(t)·G as a weighted sum: the weights at t, and the point built tip to tail.',
  mount(host, context) {
    const disposer = new Disposer();
    // Not the lab's initialCurveState: this scene opens on its own curve, off the origin.
    const parsed = parseCurveParams(context.params);
    context.notify(parsed.messages);
    const { basis: givenBasis = 'bezier', geometry, t } = parsed.value;
    const base = defaultState();
    const given: CurveFigureState = geometry
      ? { ...base, basis: givenBasis, geometry, t: t ?? base.t }
      : { ...base, t: t ?? base.t };
    const linked = linkStores(
      FAMILIES.map((id) => ({ ...withBasis(given, id), showHull: id === 'bezier' })),
      // A URL in some other basis (Catmull-Rom, B-spline) is recorded back as Bezier.
      given.basis === 'hermite' ? 'hermite' : 'bezier',
    );
    disposer.add(() => linked.destroy());
    const hermite = linked.stores[0]!;
    const bezier = linked.stores[1]!;
    // Undo tracks both figures' G as they were (converting back and forth would add noise).
    const history = createUndoHistory({
      read: () => ({
        geometries: linked.stores.map((s) => s.get().geometry),
        edited: linked.lastEdited(),
      }),
      write: (v) => linked.restore(v.geometries, v.edited),
    });
    disposer.add(() => history.destroy());
    for (const store of linked.stores) disposer.add(store.subscribe(() => history.settle()));

    const frame = createSceneFrame({
      title: this.title,
      history,
      practice: [{ kind: 'hermite-weights', label: 'the weights at t' }],
      intro: [
        'Each blending function weighs one row of the geometry vector: $Q(t) = B(t)\\,G = B_1 G_1 + B_2 G_2 + B_3 G_3 + B_4 G_4$. The arrows add the weighted rows tip to tail, from the origin $O$ to the point on the curve — for one curve, in Hermite terms on the left and Bezier terms on the right. Move $t$ or drag a point: both sums reach the same $Q(t)$, with different weights.',
        'The Bernstein weights are never negative and sum to 1 — a convex combination, hence the convex hull property. The Hermite weights of $P_1$ and $P_4$ sum to 1, but the tangents are weighted freely: $R_4$’s weight $t^3 - t^2$ is negative all along the segment.',
      ],
      onReset: () => {
        linked.setAll({ ...defaultState() });
        requestAnimationFrame(() => views.forEach((v) => v.fit()));
      },
    });
    const tControl = createTControl(hermite);
    addControl(frame, tControl.element);

    const views = [hermite, bezier].map((store, i) =>
      createFigureView(store, {
        label: `${basis(FAMILIES[i]!).name} figure: drag the handles, or focus one and use the arrow keys`,
        overlay: drawTipToTail,
        fitPoints: tipToTailPoints,
      }),
    );
    const sums = [hermite, bezier].map((store) => createSumPanel(store));
    const plots = [hermite, bezier].map((store) => createBlendingPlot(store));

    const columns = FAMILIES.map((id, i) => {
      const b = basis(id);
      const title = appendTexText(
        h('h2', { class: 'family-title' }),
        `${b.name === 'Bezier' ? 'Bezier (Bernstein)' : b.name}: $\\mathbf{Q}(t) = \\mathbf{B}_${b.symbol}(t)\\,\\mathbf{G}_${b.symbol}$`,
      );
      return h(
        'section',
        { class: 'family', 'data-figure': id, 'aria-label': `${b.name} figure` },
        title,
        views[i]!.element,
        plots[i]!.element,
        sums[i]!.element,
      );
    });
    frame.body.append(h('div', { class: 'blending-grid' }, ...columns));
    host.append(frame.element);

    const writeUrl = (): void => {
      const id = linked.lastEdited();
      const s = (id === 'hermite' ? hermite : bezier).get();
      context.setParams(curveParams(id, s.geometry, s.t));
    };
    writeUrl();
    disposer.add(hermite.subscribe(writeUrl));
    disposer.add(bezier.subscribe(writeUrl));

    return {
      history,
      destroy() {
        views.forEach((v) => v.destroy());
        sums.forEach((s) => s.destroy());
        plots.forEach((p) => p.destroy());
        tControl.destroy();
        disposer.dispose();
        host.replaceChildren();
      },
    };
  },
};
