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

/** A paragraph of prose with inline math. */
export function texParagraph(text: string, cls?: string): HTMLParagraphElement {
  return appendTexText(h('p', { class: cls }), text) as HTMLParagraphElement;
}
