/**
 * Small builders for the products this scene typesets: a factor (one bmatrix in
 * its own `[data-matrix]` element, with a caption hanging below, as the matrix
 * panel lays them out), an operator, and coloured row labels.
 */
import { GEOMETRY_COLORS } from '../../../render/palette';
import { colorTex } from '../../../tex/matrixTex';
import { h } from '../../kit/dom';
import { LiveTex, renderTex } from '../../kit/katexView';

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
    box.append(labels);
  }
  box.append(caption);
  return { box, live: new LiveTex(el) };
}

/** An operator or left-hand side between factors (`=`, `\mathbf{G}_h =`, `\cdot`). */
export function op(tex: string): HTMLElement {
  const el = h('span', { class: 'op' });
  renderTex(el, tex);
  return el;
}

/** "P1" → `\mathbf{P}_{1}`. */
export function symbolTex(label: string): string {
  return `\\mathbf{${label[0]}}_{${label.slice(1)}}`;
}

/** A column of coloured row names, as beside G in the matrix panel. */
export function rowLabels(
  labels: readonly string[],
  colors: readonly string[] = GEOMETRY_COLORS,
): string {
  const rows = labels.map((l, i) => colorTex(symbolTex(l), colors[i]));
  return `\\begin{matrix}${rows.join('\\\\')}\\end{matrix}`;
}
