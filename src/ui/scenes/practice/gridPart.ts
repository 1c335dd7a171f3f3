/**
 * A grid part: labelled text fields laid out as the matrix or vector they fill, inside the
 * brackets of a bmatrix, its name (`Q(1/3) =`) typeset on the left. The Tab order follows the
 * rows. After a check every cell carries a mark (✓ ✗ ?), aria-invalid where it is not right,
 * and a description in words; a malformed entry or a near miss gets the core's message under
 * the grid, named by its cell and tied to it by aria-describedby. What was typed is never
 * changed: typing into a cell only clears that cell's stale mark.
 */
import type { CellVerdict, GridPart, PartVerdict } from '../../../practice';
import { appendChildren, Disposer, h } from '../../kit/dom';
import { renderTex } from '../../kit/katexView';
import { appendTexText } from '../../kit/texText';
import type { PartCallbacks, PartView } from './partView';
import { checkOnEnter, freshId, listLabels, verdictLine, writeVerdict } from './partView';

/** What a cell's mark and its description say. */
const MARKS: Readonly<Record<CellVerdict['status'], { mark: string; words: string }>> = {
  right: { mark: '✓', words: 'right' },
  wrong: { mark: '✗', words: 'not right' },
  malformed: { mark: '?', words: 'not read as a number' },
  empty: { mark: '', words: 'empty' },
};

interface CellNodes {
  readonly label: string;
  readonly box: HTMLElement;
  readonly input: HTMLInputElement;
  readonly mark: HTMLElement;
  /** Visually hidden: "right", "not right", … for a screen reader. */
  readonly status: HTMLElement;
  /** The message under the grid ("P12 x: …"), empty and hidden until there is one. */
  readonly message: HTMLElement;
}

/** Places an element in the grid's row and column (1-based, CSS grid lines). */
function place(el: HTMLElement, row: number | string, column: number): HTMLElement {
  el.style.gridRow = String(row);
  el.style.gridColumn = String(column);
  return el;
}

function cellNodes(label: string, text: string): CellNodes {
  const input = h('input', {
    type: 'text',
    class: 'answer-input',
    'aria-label': label,
    autocomplete: 'off',
    autocapitalize: 'off',
    spellcheck: 'false',
    enterkeyhint: 'done',
  });
  input.value = text;
  const mark = h('span', { class: 'cell-mark', 'aria-hidden': 'true' });
  const status = h('span', { class: 'visually-hidden', id: freshId('cell-status') });
  const message = h('li', { class: 'cell-message', id: freshId('cell-message') });
  input.setAttribute('aria-describedby', `${status.id} ${message.id}`);
  const box = h('span', { class: 'answer-cell' }, input, mark, status);
  return { label, box, input, mark, status, message };
}

function showCell(cell: CellNodes, verdict: CellVerdict | undefined): void {
  const status = verdict?.status;
  if (!status || status === 'empty') {
    delete cell.box.dataset.status;
    cell.input.removeAttribute('aria-invalid');
    cell.mark.textContent = '';
    cell.status.textContent = '';
    cell.message.textContent = '';
    return;
  }
  cell.box.dataset.status = status;
  cell.mark.textContent = MARKS[status].mark;
  cell.status.textContent = MARKS[status].words;
  if (status === 'right') cell.input.removeAttribute('aria-invalid');
  else cell.input.setAttribute('aria-invalid', 'true');
  cell.message.textContent =
    status === 'malformed'
      ? `${cell.label}: ${verdict.message ?? ''}`
      : status === 'wrong'
        ? `${cell.label}: not right.${verdict.message ? ` ${verdict.message}` : ''}`
        : '';
}

/** The words of the line under the grid after a check. */
function gridWords(cells: readonly CellNodes[], verdicts: readonly CellVerdict[]): string {
  if (verdicts.every((v) => v.status === 'empty')) return '';
  const labelsWith = (s: CellVerdict['status']): string[] =>
    cells.filter((_, i) => verdicts[i]?.status === s).map((c) => c.label);
  const wrong = labelsWith('wrong');
  const malformed = labelsWith('malformed');
  const empty = labelsWith('empty');
  const total = cells.length;
  if (wrong.length + malformed.length + empty.length === 0)
    return total === 1 ? 'Right.' : `Right: all ${total} entries.`;
  const parts: string[] = [];
  if (wrong.length) parts.push(`not right: ${listLabels(wrong)}`);
  if (malformed.length)
    parts.push(
      `${malformed.length === 1 ? 'one entry' : `${malformed.length} entries`} could not be read (its message is above)`,
    );
  if (empty.length) parts.push(`${empty.length === 1 ? 'one' : empty.length} still empty`);
  const right = total - wrong.length - malformed.length - empty.length;
  const lead = total === 1 ? '' : `${right} of ${total} right; `;
  const text = `${lead}${parts.join('; ')}.`;
  return text.charAt(0).toUpperCase() + text.slice(1);
}

/** A labelled element, `aria-hidden` (the fields carry their own names). */
const label = (cls: string, text: string): HTMLElement =>
  h('span', { class: cls, 'aria-hidden': 'true', text });

/**
 * The fields in the brackets of a bmatrix, with the names of the columns above and of the rows
 * to the left, on one CSS grid. Returns the grid and the cells in row order.
 */
function buildGrid(
  part: GridPart,
  typed: readonly (readonly string[])[] | undefined,
): { grid: HTMLElement; cells: CellNodes[]; hasColumnLabels: boolean } {
  const rows = part.cells.length;
  const columns = part.cells[0]?.length ?? 0;
  // A name on the left that is itself the column of row names ([P12; P23; P34] =) says them once.
  const hasRowLabels = part.rowLabels.length > 0 && !/^\\begin\{bmatrix\}/.test(part.lhsTex);
  const hasColumnLabels = part.columnLabels.length > 0;
  const firstColumn = (hasRowLabels ? 1 : 0) + 2;
  const firstRow = hasColumnLabels ? 2 : 1;
  const grid = h('div', { class: 'answer-grid' });
  // The fields share what width there is, between a narrow phone's and their natural width.
  grid.style.gridTemplateColumns = `${hasRowLabels ? 'auto ' : ''}var(--bracket) repeat(${columns}, minmax(var(--cell-min), var(--cell-max))) var(--bracket)`;
  if (hasColumnLabels)
    part.columnLabels.forEach((text, j) =>
      appendChildren(grid, place(label('answer-column-label', text), 1, firstColumn + j)),
    );
  // Row by row, so the Tab order (the DOM's) follows the rows.
  const cells: CellNodes[] = [];
  part.cells.forEach((row, i) => {
    const name = hasRowLabels ? part.rowLabels[i] : undefined;
    if (name !== undefined)
      appendChildren(grid, place(label('answer-row-label', name), firstRow + i, 1));
    row.forEach((cell, j) => {
      const nodes = cellNodes(cell.label, typed?.[i]?.[j] ?? '');
      cells.push(nodes);
      appendChildren(grid, place(nodes.box, firstRow + i, firstColumn + j));
    });
  });
  const span = `${firstRow} / span ${rows}`;
  appendChildren(
    grid,
    place(label('bracket left', ''), span, firstColumn - 1),
    place(label('bracket right', ''), span, firstColumn + columns),
  );
  return { grid, cells, hasColumnLabels };
}

export function createGridPart(
  part: GridPart,
  typed: readonly (readonly string[])[] | undefined,
  callbacks: PartCallbacks,
): PartView {
  const disposer = new Disposer();
  const rows = part.cells.length;
  const columns = part.cells[0]?.length ?? 0;
  const { grid, cells, hasColumnLabels } = buildGrid(part, typed);
  const lhs = h('div', { class: 'answer-lhs' });
  renderTex(lhs, part.lhsTex, true);
  const prompt = appendTexText(h('p', { class: 'part-prompt' }), part.prompt);
  const messages = h('ul', { class: 'cell-messages' }, ...cells.map((c) => c.message));
  const verdict = verdictLine();
  const element = h(
    'section',
    { class: 'practice-part practice-grid-part', 'data-part': part.id },
    prompt,
    h(
      'div',
      { class: hasColumnLabels ? 'answer-row with-column-labels' : 'answer-row' },
      lhs,
      grid,
    ),
    messages,
    verdict,
  );

  for (const cell of cells) {
    disposer.listen(cell.input, 'input', () => {
      showCell(cell, undefined);
      writeVerdict(verdict, undefined, '');
      callbacks.onEdit();
    });
    checkOnEnter(disposer, cell.input, callbacks);
  }

  return {
    id: part.id,
    element,
    response() {
      const texts: string[][] = [];
      for (let i = 0; i < rows; i++)
        texts.push(cells.slice(i * columns, (i + 1) * columns).map((c) => c.input.value));
      return { kind: 'grid', cells: texts };
    },
    show(v: PartVerdict | undefined) {
      const flat = v?.kind === 'grid' ? v.cells.flat() : [];
      cells.forEach((cell, i) => showCell(cell, flat[i]));
      if (v?.kind !== 'grid') writeVerdict(verdict, undefined, '');
      else {
        // A part with nothing typed in it yet gets no line: the status says what to do.
        const words = gridWords(cells, flat);
        writeVerdict(verdict, words ? v.status : undefined, words);
      }
    },
    first: () => cells[0]?.input,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
