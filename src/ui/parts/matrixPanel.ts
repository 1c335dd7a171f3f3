/**
 * The matrix panel: Q(t) = T · M · G with every factor live, then C = M·G and
 * Q(t) = T·C. Each factor sits in its own `[data-matrix]` element (PRODUCT.md).
 * Rows of G and columns of M wear their geometry row's colour.
 */
import type { Basis } from '../../math';
import { basis, coefficients, evaluate } from '../../math';
import type { Matrix } from '../../math';
import { GEOMETRY_COLORS } from '../../render/palette';
import type { CurveAt, CurveAt3 } from '../../tex/curveTex';
import {
  COEFFICIENT_ROWS_TEX,
  POINT_ROW_3_TEX,
  POINT_ROW_TEX,
  curveEquations,
  geometryColumns,
  curvePanelTex,
  decimalCells,
  exactTex,
  powersCells,
} from '../../tex/curveTex';
import { labelColumnTex } from '../../tex/names';
import { Disposer, h } from '../kit/dom';
import { registerTexSource } from '../kit/exportSources';
import { LiveMatrix, LiveTex } from '../kit/katexView';
import type { FigureTheme } from '../kit/figureTheme';
import type { Store } from '../kit/store';

export type MatrixName = 'T' | 'M' | 'G' | 'C' | 'Q';

export interface MatrixPanel {
  readonly element: HTMLElement;
  destroy(): void;
}

/** A factor of the product: its matrix and a caption under it. */
function factor<L>(
  name: MatrixName,
  caption: HTMLElement,
  make: (el: HTMLElement) => L,
): { box: HTMLElement; live: L } {
  const el = h('span', { class: 'matrix', 'data-matrix': name });
  return { box: h('span', { class: 'factor' }, el, caption), live: make(el) };
}
const decimals = (el: HTMLElement): LiveMatrix => new LiveMatrix(el);
/** T(t) = [t³ t² t 1] for t in [0, 1]: three decimals of one digit at most, and 1 stays 1. */
const powersRow = (el: HTMLElement): LiveMatrix =>
  new LiveMatrix(el, ['0.000', '0.000', '0.000', '']);

/** The panel's elements: the five factors, their captions, G's row names, the left-hand sides. */
function panelView() {
  const captions = {
    T: h('span', { class: 'caption' }),
    M: h('span', { class: 'caption' }),
    G: h('span', { class: 'caption' }),
    C: h('span', { class: 'caption' }),
    Q: h('span', { class: 'caption' }),
  };
  // M is exact and changes only with the basis; the others are decimals updated in place.
  const f = {
    T: factor('T', captions.T, powersRow),
    M: factor('M', captions.M, (el) => new LiveTex(el)),
    G: factor('G', captions.G, decimals),
    C: factor('C', captions.C, decimals),
    Q: factor('Q', captions.Q, decimals),
  };
  const rowLabels = h('span', { class: 'row-labels', 'aria-hidden': 'true' });
  // (Already there when the prerendered page is adopted: moving it would lay it out again.)
  if (rowLabels.nextSibling !== captions.G) f.G.box.insertBefore(rowLabels, captions.G);
  const lhs = {
    q: h('span', { class: 'op' }),
    c: h('span', { class: 'op' }),
    qc: h('span', { class: 'op' }),
  };
  // Typeset again only when their TeX changes: a basis switch renames M, G and the products, not
  // T(t), C's rows or Q(t)'s columns.
  const labels = {
    q: new LiveTex(lhs.q),
    c: new LiveTex(lhs.c),
    qc: new LiveTex(lhs.qc),
    T: new LiveTex(captions.T),
    M: new LiveTex(captions.M),
    G: new LiveTex(captions.G),
    C: new LiveTex(captions.C),
    Q: new LiveTex(captions.Q),
    rows: new LiveTex(rowLabels),
  };
  const row = h(
    'div',
    { class: 'matrix-row' },
    h('span', { class: 'matrix-group' }, lhs.q, f.T.box, f.M.box, f.G.box),
    h('span', { class: 'matrix-group' }, lhs.c, f.C.box),
    h('span', { class: 'matrix-group' }, lhs.qc, f.Q.box),
  );
  const element = h(
    'section',
    { class: 'part matrix-panel', 'aria-label': 'Matrices of Q(t) = T · M · G' },
    h('h2', { class: 'visually-hidden', text: 'The matrices, live' }),
    row,
  );
  return { element, f, labels };
}

/**
 * The panel's TeX that depends on basis `b` (M, the products' names, G's rows), for the warm-up
 * before a basis switch (katexView's warmTypesets).
 */
export function basisPanelTex(b: Basis, colors: readonly string[]): string[] {
  const tex = curvePanelTex(b.symbol);
  return [
    tex.q,
    tex.c,
    tex.qc,
    tex.m,
    tex.g,
    labelColumnTex(b.labels, colors),
    exactTex(b.exact, colors),
  ];
}

/** Names the products and captions after basis `b`, G's rows in `colors`, Q's `columns`. */
function relabel(
  view: ReturnType<typeof panelView>,
  b: Basis,
  colors: readonly string[],
  columns: number,
): void {
  const tex = curvePanelTex(b.symbol);
  const { labels } = view;
  labels.q.set(tex.q);
  labels.c.set(tex.c);
  labels.qc.set(tex.qc);
  labels.T.set(`\\mathbf{T}(t)`);
  labels.M.set(tex.m);
  labels.G.set(tex.g);
  labels.C.set(COEFFICIENT_ROWS_TEX);
  labels.Q.set(columns === 3 ? POINT_ROW_3_TEX : POINT_ROW_TEX);
  labels.rows.set(labelColumnTex(b.labels, colors));
}

/**
 * The panel of a store's curve; `curveOf` reads it from the state (the state itself by
 * default), G 4×2 in the plane or 4×3 in space (the lab in 3D): C is then 4×3 and Q(t) 1×3.
 */
export function createMatrixPanel<S extends CurveAt>(
  store: Store<S>,
  figureTheme: FigureTheme,
): MatrixPanel;
export function createMatrixPanel<S>(
  store: Store<S>,
  figureTheme: FigureTheme,
  curveOf: (s: S) => CurveAt | CurveAt3,
): MatrixPanel;
export function createMatrixPanel<S>(
  store: Store<S>,
  figureTheme: FigureTheme,
  curveOf: (s: S) => CurveAt | CurveAt3 = (s) => s as unknown as CurveAt,
): MatrixPanel {
  const disposer = new Disposer();
  const view = panelView();
  const { element, f } = view;
  // The TeX export, from the state, in the print colours (a page is white, whatever the scheme).
  registerTexSource(element, () => curveEquations(curveOf(store.get()), GEOMETRY_COLORS));

  // C = M·G changes with the basis or G only, not with t (G is immutable: kept by identity).
  let made: { basis?: string; geometry?: object; c: Matrix } = { c: [] };
  const coefficientsOf = (s: CurveAt | CurveAt3): Matrix => {
    if (made.basis !== s.basis || made.geometry !== s.geometry)
      made = {
        basis: s.basis,
        geometry: s.geometry,
        c: coefficients(basis(s.basis).matrix, geometryColumns(s.geometry)),
      };
    return made.c;
  };
  let shown = '';
  function update(state: S): void {
    const s = curveOf(state);
    const b = basis(s.basis);
    const colors = figureTheme.current().geometry;
    const columns = s.geometry[0].length;
    if (`${b.id} ${columns}` !== shown) {
      shown = `${b.id} ${columns}`;
      relabel(view, b, colors, columns);
    }
    const c = coefficientsOf(s);
    f.T.live.set(powersCells(s.t));
    f.M.live.set(exactTex(b.exact, colors));
    f.G.live.set(decimalCells(geometryColumns(s.geometry)), { rowColors: colors });
    f.C.live.set(decimalCells(c));
    f.Q.live.set(decimalCells([evaluate(c, s.t)]));
  }

  update(store.get());
  disposer.add(store.subscribe((s) => update(s)));
  disposer.add(
    figureTheme.onChange(() => {
      shown = '';
      update(store.get());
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
