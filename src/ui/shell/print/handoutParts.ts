/**
 * The pages of a handout around its scenes: a title page, the contents (each scene with its
 * page), and at the end the check-yourself questions with their answers.
 */
import { h } from '../../kit/dom';
import { renderTex } from '../../kit/katexView';
import type { Block, Section } from './paperPages';
import type { PaperQuestion } from './sceneSheet';

export interface ContentsEntry {
  readonly title: string;
  readonly summary: string;
  /** Filled in once the pages are laid out. */
  readonly page: HTMLElement;
}

export const LECTURE_TITLE = 'Parametric cubic curves';

export function titleSection(title: string, subtitle: string, link: string): Section {
  const formula = h('div', { class: 'paper-title-formula' });
  renderTex(formula, '\\mathbf{Q}(t) = \\mathbf{T}\\cdot\\mathbf{M}\\cdot\\mathbf{G}', true);
  const blocks: Block[] = [
    {
      element: h(
        'header',
        { class: 'paper-cover' },
        h('p', { class: 'paper-kicker', text: 'Curves Lab' }),
        h('h1', { class: 'paper-cover-title', text: title }),
        h('p', { class: 'paper-cover-subtitle', text: subtitle }),
        formula,
      ),
    },
    {
      element: h('p', {
        class: 'paper-text paper-cover-note',
        text: 'Each page shows a scene of Curves Lab as it was printed. The code at the foot of the page opens the same scene in the same state: scan it (or type the link under it), and drag the curve yourself.',
      }),
    },
  ];
  return { blocks, footer: { title, link }, pageClass: 'paper-cover-page' };
}

/** The contents page; its entries' page numbers are written by `fillContents`. */
export function contentsSection(
  title: string,
  items: readonly { title: string; summary: string }[],
  link: string,
): { section: Section; entries: ContentsEntry[] } {
  const entries = items.map((item) => ({ ...item, page: h('span', { class: 'paper-toc-page' }) }));
  const blocks: Block[] = [
    { element: h('h1', { class: 'paper-title', text: 'Contents' }), keepWithNext: true },
    ...entries.map((entry, i): Block => ({
      element: h(
        'div',
        { class: 'paper-toc-entry' },
        h('span', { class: 'paper-toc-number', text: `${i + 1}.` }),
        h(
          'span',
          { class: 'paper-toc-text' },
          h('span', { class: 'paper-toc-title', text: entry.title }),
          h('span', { class: 'paper-toc-summary', text: entry.summary }),
        ),
        h('span', { class: 'paper-toc-dots', 'aria-hidden': 'true' }),
        entry.page,
      ),
    })),
  ];
  return { section: { blocks, footer: { title, link } }, entries };
}

export function fillContents(entries: readonly ContentsEntry[], pages: readonly number[]): void {
  entries.forEach((entry, i) => {
    entry.page.textContent = pages[i] === undefined ? '' : String(pages[i]);
  });
}

/** The questions again, each with its answer and the scene it comes from. */
export function answersSection(
  title: string,
  questions: readonly PaperQuestion[],
  link: string | undefined,
): Section {
  const blocks: Block[] = [
    {
      element: h('h1', { class: 'paper-title', text: 'Check yourself: the answers' }),
      keepWithNext: true,
    },
    ...questions.map((q, i): Block => ({
      element: h(
        'div',
        { class: 'paper-answer' },
        h(
          'p',
          { class: 'paper-answer-question' },
          h('span', { class: 'paper-question-number', text: `${i + 1}.` }),
          q.question.cloneNode(true),
          h('span', { class: 'paper-answer-scene', text: ` (${q.scene})` }),
        ),
        ...q.answer.map((a) => {
          const copy = a.cloneNode(true) as HTMLElement;
          copy.classList.add('paper-answer-text');
          return copy;
        }),
      ),
    })),
  ];
  return { blocks, footer: { title: `${title}: answers`, link } };
}
