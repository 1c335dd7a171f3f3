/**
 * The matrix panel: Q(t) = T · M · G with every factor live, then C = M·G and
 * Q(t) = T·C. Each factor sits in its own `[data-matrix]` element (PRODUCT.md).
 * Rows of G and columns of M wear their geometry row's colour.
 */
import { basis, evaluate, formatDecimal, geometryMatrix } from '../../math';
import { GEOMETRY_COLORS } from '../../render/palette';
import { decimalCells, exactCells, powersCells } from '../../tex/curveTex';
import type { TexEquation } from '../../tex/latex';
import { bold } from '../../tex/latex';
import { bmatrix, colorTex } from '../../tex/matrixTex';
import type { CurveFigureState } from './curveState';
import { derive } from './curveState';
import { Disposer, h } from '../kit/dom';
import { registerTexSource } from '../kit/exportSources';
import { LiveMatrix, LiveTex, renderTex } from '../kit/katexView';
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

function texSpan(tex: string, cls = 'op'): HTMLElement {
  const el = h('span', { class: cls });
  renderTex(el, tex);
  return el;
}

/**
 * The panel's matrices for the TeX export, from the state: T(t), M, G, C = M·G and
 * Q(t) = T·C, in the print colours (a page is white, whatever the screen's scheme).
 */
export function panelEquations(s: CurveFigureState): TexEquation[] {
  const b = basis(s.basis);
  const { c } = derive(s);
  const t = formatDecimal(s.t);
  const [m, g] = [bold('M', b.symbol), bold('G', b.symbol)];
  const colors = GEOMETRY_COLORS;
  return [
    { symbol: `${bold('T')}(${t})`, tex: bmatrix(powersCells(s.t)) },
    { symbol: m, tex: bmatrix(exactCells(b.exact), { columnColors: colors }) },
    {
      symbol: g,
      tex: bmatrix(decimalCells(geometryMatrix(s.geometry)), { rowColors: colors }),
    },
    { symbol: bold('C'), relation: `${m}${g}`, tex: bmatrix(decimalCells(c)) },
    {
      symbol: `${bold('Q')}(${t})`,
      relation: `${bold('T')}(${t})\\,${bold('C')}`,
      tex: bmatrix(decimalCells([evaluate(c, s.t)])),
    },
  ];
}

export function createMatrixPanel(
  store: Store<CurveFigureState>,
  figureTheme: FigureTheme,
): MatrixPanel {
  const disposer = new Disposer();
  const theme = (): ReturnType<FigureTheme['current']> => figureTheme.current();
  const captions = {
    T: h('span', { class: 'caption' }),
    M: h('span', { class: 'caption' }),
    G: h('span', { class: 'caption' }),
    C: h('span', { class: 'caption' }),
    Q: h('span', { class: 'caption' }),
  };
  // M is exact and changes only with the basis; the others are decimals updated in place.
  const f = {
    T: factor('T', captions.T, decimals),
    M: factor('M', captions.M, (el) => new LiveTex(el)),
    G: factor('G', captions.G, decimals),
    C: factor('C', captions.C, decimals),
    Q: factor('Q', captions.Q, decimals),
  };
  const rowLabels = h('span', { class: 'row-labels', 'aria-hidden': 'true' });
  f.G.box.insertBefore(rowLabels, captions.G);
  const lhsQ = h('span', { class: 'op' });
  const lhsC = h('span', { class: 'op' });
  const lhsQ2 = h('span', { class: 'op' });
  const row = h(
    'div',
    { class: 'matrix-row' },
    h('span', { class: 'matrix-group' }, lhsQ, f.T.box, f.M.box, f.G.box),
    h('span', { class: 'matrix-group' }, lhsC, f.C.box),
    h('span', { class: 'matrix-group' }, lhsQ2, f.Q.box),
  );
  const element = h(
    'section',
    { class: 'part matrix-panel', 'aria-label': 'Matrices of Q(t) = T · M · G' },
    h('h3', { class: 'visually-hidden', text: 'The matrices, live' }),
    row,
  );
  registerTexSource(element, () => panelEquations(store.get()));

  let shownBasis = '';
  function relabel(s: CurveFigureState): void {
    const b = basis(s.basis);
    const sub = b.symbol;
    renderTex(lhsQ, `\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{M}_{${sub}}\\,\\mathbf{G}_{${sub}} =`);
    renderTex(lhsC, `\\mathbf{C} = \\mathbf{M}_{${sub}}\\mathbf{G}_{${sub}} =`);
    renderTex(lhsQ2, `\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{C} =`);
    renderTex(captions.T, `\\mathbf{T}(t)`);
    renderTex(captions.M, `\\mathbf{M}_{${sub}}`);
    renderTex(captions.G, `\\mathbf{G}_{${sub}}`);
    renderTex(captions.C, `\\text{rows } a, b, c, d`);
    renderTex(captions.Q, `[\\,x \\;\\; y\\,]`);
    const labels = b.labels.map((l, i) =>
      colorTex(`\\mathbf{${l[0]}}_{${l.slice(1)}}`, theme().geometry[i]),
    );
    renderTex(rowLabels, `\\begin{matrix}${labels.join('\\\\')}\\end{matrix}`);
  }

  function update(s: CurveFigureState): void {
    const b = basis(s.basis);
    if (b.id !== shownBasis) {
      shownBasis = b.id;
      relabel(s);
    }
    const { c } = derive(s);
    f.T.live.set(powersCells(s.t));
    const colors = theme().geometry;
    f.M.live.set(bmatrix(exactCells(b.exact), { columnColors: colors }));
    f.G.live.set(decimalCells(geometryMatrix(s.geometry)), { rowColors: colors });
    f.C.live.set(decimalCells(c));
    f.Q.live.set(decimalCells([evaluate(c, s.t)]));
  }

  update(store.get());
  disposer.add(store.subscribe((s) => update(s)));
  disposer.add(
    figureTheme.onChange(() => {
      shownBasis = '';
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

export { texSpan };
