/**
 * The worked solution, step by step: each step's sentence (prose with inline TeX) and its
 * formula in display KaTeX, exact fractions throughout; then every part's answer laid out as
 * it is filled, in `data-matrix="answer"` (PRODUCT.md). Typeset only when
 * first opened: most visits never open it, and a Gauss-Jordan solution is many matrices.
 */
import type { Exercise } from '../../../practice';
import { h } from '../../kit/dom';
import { renderTex } from '../../kit/katexView';
import { appendTexText } from '../../kit/texText';
import { freshId } from './partView';
import { typesetWrapping } from './wrapTex';

export interface SolutionView {
  readonly element: HTMLElement;
  readonly id: string;
  readonly heading: HTMLElement;
  /** Typesets the steps (once) and shows them. */
  open(): void;
  readonly isOpen: boolean;
  destroy(): void;
}

/** A formula that may be wider than its column scrolls sideways, alone (never the page). */
function displayTex(tex: string, cls: string): HTMLElement {
  const el = h('div', { class: `${cls} tex-scroll` });
  renderTex(el, tex, true);
  return el;
}

/** A formula that does scroll can be reached by keyboard to scroll it; the others are no stop. */
function markScrollable(root: HTMLElement): void {
  for (const el of root.querySelectorAll<HTMLElement>('.tex-scroll')) {
    if (el.scrollWidth > el.clientWidth + 1) el.tabIndex = 0;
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
  const resize = new ResizeObserver(() => markScrollable(element));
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
            ...(step.tex ? [displayTex(step.tex, 'step-tex')] : []),
          ),
        );
        // The answers side by side, wrapping between parts on a narrow screen.
        const answer = h('div', { class: 'solution-answer', 'data-matrix': 'answer' });
        typesetWrapping(answer, exercise.solution.answerTex);
        element.append(
          heading,
          h('ol', { class: 'solution-steps' }, ...steps),
          h('h3', { class: 'solution-answer-title', text: 'The answer' }),
          answer,
        );
        resize.observe(element);
      }
      element.hidden = false;
    },
    destroy() {
      resize.disconnect();
      element.remove();
    },
    get isOpen() {
      return !element.hidden;
    },
  };
  return view;
}
