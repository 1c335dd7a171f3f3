/**
 * The pieces a typeset product is laid out from: a factor (one matrix in its own
 * `[data-matrix]` element, with a caption hanging below and optionally its rows' names
 * beside it, as the matrix panel lays them out) and an operator between factors.
 */
import { appendChildren, h } from '../kit/dom';
import { LiveTex, renderTex } from '../kit/katexView';

export interface Factor {
  readonly box: HTMLElement;
  readonly live: LiveTex;
}

/** A factor `[data-matrix=name]` captioned with `captionTex`, optionally with row labels. */
export function factor(name: string, captionTex: string, rowLabelsTex?: string): Factor {
  const el = h('span', { class: 'matrix', 'data-matrix': name });
  const caption = h('span', { class: 'caption' });
  renderTex(caption, captionTex);
  const box = h('span', { class: 'factor' }, el);
  if (rowLabelsTex) {
    const labels = h('span', { class: 'row-labels', 'aria-hidden': 'true' });
    renderTex(labels, rowLabelsTex);
    appendChildren(box, labels);
  }
  appendChildren(box, caption);
  return { box, live: new LiveTex(el) };
}

/** An operator or left-hand side between factors (`=`, `\mathbf{G}_h =`, `\cdot`). */
export function op(tex: string): HTMLElement {
  const el = h('span', { class: 'op' });
  renderTex(el, tex);
  return el;
}
