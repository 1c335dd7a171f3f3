/**
 * Prose with inline math: `$…$` spans are typeset by KaTeX, everything else is
 * plain text (textContent), so no string ever becomes markup.
 */
import { appendChildren, h } from './dom';
import { renderTex } from './katexView';

/** Punctuation that belongs to the formula before it: a line never starts with it. */
const TRAILING_PUNCTUATION = /^[,.;:!?)\]’”]+/;

/**
 * Appends `text` to `el`, typesetting each `$…$` span. A formula is kept whole on one line
 * (`.inline-math` does not wrap, styles.css), together with the punctuation right after it:
 * "R4 = 3(P4 −" at a line's end and "P3)" at the next one's start read as two formulas.
 */
export function appendTexText(el: HTMLElement, text: string): HTMLElement {
  let math: HTMLElement | undefined;
  text.split(/(\$[^$]+\$)/).forEach((part) => {
    if (part.length > 2 && part.startsWith('$') && part.endsWith('$')) {
      math = h('span', { class: 'inline-math' });
      renderTex(math, part.slice(1, -1));
      appendChildren(el, math);
      return;
    }
    const glued = math ? (TRAILING_PUNCTUATION.exec(part)?.[0] ?? '') : '';
    if (glued) appendChildren(math!, glued);
    if (part.length > glued.length) appendChildren(el, part.slice(glued.length));
    math = undefined;
  });
  return el;
}

/**
 * Words for the screen alone — how to drag, click or press — and what paper says in their
 * place ('' for nothing): paper (shell/print/sceneSheet.ts paperCopy) prints `paper` instead.
 */
export interface ScreenWords {
  readonly screen: string;
  readonly paper: string;
}

export const onScreen = (screen: string, paper = ''): ScreenWords => ({ screen, paper });

/** Prose with inline math, in pieces where some words are for the screen alone. */
export type Prose = string | readonly (string | ScreenWords)[];

/** `words.screen` with inline math, marked with what paper says instead. */
export function screenWords(words: ScreenWords): HTMLSpanElement {
  const span = h('span', { 'data-paper-words': words.paper });
  return appendTexText(span, words.screen) as HTMLSpanElement;
}

/** Appends `prose` to `el`: its text with inline math, its screen words marked for paper. */
export function appendProse(el: HTMLElement, prose: Prose): HTMLElement {
  if (typeof prose === 'string') return appendTexText(el, prose);
  for (const piece of prose)
    if (typeof piece === 'string') appendTexText(el, piece);
    else appendChildren(el, screenWords(piece));
  return el;
}

/** A paragraph of prose with inline math. */
export function texParagraph(text: Prose, cls?: string): HTMLParagraphElement {
  return appendProse(h('p', { class: cls }), text) as HTMLParagraphElement;
}
