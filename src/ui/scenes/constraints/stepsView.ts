/**
 * Gauss-Jordan on [A | I], one recorded step at a time: the row operation in words,
 * why it is taken, and the augmented matrix right after it, with the rows it changed
 * marked (by a tint and a ◀, so colour is not the only cue) and the pivot ringed.
 */
import type { InversionStep, RationalMatrix } from '../../../math';
import { identityExact } from '../../../math';
import { rationalTex } from '../../../tex/number';
import { appendChildren, Disposer, h, setChildren } from '../../kit/dom';
import { renderTex } from '../../kit/katexView';
import type { Store } from '../../kit/store';
import { changedRows, operationPurpose, operationText, pivotCell } from './gaussJordan';
import type { ConstraintsState } from './state';
import { derive } from './state';

export interface StepsView {
  readonly element: HTMLElement;
  destroy(): void;
}

/** Columns of the left half that hold no pivot once the reduction is over. */
function columnsWithoutPivot(m: RationalMatrix): number[] {
  const n = m.length;
  const pivots = new Set<number>();
  for (const row of m) {
    const j = row.slice(0, n).findIndex((x) => !x.isZero());
    if (j >= 0) pivots.add(j);
  }
  return Array.from({ length: n }, (_, j) => j).filter((j) => !pivots.has(j));
}

/**
 * A cell's formula. KaTeX's output is copied from the typeset cache (kit/texCache.ts) when the
 * same TeX was typeset before (a step shows mostly the numbers of the step before); a formula
 * that waits for KaTeX is filled in where it stands.
 */
function cellMath(tex: string): Node {
  const el = h('span');
  renderTex(el, tex);
  return el;
}

/** [A | I] after the state's step (0: before any), the step itself, and how many there are. */
function augmentedAt(s: ConstraintsState): {
  matrix: RationalMatrix;
  step?: InversionStep;
  total: number;
} {
  const d = derive(s);
  const steps = d.result.steps;
  const total = steps.length;
  const k = Math.min(Math.max(0, s.step), total);
  if (k === 0) {
    const id = identityExact(4);
    return { matrix: d.a.map((row, i) => [...row, ...(id[i] ?? [])]), total };
  }
  const step = steps[k - 1]!;
  return { matrix: step.augmented, step, total };
}

/** The augmented matrix's rows: the changed ones tinted and marked ◀, the pivot ringed. */
function augmentedRows(
  matrix: RationalMatrix,
  cellMath: (tex: string) => Node,
  changed: readonly number[],
  pivot?: readonly [number, number],
): HTMLElement[] {
  const n = matrix.length;
  const head = h(
    'tr',
    {},
    h('th', { scope: 'col', class: 'visually-hidden', text: 'Row' }),
    h('th', { scope: 'colgroup', colspan: n, text: 'A' }),
    h('th', { scope: 'colgroup', colspan: n, class: 'cs-right', text: 'I' }),
    h('td', { class: 'cs-mark' }),
  );
  const body = matrix.map((row, i) => {
    const isChanged = changed.includes(i);
    const tr = h(
      'tr',
      { class: isChanged ? 'changed' : undefined },
      h('th', { scope: 'row', text: `R${i + 1}` }),
    );
    row.forEach((x, j) => {
      const td = h('td', { class: j === n ? 'cs-right' : undefined });
      if (pivot && pivot[0] === i && pivot[1] === j) td.classList.add('pivot');
      appendChildren(
        td,
        cellMath(x.isInteger() ? rationalTex(x) : `\\displaystyle ${rationalTex(x)}`),
      );
      appendChildren(tr, td);
    });
    const mark = isChanged ? h('span', { text: '◀', 'aria-label': 'changed' }) : '';
    appendChildren(tr, h('td', { class: 'cs-mark' }, mark));
    return tr;
  });
  return [h('thead', {}, head), h('tbody', {}, ...body)];
}

/** What the step does and why; at the last one, whether A turned into I or where it stuck. */
function stepWords(s: ConstraintsState, k: number): (HTMLElement | string)[] {
  const { matrix, step, total } = augmentedAt(s);
  const words: (HTMLElement | string)[] = step
    ? [
        h('strong', { class: 'cs-op-text', text: operationText(step.operation) }),
        ` — ${operationPurpose(step.operation, step.augmented)}`,
      ]
    : [
        h('strong', { text: 'Start: ' }),
        'A beside the identity. Row operations turn the left half into I; the same operations turn the right half into A⁻¹.',
      ];
  if (k !== total) return words;
  if (derive(s).result.kind === 'inverse') {
    const done = ' Done: the left half is I, so the right half is A⁻¹ = M.';
    return [...words, h('span', { class: 'cs-op-done', text: done })];
  }
  const missing = columnsWithoutPivot(matrix).map((j) => j + 1);
  const stuck = ` Stuck: column ${missing.join(' and ')} has no pivot left, so the left half can never become I — A has no inverse.`;
  return [...words, h('span', { class: 'cs-op-done cs-op-stuck', text: stuck })];
}

export function createStepsView(store: Store<ConstraintsState>): StepsView {
  const disposer = new Disposer();
  const prev = h('button', { type: 'button', class: 'chip', text: '◀ Previous step' });
  const next = h('button', { type: 'button', class: 'chip', text: 'Next step ▶' });
  const counter = h('span', { class: 'cs-step-count', 'aria-live': 'polite' });
  const operation = h('p', { class: 'cs-op' });
  const table = h('table', { class: 'cs-aug' });
  const element = h(
    'section',
    { class: 'part cs-steps', 'aria-labelledby': 'cs-steps-title' },
    h(
      'div',
      { class: 'cs-steps-head' },
      h('h2', {
        class: 'part-title',
        id: 'cs-steps-title',
        text: 'Inverting A by Gauss–Jordan on [A | I]',
      }),
      h('div', { class: 'cs-step-nav' }, prev, counter, next),
    ),
    operation,
    h('div', { class: 'cs-aug-scroll' }, table),
  );

  function update(s: ConstraintsState): void {
    const { matrix, step, total } = augmentedAt(s);
    const k = step ? Math.min(s.step, total) : 0;
    counter.textContent = `Step ${k} of ${total}`;
    prev.disabled = k === 0;
    next.disabled = k >= total;
    setChildren(operation, ...stepWords(s, k));
    const rows = step
      ? augmentedRows(matrix, cellMath, changedRows(step.operation), pivotCell(step))
      : augmentedRows(matrix, cellMath, []);
    setChildren(table, ...rows);
  }

  const go = (delta: number): void =>
    store.set((s) => {
      const total = derive(s).result.steps.length;
      const step = Math.min(total, Math.max(0, s.step + delta));
      return step === s.step ? s : { ...s, step };
    });
  disposer.listen(prev, 'click', () => go(-1));
  disposer.listen(next, 'click', () => go(1));

  update(store.get());
  disposer.add(
    store.subscribe((s, p) => (s.slots !== p.slots || s.step !== p.step ? update(s) : undefined)),
  );

  return {
    element,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
