/**
 * A table of four rows by x and y (or x, y and z) number fields — the geometry vector G, the coefficient
 * matrix C, the constraints' G — two-way with dragging: the state's numbers are written in
 * (never into the field being typed in), and each field refuses, clamps and explains through
 * bindNumberField, so every such table behaves alike.
 */
import { formatDecimal } from '../../math';
import { Disposer, h, setChildren } from '../kit/dom';
import { bindNumberField, RowMessages } from './numberField';

export interface NumberGridOptions {
  /** The table's class besides `geometry-table`, and the caption's text. */
  readonly className: string;
  readonly caption: string;
  readonly rows: number;
  /** The columns' names (default x and y; the lab in 3D adds z). */
  readonly columns?: readonly string[];
  /** The row header's content (after its colour swatch), and the row's colour. */
  rowHeader(row: number): (Node | string)[];
  rowColor(row: number): string;
  /** "P1 x", "a y", "G3 x": the field's accessible name and its name in messages. */
  label(row: number, col: number): string;
  /** The number in use, and a new one typed. */
  read(row: number, col: number): number;
  write(row: number, col: number, value: number): void;
}

export interface NumberGrid {
  readonly element: HTMLElement;
  readonly caption: HTMLElement;
  /** Writes the state's numbers in; `force` also overwrites the field being typed in. */
  show(force?: boolean): void;
  /** Row headers and field names again (the basis changed). */
  relabel(): void;
  setDisabled(disabled: boolean): void;
  destroy(): void;
}

/** One field a cell: typed numbers go through bindNumberField, its refusals under its row. */
function gridFields(
  options: NumberGridOptions,
  columns: readonly string[],
  messageRows: ReturnType<RowMessages['row']>[],
  peers: RowMessages,
  restore: (input: HTMLInputElement) => void,
  disposer: Disposer,
): HTMLInputElement[][] {
  return Array.from({ length: options.rows }, (_, row) =>
    columns.map((_name, col) => {
      const input = h('input', {
        type: 'text',
        inputmode: 'decimal',
        autocomplete: 'off',
        spellcheck: 'false',
        'data-row': row,
        'data-col': col,
      });
      bindNumberField(
        input,
        {
          label: () => options.label(row, col),
          current: () => options.read(row, col),
          commit: (value) => options.write(row, col, value),
          message: messageRows[row]!.message,
          peers,
          restore: () => restore(input),
          format: formatDecimal,
        },
        disposer,
      );
      return input;
    }),
  );
}

/** The table: caption, a header row of the columns' names, and each row's header, fields and message. */
function gridTable(
  options: NumberGridOptions,
  columns: readonly string[],
  inputs: readonly HTMLInputElement[][],
  messageRows: readonly ReturnType<RowMessages['row']>[],
) {
  const headers: HTMLTableCellElement[] = [];
  const body = h(
    'tbody',
    {},
    ...inputs.flatMap((cells, row) => {
      const th = h('th', { scope: 'row' });
      th.style.setProperty('--row-color', options.rowColor(row));
      headers.push(th);
      return [h('tr', {}, th, ...cells.map((input) => h('td', {}, input))), messageRows[row]!.row];
    }),
  );
  const caption = h('caption', { class: 'part-title', text: options.caption });
  const table = h(
    'table',
    { class: `geometry-table ${options.className}` },
    caption,
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        h('th', { scope: 'col', text: 'Row' }),
        ...columns.map((name) => h('th', { scope: 'col', text: name })),
      ),
    ),
    body,
  );
  return { table, caption, headers };
}

export function createNumberGrid(options: NumberGridOptions): NumberGrid {
  const disposer = new Disposer();
  // Each row's refusal is said right under that row, where the eye is.
  const peers = new RowMessages();
  const messageRows = Array.from({ length: options.rows }, () => peers.row(3));
  const columns = options.columns ?? ['x', 'y'];
  const inputs = gridFields(
    options,
    columns,
    messageRows,
    peers,
    (input) => show(true, input),
    disposer,
  );
  const { table, caption, headers } = gridTable(options, columns, inputs, messageRows);
  const element = h('section', { class: 'part geometry' }, table);

  function relabel(): void {
    headers.forEach((th, row) =>
      setChildren(
        th,
        h('span', { class: 'row-swatch', 'aria-hidden': 'true' }),
        ...options.rowHeader(row),
      ),
    );
    inputs.forEach((cells, row) =>
      cells.forEach((input, col) => input.setAttribute('aria-label', options.label(row, col))),
    );
  }

  /** Writes the numbers in use; `only` limits it to one field (its blur or Escape). */
  function show(force = false, only?: HTMLInputElement): void {
    inputs.forEach((cells, row) =>
      cells.forEach((input, col) => {
        if (only && input !== only) return;
        if (!force && input.matches(':focus')) return;
        const text = formatDecimal(options.read(row, col));
        if (input.value !== text) input.value = text;
      }),
    );
  }

  relabel();
  show();
  return {
    element,
    caption,
    show,
    relabel,
    setDisabled(disabled) {
      inputs.forEach((cells) => cells.forEach((input) => (input.disabled = disabled)));
    },
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
