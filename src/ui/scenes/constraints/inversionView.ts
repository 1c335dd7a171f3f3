/**
 * A and M = A^-1, exactly: the constraint matrix from the slots, its inverse in fractions
 * (or, when there is none, plain words naming the dependent rows), the check A·M = I, and
 * a word on what the basis is — M_h with the slide's note, the slide's wrong inverse, or
 * an interpolating basis.
 */
import type { RationalMatrix, RowDependency } from '../../../math';
import { Rational, hermiteBasis, identityExact, multiplyExact } from '../../../math';
import { GEOMETRY_COLORS } from '../../../render/palette';
import { exactCells } from '../../../tex/curveTex';
import { bold } from '../../../tex/latex';
import { bmatrix } from '../../../tex/matrixTex';
import { rationalTex } from '../../../tex/number';
import { Disposer, h } from '../../kit/dom';
import { registerTexSource } from '../../kit/exportSources';
import { LiveTex, renderTex } from '../../kit/katexView';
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
  slotsMatrix,
} from './constraintSet';
import type { ConstraintsState } from './state';
import { derive, withSlots } from './state';

export interface InversionView {
  readonly element: HTMLElement;
  destroy(): void;
}

/** A row as [a  b  c  d], compact enough for a relation between three of them on one line. */
const rowTex = (row: readonly Rational[] | undefined): string =>
  `\\left[\\,${(row ?? []).map((x) => rationalTex(x)).join('\\;\\,')}\\,\\right]`;

function matrixTex(m: RationalMatrix, by: 'row' | 'column'): string {
  // Fractions in a matrix are set in text style: stretch the rows so they don't touch.
  const stretch = m.some((row) => row.some((x) => !x.isInteger()))
    ? '\\def\\arraystretch{1.6}'
    : '';
  return (
    stretch +
    bmatrix(
      exactCells(m),
      by === 'row' ? { rowColors: GEOMETRY_COLORS } : { columnColors: GEOMETRY_COLORS },
    )
  );
}

/** A relation between rows as TeX, each row written by `row`: [6 2 0 0] = −[0 2 0 0] + 2[3 2 0 0]. */
function relationTex({ row, combination }: RowDependency, name: (row: number) => string): string {
  const terms = combination.map(({ row: r, coefficient }, i) => {
    const negative = coefficient.sign() < 0;
    const magnitude = negative ? coefficient.neg() : coefficient;
    const factor = magnitude.equals(Rational.ONE) ? '' : `${rationalTex(magnitude)}\\,`;
    const sign = negative ? '-' : i === 0 ? '' : '+';
    return `${sign}${factor}${name(r)}`;
  });
  return `${name(row)} = ${terms.join(' ') || '0'}`;
}

export function createInversionView(store: Store<ConstraintsState>): InversionView {
  const disposer = new Disposer();
  const aBox = h('span', { class: 'matrix', 'data-matrix': 'A' });
  const mBox = h('span', { class: 'matrix', 'data-matrix': 'M' });
  const a = new LiveTex(aBox);
  const m = new LiveTex(mBox);
  const op = (tex: string): HTMLElement => {
    const el = h('span', { class: 'op' });
    renderTex(el, tex);
    return el;
  };
  const aEq = h(
    'div',
    { class: 'cs-eq' },
    op('\\mathbf{A} ='),
    h(
      'span',
      { class: 'factor' },
      aBox,
      h('span', { class: 'caption', text: 'row i: constraint i' }),
    ),
  );
  const mEq = h(
    'div',
    { class: 'cs-eq cs-m' },
    op('\\mathbf{M} = \\mathbf{A}^{-1} ='),
    h(
      'span',
      { class: 'factor' },
      mBox,
      h('span', { class: 'caption', text: 'column j: the weight of Gj' }),
    ),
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
    aEq,
    mEq,
    check,
    verdict,
    singular,
  );

  function note(title: string, text: string, cls = 'slide-note'): HTMLElement {
    return h(
      'aside',
      { class: cls, 'aria-label': title },
      h('strong', { class: 'slide-note-title', text: title }),
      appendTexText(h('span'), ` ${text}`),
    );
  }

  function showVerdict(slots: Slots, inverse: RationalMatrix): void {
    verdict.replaceChildren();
    if (isHermite(slots) && sameMatrix(inverse, hermiteBasis())) {
      verdict.append(
        texParagraph(
          'This is $\\mathbf{M}_h$, the Hermite basis matrix — derived here, not typed in.',
          'cs-badge',
        ),
        note(
          'Note on the slide',
          "The slide writes $Q'(0) = [0\\;0\\;1\\;1]\\,\\mathbf{M}_h\\mathbf{G}_h$, but $\\mathbf{T}'(t) = [3t^2\\;2t\\;1\\;0]$ gives $\\mathbf{T}'(0) = [0\\;0\\;1\\;0]$, the row used here. Its collected $4{\\times}4$ matrix has the same slip, and with that row the inverse is not $\\mathbf{M}_h$: try “The slide's row for Q'(0)”.",
        ),
      );
      return;
    }
    if (hasSlideRow(slots)) {
      const fix = invertSlots(corrected(slots));
      const fixButton = h('button', {
        type: 'button',
        class: 'chip',
        text: "Use the correct row T'(0) = [0 0 1 0]",
      });
      fixButton.addEventListener('click', () => store.set((s) => withSlots(s, corrected(s.slots))));
      const right =
        isHermite(corrected(slots)) && fix.kind === 'inverse'
          ? ' The correct row gives $\\mathbf{M}_h$ back.'
          : '';
      verdict.append(
        note(
          'Not the Hermite matrix.',
          `The slide's row $[0\\;0\\;1\\;1]$ is $\\mathbf{T}'(0) + \\mathbf{T}(0)$: it asks $Q'(0) + Q(0) = \\mathbf{G}_3$, not $Q'(0) = \\mathbf{G}_3$. So this inverse is not the Hermite basis matrix, and on the curve the arrow for G3 is not the tangent.${right}`,
          'slide-note cs-warning',
        ),
        fixButton,
      );
      return;
    }
    if (slots.every((x) => slotDerivative(x) === 0)) {
      const ts = slots.map((x) => slotT(x).toString()).join(', ');
      verdict.append(
        h('p', {
          class: 'cs-badge',
          text: `Four values: an interpolating basis. The curve passes through G1…G4 at t = ${ts}, and at each of those t its own blending function is 1, the others 0.`,
        }),
      );
      return;
    }
    verdict.append(
      h('p', {
        class: 'cs-badge',
        text: 'A basis of your own: the curve and its blending functions below are drawn with it.',
      }),
    );
  }

  function showSingular(s: ConstraintsState): void {
    singular.replaceChildren();
    const d = derive(s);
    if (d.result.kind !== 'singular') return;
    const e = explainSingular(s.slots, d.result);
    singular.append(
      h('h3', { class: 'cs-singular-title', text: 'A is singular: there is no M' }),
      ...d.result.dependent.map((dep, i) => {
        const p = h('p', { class: 'cs-dependency', text: e.dependencies[i] ?? '' });
        const rel = h('p', { class: 'cs-relation' });
        renderTex(
          rel,
          `\\begin{gathered}${relationTex(dep, (r) => `\\text{row ${r + 1}}`)}\\\\ ${relationTex(dep, (r) => rowTex(d.a[r]))}\\end{gathered}`,
        );
        rel.setAttribute('aria-label', `row ${dep.row + 1} = ${combinationText(dep.combination)}`);
        return h('div', { class: 'cs-dependency-block' }, p, rel);
      }),
      h('p', { text: e.consequence }),
      ...e.hints.map((text) => h('p', { class: 'cs-hint', text })),
    );
  }

  // A, and M = A⁻¹ when there is one: what the two boxes show, from the state.
  registerTexSource(element, () => {
    const s = store.get();
    const d = derive(s);
    const aEquation = { symbol: bold('A'), tex: matrixTex(slotsMatrix(s.slots), 'row') };
    if (d.result.kind !== 'inverse') return [aEquation];
    const inverse = matrixTex(d.result.inverse, 'column');
    return [aEquation, { symbol: bold('M'), relation: `${bold('A')}^{-1}`, tex: inverse }];
  });

  function update(s: ConstraintsState, prev?: ConstraintsState): void {
    if (prev && s.slots === prev.slots) return;
    const d = derive(s);
    a.set(matrixTex(slotsMatrix(s.slots), 'row'));
    if (d.result.kind === 'inverse') {
      if (!mEq.isConnected) aEq.after(mEq);
      m.set(matrixTex(d.result.inverse, 'column'));
      const ok = sameMatrix(multiplyExact(d.a, d.result.inverse), identityExact(4));
      check.hidden = false;
      check.textContent = ok
        ? 'Check: A·M = I, exactly (every fraction multiplied out).'
        : 'Check failed: A·M ≠ I.';
      showVerdict(s.slots, d.result.inverse);
    } else {
      mEq.remove();
      m.invalidate();
      check.hidden = true;
      verdict.replaceChildren();
    }
    showSingular(s);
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
