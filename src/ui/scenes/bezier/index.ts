/**
 * Scene `bezier`: four control points, the polygon and its convex hull, the end
 * tangents they imply (R1 = 3(P2 − P1), R4 = 3(P4 − P3)), the conversion
 * G_h = M_hb · G_b live, M_b = M_h · M_hb derived, and de Casteljau at t.
 */
import './bezier.css';
import { deCasteljau } from '../../../math';
import type { CurveFigureState } from '../../parts/curveState';
import { curveHistory } from '../../parts/curveState';
import { appendChildren, h } from '../../kit/dom';
import type { FigureTheme } from '../../kit/figureTheme';
import { createGeometryTable } from '../../parts/geometryTable';
import { createMatrixPanel } from '../../parts/matrixPanel';
import type { SceneKit } from '../../kit/scene';
import { defineScene } from '../../kit/scene';
import type { Store } from '../../kit/store';
import { createTControl } from '../../parts/tControl';
import { createBasisDerivation } from './basisDerivation';
import {
  drawDeCasteljau,
  drawTangentArrows,
  drawTangentLabels,
  tangentArrows,
} from './bezierMarks';
import { createCasteljauPanel } from './casteljauPanel';
import { createConversionPanel } from './conversionPanel';
import type { FigureView } from '../../parts/figureView';
import { createFigureView } from '../../parts/figureView';
import { foldPanel, roomForEverything } from '../../parts/foldPanel';
import type { BezierState } from './options';
import { bezierParams, defaultBezierState, parseBezierParams } from './options';
import { onScreen } from '../../kit/texText';

export const scene = defineScene({
  intro: [
    [
      'Four control points set a Bezier curve: it starts at $P_1$, ends at $P_4$, and the inner points $P_2$, $P_3$ set the end tangents indirectly, $R_1 = 3(P_2 - P_1)$ and $R_4 = 3(P_4 - P_3)$.',
      onScreen(' Drag a point and watch the arrows and the numbers.'),
    ],
  ],
  notes: [
    {
      text: 'The slide writes $R_2 = 3(P_4 - P_3)$. The tangent at the end of the segment is $R_4$ — the Hermite geometry vector is $[P_1\\;P_4\\;R_1\\;R_4]$ — so $R_4 = 3(P_4 - P_3)$.',
    },
    {
      text: 'The slide defines $G_h = M_{bh}\\,G_b$, then uses the same matrix as $M_{hb}$ in $M_b = M_h\\,M_{hb}$. It is one matrix, mapping Bezier geometry to Hermite geometry; this app calls it $M_{hb}$.',
    },
  ],
  practice: [
    { kind: 'bezier-hermite', label: 'Bezier and Hermite' },
    { kind: 'de-casteljau', label: 'de Casteljau' },
  ],
  parse: parseBezierParams,
  defaults: defaultBezierState,
  params: bezierParams,
  history: curveHistory<BezierState>(),
  build(kit) {
    const { frame, theme, own } = kit;
    kit.controls(...bezierControls(kit));
    const store = curveStoreOf(kit.store);
    const view = own(createBezierView(kit.store, theme));
    const conversion = own(createConversionPanel(store));
    const steps = own(createCasteljauPanel(store));
    const matrices = own(createMatrixPanel(store, theme));
    const table = own(createGeometryTable(store));
    const derivation = createBasisDerivation();
    // What the scene is about starts open everywhere: G_h = M_hb G_b, M_b derived, and the
    // live product. De Casteljau's numbers (drawn on the canvas too) fold on a short screen.
    const roomy = roomForEverything(theme);

    appendChildren(
      frame.body,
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
    // Full-length tangents reach three times as far: frame them.
    kit.disposer.add(
      kit.store.subscribe((s, prev) => {
        if (s.tangents !== prev.tangents) view.fit();
      }),
    );
    return { fit: () => view.fit() };
  },
});

/** The curve of the state as the shared parts see it: what they set is merged back, options kept. */
function curveStoreOf(store: Store<BezierState>): Store<CurveFigureState> {
  return {
    get: store.get,
    set: (next) =>
      store.set((s) => {
        const curve = typeof next === 'function' ? next(s) : next;
        return curve === s ? s : { ...s, ...curve };
      }),
    subscribe: (listener) => store.subscribe(listener),
    flush: store.flush,
    destroy: store.destroy,
  };
}

/** t, the hull, de Casteljau, the velocity and the tangents' length, each bound to the state. */
function bezierControls({ store, disposer, own }: SceneKit<BezierState>): HTMLElement[] {
  const tControl = own(createTControl(store));
  const check = (id: string, text: string, key: 'showHull' | 'casteljau' | 'showVelocity') => {
    const input = h('input', { type: 'checkbox', id });
    disposer.listen(input, 'change', () => store.set((s) => ({ ...s, [key]: input.checked })));
    return { input, key, label: h('label', { class: 'check' }, input, ` ${text}`) };
  };
  const checks = [
    check('bezier-hull', 'Convex hull', 'showHull'),
    check('bezier-casteljau', 'de Casteljau', 'casteljau'),
    check('bezier-velocity', 'Velocity', 'showVelocity'),
  ];
  const tangents = h(
    'select',
    { id: 'bezier-tangents', class: 'select' },
    h('option', { value: 'third', text: 'at ⅓ (the polygon legs)' }),
    h('option', { value: 'full', text: 'at full length' }),
  );
  disposer.listen(tangents, 'change', () => {
    const value = tangents.value;
    if (value === 'full' || value === 'third') store.set((s) => ({ ...s, tangents: value }));
  });
  const sync = (s: BezierState): void => {
    for (const c of checks) c.input.checked = s[c.key];
    tangents.value = s.tangents;
  };
  sync(store.get());
  disposer.add(store.subscribe(sync));
  return [
    tControl.element,
    ...checks.map((c) => c.label),
    h(
      'div',
      { class: 'control' },
      h('label', { for: 'bezier-tangents', class: 'control-label', text: 'Tangents' }),
      tangents,
    ),
  ];
}

/** The curve with the tangents R1, R4 it implies and, at t, de Casteljau's levels. */
function createBezierView(store: Store<BezierState>, theme: FigureTheme): FigureView {
  const bezier = (): BezierState => store.get();
  return createFigureView(curveStoreOf(store), {
    label: 'Bezier curve: drag P1 to P4, or focus one and use the arrow keys',
    theme,
    underlay(pen, cam, th, s) {
      const { tangents, casteljau } = bezier();
      drawTangentArrows(pen, cam, th, s.geometry, tangents);
      if (casteljau) drawDeCasteljau(pen, cam, th, deCasteljau(s.geometry, s.t));
    },
    overlay(pen, cam, th, s) {
      drawTangentLabels(pen, cam, th, s.geometry, bezier().tangents);
    },
    fitPoints(s) {
      return tangentArrows(s.geometry, bezier().tangents).flatMap((a) => [a.from, a.to]);
    },
    legend(s) {
      const { tangents, casteljau } = bezier();
      const parts = [
        `Discs: the control points P1…P4 and the dashed control polygon${s.showHull ? '; shaded: their convex hull' : ''}.`,
        tangents === 'third'
          ? 'Arrows: R1 and R4 at a third of their length — exactly the legs P1→P2 and P3→P4.'
          : 'Arrows: R1 and R4 at full length; P2 and P3 sit on the ticks at the thirds.',
        casteljau ? 'Squares, then triangles: de Casteljau’s levels at t.' : '',
        s.showVelocity ? 'Dashed purple: the velocity Q′(t), at a third of its length.' : '',
      ];
      return parts.filter(Boolean).join(' ');
    },
  });
}
