/**
 * Every duck in a table, with the strip's position on both sides: it passes through each
 * one. Folded by default; the positions can be typed (the one refusal rule of every number
 * field, numberField), a refusal said under the duck's own row (a long table hides its foot).
 */
import type { Matrix, Vec2 } from '../../../math';
import { evaluate } from '../../../math';
import { Disposer, h, setChildren } from '../../kit/dom';
import type { Store } from '../../kit/store';
import { bindNumberField, RowMessages } from '../../parts/numberField';
import type { SplineState } from './ducks';
import { duckLabel } from './ducks';
import { fmtVector } from './readout';

export interface DuckTable {
  /** The folding `<details>`. */
  readonly element: HTMLDetailsElement;
  /** Shows the state, when the table is open. */
  show(s: SplineState): void;
  destroy(): void;
}

interface DuckRow {
  readonly x: HTMLInputElement;
  readonly y: HTMLInputElement;
  readonly arrives: HTMLElement;
  readonly leaves: HTMLElement;
  /** The row under it, for what its fields say. */
  readonly said: HTMLTableRowElement;
}

/** The folding table around the rows. */
function tableDetails(duckRows: HTMLElement): HTMLDetailsElement {
  const col = (text: string): HTMLElement => h('th', { scope: 'col', text });
  return h(
    'details',
    { class: 'part all-ducks' },
    h('summary', { text: 'All ducks: type positions, see the strip pass through each' }),
    h(
      'div',
      { class: 'all-ducks-scroll' },
      h(
        'table',
        { class: 'readout-table ducks-table' },
        h(
          'thead',
          {},
          h('tr', {}, col('Duck'), col('x'), col('y'), col('strip arrives'), col('strip leaves')),
        ),
        duckRows,
      ),
    ),
  );
}

/** Duck i's coordinate typed in: the one refusal rule of every number field (numberField). */
function moveDuck(store: Store<SplineState>, i: number, axis: 0 | 1, value: number): void {
  store.set((s) => ({
    ...s,
    selected: i,
    ducks: s.ducks.map((d, j) =>
      j === i ? ((axis === 0 ? [value, d[1]] : [d[0], value]) as Vec2) : d,
    ),
  }));
}

/** Duck i's row: its x and y fields and the strip's position either side. */
function duckRow(
  store: Store<SplineState>,
  i: number,
  peers: RowMessages,
  rowDisposer: Disposer,
): DuckRow {
  const name = duckLabel(i);
  const said = peers.row(5);
  const input = (axis: 'x' | 'y'): HTMLInputElement => {
    const col = axis === 'x' ? 0 : 1;
    const field = h('input', {
      type: 'text',
      inputmode: 'decimal',
      'aria-label': `${name} ${axis}`,
      'data-duck': String(i),
      'data-axis': axis,
    });
    bindNumberField(
      field,
      {
        label: () => `${name} ${axis}`,
        current: () => store.get().ducks[i]?.[col] ?? 0,
        commit: (value) => moveDuck(store, i, col, value),
        message: said.message,
        peers,
        restore: () => (field.value = String(store.get().ducks[i]?.[col] ?? 0)),
        on: 'change',
      },
      rowDisposer,
    );
    return field;
  };
  return {
    x: input('x'),
    y: input('y'),
    arrives: h('td', { class: 'num', 'data-strip': `${name}-arrives` }),
    leaves: h('td', { class: 'num', 'data-strip': `${name}-leaves` }),
    said: said.row,
  };
}

export function createDuckTable(
  store: Store<SplineState>,
  piecesFor: (ducks: readonly Vec2[]) => Matrix[],
): DuckTable {
  const disposer = new Disposer();
  const duckRows = h('tbody');
  const details = tableDetails(duckRows);
  let peers = new RowMessages();

  let rows: DuckRow[] = [];
  // The fields' listeners, released when the rows are built again for another count.
  let rowDisposer = new Disposer();
  disposer.add(() => rowDisposer.dispose());

  function buildRows(n: number): void {
    if (rows.length === n) return;
    rowDisposer.dispose();
    rowDisposer = new Disposer();
    peers = new RowMessages();
    rows = Array.from({ length: n }, (_, i) => duckRow(store, i, peers, rowDisposer));
    setChildren(
      duckRows,
      ...rows.flatMap((r, i) => [
        h(
          'tr',
          { 'data-duck-row': duckLabel(i) },
          h('th', { scope: 'row', text: duckLabel(i) }),
          h('td', {}, r.x),
          h('td', {}, r.y),
          r.arrives,
          r.leaves,
        ),
        r.said,
      ]),
    );
  }

  function fillRows(s: SplineState): void {
    buildRows(s.ducks.length);
    const ps = piecesFor(s.ducks);
    rows.forEach((r, i) => {
      const d = s.ducks[i]!;
      for (const [input, v] of [
        [r.x, d[0]],
        [r.y, d[1]],
      ] as const) {
        // Never overwrite what the student is typing.
        if (!input.matches(':focus') && input.getAttribute('aria-invalid') !== 'true')
          input.value = String(v);
      }
      const before = ps[i - 1];
      const after = ps[i];
      r.arrives.textContent = before ? fmtVector(evaluate(before, 1)) : 'free end';
      r.leaves.textContent = after ? fmtVector(evaluate(after, 0)) : 'free end';
    });
  }

  disposer.listen(details, 'toggle', () => {
    if (details.open) fillRows(store.get());
  });
  return {
    element: details,
    show(s) {
      if (details.open) fillRows(s);
    },
    destroy: () => disposer.dispose(),
  };
}
