/**
 * A and M = A^-1, exactly: the constraint matrix from the slots, its inverse in fractions
 * (or, when there is none, plain words naming the dependent rows), the check A·M = I, and
 * a word on what the basis is — M_h with the slide's note, the slide's wrong inverse, or
 * an interpolating basis.
 */
import type { RationalMatrix } from '../../../math';
import { hermiteBasis, identityExact, multiplyExact } from '../../../math';
import { GEOMETRY_COLORS } from '../../../render/palette';
import { constraintEquations, dependencyTex } from '../../../tex/constraintTex';
import type { TexEquation } from '../../../tex/latex';
import { clearChildren, Disposer, h, setChildren } from '../../kit/dom';
import { registerTexSource } from '../../kit/exportSources';
import { LiveTex, renderTex } from '../../kit/katexView';
import { op } from '../../parts/matrixFactor';
import type { Store } from '../../kit/store';
import { appendTexText, texParagraph } from '../../kit/texText';
import type { Slots } from './constraintSet';
import {
  combinationText,
  corrected,
  explainSingular,
  hasSlideRow,
  invertSlots,
  isHermite,
  sameMatrix,
  slotDerivative,
  slotT,
} from './constraintSet';
import type { ConstraintsState } from './state';
import { derive, withSlots } from './state';

export interface InversionView {
  readonly element: HTMLElement;
  destroy(): void;
}

/** A, and M = A⁻¹ when there is one, from the state: what the two boxes show. */
function equations(s: ConstraintsState): TexEquation[] {
  const d = derive(s);
  const inverse = d.result.kind === 'inverse' ? d.result.inverse : undefined;
  return constraintEquations(d.a, inverse, GEOMETRY_COLORS);
}

/** `lhs = [matrix]` with a caption under the matrix: the box for A or for M. */
function equationBox(name: string, lhs: string, caption: string, cls: string) {
  const box = h('span', { class: 'matrix', 'data-matrix': name });
  const element = h(
    'div',
    { class: cls },
    op(lhs),
    h('span', { class: 'factor' }, box, h('span', { class: 'caption', text: caption })),
  );
  return { element, live: new LiveTex(box) };
}

function note(title: string, text: string, cls = 'slide-note'): HTMLElement {
  return h(
    'aside',
    { class: cls, 'aria-label': title },
    h('strong', { class: 'slide-note-title', text: title }),
    appendTexText(h('span'), ` ${text}`),
  );
}

/** What the slide's row asks instead, and a button that puts the correct row in its place. */
function slideRowVerdict(slots: Slots, useCorrectRow: () => void): HTMLElement[] {
  const fix = invertSlots(corrected(slots));
  const fixButton = h('button', {
    type: 'button',
    class: 'chip',
    text: "Use the correct row T'(0) = [0 0 1 0]",
  });
  fixButton.addEventListener('click', useCorrectRow);
  const right =
    isHermite(corrected(slots)) && fix.kind === 'inverse'
      ? ' The correct row gives $\\mathbf{M}_h$ back.'
      : '';
  return [
    note(
      'Not the Hermite matrix.',
      `The slide's row $[0\\;0\\;1\\;1]$ is $\\mathbf{T}'(0) + \\mathbf{T}(0)$: it asks $Q'(0) + Q(0) = \\mathbf{G}_3$, not $Q'(0) = \\mathbf{G}_3$. So this inverse is not the Hermite basis matrix, and on the curve the arrow for G3 is not the tangent.${right}`,
      'slide-note cs-warning',
    ),
    fixButton,
  ];
}

/** A word on what the basis M = A⁻¹ is: M_h with the slide's note, the slide's wrong inverse, … */
function verdictOf(
  slots: Slots,
  inverse: RationalMatrix,
  useCorrectRow: () => void,
): HTMLElement[] {
  if (isHermite(slots) && sameMatrix(inverse, hermiteBasis())) {
    return [
      texParagraph(
        'This is $\\mathbf{M}_h$, the Hermite basis matrix — derived here, not typed in.',
        'cs-badge',
      ),
      note(
        'Note on the slide',
        "The slide writes $Q'(0) = [0\\;0\\;1\\;1]\\,\\mathbf{M}_h\\mathbf{G}_h$, but $\\mathbf{T}'(t) = [3t^2\\;2t\\;1\\;0]$ gives $\\mathbf{T}'(0) = [0\\;0\\;1\\;0]$, the row used here. Its collected $4{\\times}4$ matrix has the same slip, and with that row the inverse is not $\\mathbf{M}_h$: try “The slide's row for Q'(0)”.",
      ),
    ];
  }
  if (hasSlideRow(slots)) return slideRowVerdict(slots, useCorrectRow);
  if (slots.every((x) => slotDerivative(x) === 0)) {
    const ts = slots.map((x) => slotT(x).toString()).join(', ');
    return [
      h('p', {
        class: 'cs-badge',
        text: `Four values: an interpolating basis. The curve passes through G1…G4 at t = ${ts}, and at each of those t its own blending function is 1, the others 0.`,
      }),
    ];
  }
  return [
    h('p', {
      class: 'cs-badge',
      text: 'A basis of your own: the curve and its blending functions below are drawn with it.',
    }),
  ];
}

/** Why A has no inverse: each dependent row in words and as a relation, then what to change. */
function singularExplanation(s: ConstraintsState): HTMLElement[] {
  const d = derive(s);
  if (d.result.kind !== 'singular') return [];
  const e = explainSingular(s.slots, d.result);
  return [
    h('h3', { class: 'cs-singular-title', text: 'A is singular: there is no M' }),
    ...d.result.dependent.map((dep, i) => {
      const p = h('p', { class: 'cs-dependency', text: e.dependencies[i] ?? '' });
      const rel = h('p', { class: 'cs-relation' });
      renderTex(rel, dependencyTex(dep, d.a));
      rel.setAttribute('aria-label', `row ${dep.row + 1} = ${combinationText(dep.combination)}`);
      return h('div', { class: 'cs-dependency-block' }, p, rel);
    }),
    h('p', { text: e.consequence }),
    ...e.hints.map((text) => h('p', { class: 'cs-hint', text })),
  ];
}

export function createInversionView(store: Store<ConstraintsState>): InversionView {
  const disposer = new Disposer();
  const a = equationBox('A', '\\mathbf{A} =', 'row i: constraint i', 'cs-eq');
  const m = equationBox(
    'M',
    '\\mathbf{M} = \\mathbf{A}^{-1} =',
    'column j: the weight of Gj',
    'cs-eq cs-m',
  );
  const check = h('p', { class: 'cs-check' });
  const verdict = h('div', { class: 'cs-verdict' });
  const singular = h('div', { class: 'cs-singular', role: 'status' });
  const element = h(
    'section',
    { class: 'part cs-matrices', 'aria-labelledby': 'cs-matrices-title' },
    h('h2', {
      class: 'part-title',
      id: 'cs-matrices-title',
      text: 'Stack the rows: A·M·G = G, so M = A⁻¹',
    }),
    a.element,
    m.element,
    check,
    verdict,
    singular,
  );
  const useCorrectRow = (): void => store.set((s) => withSlots(s, corrected(s.slots)));
  registerTexSource(element, () => equations(store.get()));

  function update(s: ConstraintsState, prev?: ConstraintsState): void {
    if (prev && s.slots === prev.slots) return;
    const d = derive(s);
    const [aTex, mTex] = equations(s);
    a.live.set(aTex!.tex);
    if (d.result.kind === 'inverse') {
      if (!m.element.isConnected) a.element.after(m.element);
      m.live.set(mTex!.tex);
      const ok = sameMatrix(multiplyExact(d.a, d.result.inverse), identityExact(4));
      check.hidden = false;
      check.textContent = ok
        ? 'Check: A·M = I, exactly (every fraction multiplied out).'
        : 'Check failed: A·M ≠ I.';
      setChildren(verdict, ...verdictOf(s.slots, d.result.inverse, useCorrectRow));
    } else {
      m.element.remove();
      m.live.invalidate();
      check.hidden = true;
      clearChildren(verdict);
    }
    setChildren(singular, ...singularExplanation(s));
  }
  update(store.get());
  disposer.add(store.subscribe((s, prev) => update(s, prev)));

  return {
    element,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
