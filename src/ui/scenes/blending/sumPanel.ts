/**
 * Q(t) = B(t)·G written out as the weighted sum with live numbers:
 * Q(0.3) = 0.784·P1 + 0.216·P4 + 0.147·R1 − 0.063·R4 = [x y], then the four
 * weighted rows as vectors (the arrows of the figure), then what the weights
 * of this family always do.
 */
import { GEOMETRY_COLORS } from '../../../render/palette';
import { sumEquation, weightedSumTex } from '../../../tex/sumTex';
import type { CurveFigureState } from '../../parts/curveState';
import { Disposer, h } from '../../kit/dom';
import { registerTexSource } from '../../kit/exportSources';
import { LiveTex } from '../../kit/katexView';
import type { Store } from '../../kit/store';

export interface SumPanel {
  readonly element: HTMLElement;
  destroy(): void;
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

  // Q(t) as this family's weighted sum: the Hermite and the Bezier sums are two lines of one Q.
  registerTexSource(element, () => [sumEquation(store.get(), GEOMETRY_COLORS)]);

  function update(s: CurveFigureState): void {
    const tex = weightedSumTex(s, GEOMETRY_COLORS);
    live.terms.set(tex.terms);
    live.q.set(tex.point);
    live.vectors.set(tex.vectors);
    live.property.set(tex.property);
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
