/**
 * Prose with inline math: `$…$` spans are typeset by KaTeX, everything else is
 * plain text (textContent), so no string ever becomes markup.
 */
import { h } from './dom';
import { renderTex } from './katexView';

/** Appends `text` to `el`, typesetting each `$…$` span. */
export function appendTexText(el: HTMLElement, text: string): HTMLElement {
  text.split(/(\$[^$]+\$)/).forEach((part) => {
    if (part.length > 2 && part.startsWith('$') && part.endsWith('$')) {
      const span = h('span', { class: 'inline-math' });
      renderTex(span, part.slice(1, -1));
      el.append(span);
    } else if (part) {
      el.append(part);
    }
  });
  return el;
}

/** A paragraph of prose with inline math. */
export function texParagraph(text: string, cls?: string): HTMLParagraphElement {
  return appendTexText(h('p', { class: cls }), text) as HTMLParagraphElement;
}
