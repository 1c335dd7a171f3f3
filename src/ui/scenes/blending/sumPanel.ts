/**
 * Q(t) = B(t)·G written out as the weighted sum with live numbers:
 * Q(0.3) = 0.784·P1 + 0.216·P4 + 0.147·R1 − 0.063·R4 = [x y], then the four
 * weighted rows as vectors (the arrows of the figure), then what the weights
 * of this family always do.
 */
import { basis, formatDecimal } from '../../../math';
import type { Vec2 } from '../../../math';
import { GEOMETRY_COLORS } from '../../../render/palette';
import { bold } from '../../../tex/latex';
import { bmatrix, colorTex } from '../../../tex/matrixTex';
import type { CurveFigureState } from '../../parts/curveState';
import { Disposer, h } from '../../kit/dom';
import { registerTexSource } from '../../kit/exportSources';
import { LiveTex } from '../../kit/katexView';
import type { Store } from '../../kit/store';
import { sumOf } from './tipToTail';

export interface SumPanel {
  readonly element: HTMLElement;
  destroy(): void;
}

const symbol = (label: string): string => `\\mathbf{${label[0]}}_{${label.slice(1)}}`;
const vec = (p: Vec2): string => `(${formatDecimal(p[0])},\\,${formatDecimal(p[1])})`;

/** The weighted sum's TeX: signs pulled out of the weights, each term in its row's colour. */
export function weightedSumTex(s: CurveFigureState): {
  sum: string;
  terms: string;
  vectors: string;
} {
  const b = basis(s.basis);
  const { weights, terms } = sumOf(s);
  const parts = weights.map((w, j) => {
    const shown = formatDecimal(Math.abs(w));
    const body = colorTex(`${shown}\\,${symbol(b.labels[j as 0])}`, GEOMETRY_COLORS[j]);
    const negative = formatDecimal(w).startsWith('-');
    if (j === 0) return negative ? `-${body}` : body;
    return `${negative ? '-' : '+'} ${body}`;
  });
  const vectors = terms.map((v, j) => colorTex(vec(v), GEOMETRY_COLORS[j])).join(' + ');
  return {
    sum: parts.join(' '),
    terms: `\\mathbf{Q}(${formatDecimal(s.t)}) = ${parts.join(' ')} =`,
    vectors: `= ${vectors}`,
  };
}

function propertyTex(s: CurveFigureState): string {
  const { weights } = sumOf(s);
  const w = weights.map(formatDecimal);
  if (s.basis === 'hermite') {
    return (
      `B_1 + B_2 = ${w[0]} + ${w[1]} = ${formatDecimal(weights[0] + weights[1])}` +
      `\\text{ for the points;}\\quad B_4 = ${w[3]} \\le 0\\text{ for } \\mathbf{R}_4`
    );
  }
  const sum = weights[0] + weights[1] + weights[2] + weights[3];
  return (
    `B_1 + B_2 + B_3 + B_4 = ${formatDecimal(sum)}` +
    `\\text{ and every } B_i \\ge 0\\text{: a convex combination}`
  );
}

export function createSumPanel(store: Store<CurveFigureState>): SumPanel {
  const disposer = new Disposer();
  const terms = h('span', { class: 'sum-terms' });
  const q = h('span', { class: 'matrix', 'data-matrix': 'Q' });
  const vectors = h('p', { class: 'sum-vectors' });
  const property = h('p', { class: 'sum-property' });
  const live = {
    terms: new LiveTex(terms),
    q: new LiveTex(q),
    vectors: new LiveTex(vectors),
    property: new LiveTex(property),
  };
  // A caption for the figure above it: the arrows, term by term, in their colours.
  const element = h(
    'figcaption',
    { class: 'sum-panel' },
    h('p', { class: 'sum-line' }, terms, ' ', q),
    vectors,
    property,
  );

  const qTex = (s: CurveFigureState): string => {
    const end = sumOf(s).partial[4];
    return bmatrix([[formatDecimal(end[0]), formatDecimal(end[1])]]);
  };
  // Q(t) as this family's weighted sum: the Hermite and the Bezier sums are two lines of one Q.
  registerTexSource(element, () => {
    const s = store.get();
    const symbol = `${bold('Q')}(${formatDecimal(s.t)})`;
    return [{ symbol, relation: weightedSumTex(s).sum, tex: qTex(s) }];
  });

  function update(s: CurveFigureState): void {
    const tex = weightedSumTex(s);
    live.terms.set(tex.terms);
    live.q.set(qTex(s));
    live.vectors.set(tex.vectors);
    live.property.set(propertyTex(s));
  }
  update(store.get());
  disposer.add(
    store.subscribe((s, prev) =>
      s.geometry !== prev.geometry || s.t !== prev.t ? update(s) : undefined,
    ),
  );

  return {
    element,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
