/**
 * Scene `bezier`: four control points, the polygon and its convex hull, the end
 * tangents they imply (R1 = 3(P2 − P1), R4 = 3(P4 − P3)), the conversion
 * G_h = M_hb · G_b live, M_b = M_h · M_hb derived, and de Casteljau at t.
 */
import './bezier.css';
import { basis, deCasteljau } from '../../../math';
import type { CurveFigureState } from '../../parts/curveState';
import { CURVE_HISTORY, defaultCurveState, withBasis } from '../../parts/curveState';
import { Disposer, h } from '../../kit/dom';
import { createGeometryTable } from '../../parts/geometryTable';
import { createMatrixPanel } from '../../parts/matrixPanel';
import type { Scene } from '../../kit/scene';
import { addControl, createSceneFrame } from '../../kit/sceneFrame';
import { createStore } from '../../kit/store';
import { createTControl } from '../../parts/tControl';
import { storeHistory } from '../../kit/undo';
import { curveParams } from '../../kit/urlState';
import { createBasisDerivation } from './basisDerivation';
import {
  drawDeCasteljau,
  drawTangentArrows,
  drawTangentLabels,
  tangentArrows,
} from './bezierMarks';
import { createCasteljauPanel } from './casteljauPanel';
import { createConversionPanel } from './conversionPanel';
import { createFigureView } from '../../parts/figureView';
import { foldPanel, roomForEverything } from '../../parts/foldPanel';
import { DEFAULT_OPTIONS, parseBezierOptions } from './options';
import { initialCurveState } from '../../parts/curveScene';

function defaultState(): CurveFigureState {
  return { ...defaultCurveState('bezier'), showHull: true, showVelocity: false };
}

export const bezierScene: Scene = {
  id: 'bezier',
  title: 'Bezier curves',
  summary: 'P1…P4, the control polygon and hull; G_h = M_hb·G_b and de Casteljau’s construction.',
  mount(host, context) {
    const disposer = new Disposer();
    const parsed = initialCurveState(context.params, 'bezier');
    const extra = parseBezierOptions(context.params);
    const messages = [...parsed.messages, ...extra.messages];
    if (parsed.state.basis !== 'bezier' && context.params.get('g') !== null) {
      messages.push(
        `The geometry was given in ${basis(parsed.state.basis).name} terms; it is shown as the same curve’s Bezier points.`,
      );
    }
    context.notify(messages);
    const store = createStore<CurveFigureState>({
      ...withBasis(parsed.state, 'bezier'),
      showHull: extra.hull,
      showVelocity: extra.velocity,
    });
    disposer.add(() => store.destroy());
    const history = storeHistory(store, CURVE_HISTORY);
    disposer.add(() => history.destroy());
    let options = extra.options;

    const frame = createSceneFrame({
      title: this.title,
      history,
      practice: [
        { kind: 'bezier-hermite', label: 'Bezier and Hermite' },
        { kind: 'de-casteljau', label: 'de Casteljau' },
      ],
      intro: [
        'Four control points set a Bezier curve: it starts at $P_1$, ends at $P_4$, and the inner points $P_2$, $P_3$ set the end tangents indirectly, $R_1 = 3(P_2 - P_1)$ and $R_4 = 3(P_4 - P_3)$. Drag a point and watch the arrows and the numbers.',
      ],
      notes: [
        {
          text: 'The slide writes $R_2 = 3(P_4 - P_3)$. The tangent at the end of the segment is $R_4$ — the Hermite geometry vector is $[P_1\\;P_4\\;R_1\\;R_4]$ — so $R_4 = 3(P_4 - P_3)$.',
        },
        {
          text: 'The slide defines $G_h = M_{bh}\\,G_b$, then uses the same matrix as $M_{hb}$ in $M_b = M_h\\,M_{hb}$. It is one matrix, mapping Bezier geometry to Hermite geometry; this app calls it $M_{hb}$.',
        },
      ],
      onReset: () => {
        options = DEFAULT_OPTIONS;
        store.set(defaultState());
        syncOptions();
        requestAnimationFrame(() => view.fit());
      },
    });

    const tControl = createTControl(store);
    const hull = h('input', { type: 'checkbox', id: 'bezier-hull' });
    const casteljau = h('input', { type: 'checkbox', id: 'bezier-casteljau' });
    const velocity = h('input', { type: 'checkbox', id: 'bezier-velocity' });
    const tangents = h(
      'select',
      { id: 'bezier-tangents', class: 'select' },
      h('option', { value: 'third', text: 'at ⅓ (the polygon legs)' }),
      h('option', { value: 'full', text: 'at full length' }),
    );
    addControl(
      frame,
      tControl.element,
      h('label', { class: 'check' }, hull, ' Convex hull'),
      h('label', { class: 'check' }, casteljau, ' de Casteljau'),
      h('label', { class: 'check' }, velocity, ' Velocity'),
      h(
        'div',
        { class: 'control' },
        h('label', { for: 'bezier-tangents', class: 'control-label', text: 'Tangents' }),
        tangents,
      ),
    );

    const view = createFigureView(store, {
      label: 'Bezier curve: drag P1 to P4, or focus one and use the arrow keys',
      underlay(pen, cam, th, s) {
        drawTangentArrows(pen, cam, th, s.geometry, options.tangents);
        if (options.casteljau) drawDeCasteljau(pen, cam, th, deCasteljau(s.geometry, s.t));
      },
      overlay(pen, cam, th, s) {
        drawTangentLabels(pen, cam, th, s.geometry, options.tangents);
      },
      fitPoints(s) {
        return tangentArrows(s.geometry, options.tangents).flatMap((a) => [a.from, a.to]);
      },
      legend(s) {
        const parts = [
          `Discs: the control points P1…P4 and the dashed control polygon${s.showHull ? '; shaded: their convex hull' : ''}.`,
          options.tangents === 'third'
            ? 'Arrows: R1 and R4 at a third of their length — exactly the legs P1→P2 and P3→P4.'
            : 'Arrows: R1 and R4 at full length; P2 and P3 sit on the ticks at the thirds.',
          options.casteljau ? 'Squares, then triangles: de Casteljau’s levels at t.' : '',
          s.showVelocity ? 'Dashed purple: the velocity Q′(t), at a third of its length.' : '',
        ];
        return parts.filter(Boolean).join(' ');
      },
    });
    const conversion = createConversionPanel(store);
    const steps = createCasteljauPanel(store);
    const matrices = createMatrixPanel(store);
    const table = createGeometryTable(store);
    const derivation = createBasisDerivation();
    // What the scene is about starts open everywhere: G_h = M_hb G_b, M_b derived, and the
    // live product. De Casteljau's numbers (drawn on the canvas too) fold on a short screen.
    const roomy = roomForEverything();

    frame.body.append(
      h(
        'div',
        { class: 'bezier-grid' },
        h('div', { class: 'bezier-curve' }, view.element),
        h('div', { class: 'bezier-conversion' }, conversion.element),
        h(
          'div',
          { class: 'bezier-derivation' },
          foldPanel(derivation, {
            title:
              'The Bezier basis matrix, derived: $\\mathbf{M}_b = \\mathbf{M}_h\\,\\mathbf{M}_{hb}$',
            open: true,
          }),
        ),
        h(
          'div',
          { class: 'bezier-matrices' },
          foldPanel(matrices.element, {
            title:
              'The matrices, live: $\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{M}_b\\,\\mathbf{G}_b$',
            open: true,
          }),
        ),
        h(
          'div',
          { class: 'bezier-casteljau' },
          foldPanel(steps.element, { open: roomy, className: 'casteljau-fold' }),
        ),
        h('div', { class: 'bezier-table' }, table.element),
      ),
    );
    host.append(frame.element);

    function writeUrl(s: CurveFigureState): void {
      const params: Record<string, string> = curveParams('bezier', s.geometry, s.t);
      if (!s.showHull) params.hull = '0';
      if (s.showVelocity) params.velocity = '1';
      if (!options.casteljau) params.casteljau = '0';
      if (options.tangents !== DEFAULT_OPTIONS.tangents) params.tangents = options.tangents;
      context.setParams(params);
    }
    function syncOptions(): void {
      casteljau.checked = options.casteljau;
      tangents.value = options.tangents;
      view.render();
      writeUrl(store.get());
    }
    const sync = (s: CurveFigureState): void => {
      hull.checked = s.showHull;
      velocity.checked = s.showVelocity;
      writeUrl(s);
    };
    sync(store.get());
    syncOptions();
    disposer.add(store.subscribe(sync));

    disposer.listen(hull, 'change', () => store.set((s) => ({ ...s, showHull: hull.checked })));
    disposer.listen(velocity, 'change', () =>
      store.set((s) => ({ ...s, showVelocity: velocity.checked })),
    );
    disposer.listen(casteljau, 'change', () => {
      options = { ...options, casteljau: casteljau.checked };
      syncOptions();
    });
    disposer.listen(tangents, 'change', () => {
      const value = tangents.value;
      if (value !== 'full' && value !== 'third') return;
      options = { ...options, tangents: value };
      syncOptions();
      // Full-length tangents reach three times as far: frame them.
      view.fit();
    });

    return {
      history,
      destroy() {
        view.destroy();
        conversion.destroy();
        steps.destroy();
        matrices.destroy();
        table.destroy();
        tControl.destroy();
        disposer.dispose();
        host.replaceChildren();
      },
    };
  },
};
