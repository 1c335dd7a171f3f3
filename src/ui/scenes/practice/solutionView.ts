/**
 * The worked solution, step by step: each step's sentence (prose with inline TeX) and its
 * formula in display KaTeX, exact fractions throughout; then every part's answer laid out as
 * it is filled, in `data-matrix="answer"` (PRODUCT.md). Typeset only when
 * first opened: most visits never open it, and a Gauss-Jordan solution is many matrices.
 */
import type { Exercise } from '../../../practice';
import { appendChildren, h } from '../../kit/dom';
import { renderTex } from '../../kit/katexView';
import { appendTexText } from '../../kit/texText';
import { freshId } from './partView';
import { typesetWrapping, wrappingLines } from './wrapTex';

export interface SolutionView {
  readonly element: HTMLElement;
  readonly id: string;
  readonly heading: HTMLElement;
  /** Typesets the steps (once) and shows them. */
  open(): void;
  readonly isOpen: boolean;
  destroy(): void;
}

/**
 * A step's formula: in display math as the lecture writes it; where that is wider than its
 * column (a product and its result, on a phone or beside the exercise), as lines that wrap
 * after a top-level = or + instead (wrapTex.ts), so the result is in view, not scrolled away.
 * Any piece still wider than the column (one matrix) scrolls sideways, alone.
 */
function stepFormula(tex: string): HTMLElement {
  const wide = h('div', { class: 'step-tex tex-scroll' });
  renderTex(wide, tex, true);
  return h('div', { class: 'step-formula', 'data-tex': tex }, wide);
}

/** Shows each step's display form if it fits, else its wrapping lines (typeset once, then kept). */
function fitFormulas(root: HTMLElement): void {
  for (const formula of root.querySelectorAll<HTMLElement>('.step-formula')) {
    const wide = formula.firstElementChild as HTMLElement;
    let lines = formula.querySelector<HTMLElement>('.step-lines');
    wide.hidden = false;
    if (lines) lines.hidden = true;
    if (wide.scrollWidth <= wide.clientWidth + 1) continue;
    if (!lines) {
      lines = h('div', { class: 'step-lines' });
      for (const line of wrappingLines(formula.dataset.tex ?? '')) {
        const el = h('div', { class: 'step-line tex-scroll' });
        renderTex(el, line);
        appendChildren(lines, el);
      }
      appendChildren(formula, lines);
    }
    wide.hidden = true;
    lines.hidden = false;
  }
  markScrollable(root);
}

/** A formula that does scroll can be reached by keyboard to scroll it; the others are no stop. */
function markScrollable(root: HTMLElement): void {
  for (const el of root.querySelectorAll<HTMLElement>('.tex-scroll')) {
    if (!el.hidden && el.scrollWidth > el.clientWidth + 1) el.tabIndex = 0;
    else el.removeAttribute('tabindex');
  }
}

export function createSolutionView(exercise: Exercise): SolutionView {
  const id = freshId('solution');
  const heading = h('h2', {
    class: 'part-title',
    id: `${id}-title`,
    tabindex: '-1',
    text: 'Worked solution',
  });
  const element = h('section', {
    class: 'part practice-solution',
    id,
    'aria-labelledby': heading.id,
    hidden: true,
  });
  let typeset = false;
  // Refit when the column's width changes; a frame later, so that showing the other form (a
  // new height) is not a size change inside the observer's own notification.
  let width = -1;
  let frame = 0;
  const resize = new ResizeObserver(([entry]) => {
    const now = entry?.contentRect.width ?? 0;
    if (now === width) return;
    width = now;
    cancelAnimationFrame(frame);
    frame = requestAnimationFrame(() => fitFormulas(element));
  });
  const view: SolutionView = {
    element,
    id,
    heading,
    open() {
      if (!typeset) {
        typeset = true;
        const steps = exercise.solution.steps.map((step) =>
          h(
            'li',
            {},
            appendTexText(h('p', { class: 'step-text' }), step.text),
            ...(step.tex ? [stepFormula(step.tex)] : []),
          ),
        );
        // The answers side by side, wrapping between parts on a narrow screen.
        const answer = h('div', { class: 'solution-answer', 'data-matrix': 'answer' });
        typesetWrapping(answer, exercise.solution.answerTex);
        appendChildren(
          element,
          heading,
          h('ol', { class: 'solution-steps' }, ...steps),
          h('h3', { class: 'solution-answer-title', text: 'The answer' }),
          answer,
        );
        resize.observe(element);
      }
      element.hidden = false;
      fitFormulas(element);
    },
    destroy() {
      resize.disconnect();
      cancelAnimationFrame(frame);
      element.remove();
    },
    get isOpen() {
      return !element.hidden;
    },
  };
  return view;
}
