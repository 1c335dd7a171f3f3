/**
 * The geometry vector G as a table of labelled number inputs ("P1 x", "R1 y", …),
 * two-way with dragging: typing a valid number moves the point at once; an
 * invalid one is refused beside the field and the last good value stays.
 */
import { basis, formatDecimal } from '../math';
import type { Vec2 } from '../math';
import type { CurveFigureState } from './curveState';
import { withRow } from './curveState';
import { Disposer, h } from './dom';
import { MAX_MAGNITUDE, parseNumber } from './numberInput';
import type { Store } from './store';

export interface GeometryTable {
  readonly element: HTMLElement;
  destroy(): void;
}

export function createGeometryTable(store: Store<CurveFigureState>): GeometryTable {
  const disposer = new Disposer();
  const caption = h('caption', { class: 'part-title' });
  const body = h('tbody');
  const table = h(
    'table',
    { class: 'geometry-table' },
    caption,
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        h('th', { scope: 'col', text: 'Row' }),
        h('th', { scope: 'col', text: 'x' }),
        h('th', { scope: 'col', text: 'y' }),
      ),
    ),
    body,
  );
  const message = h('p', { class: 'field-message', role: 'status', 'aria-live': 'polite' });
  const element = h('section', { class: 'part geometry' }, table, message);

  let inputs: HTMLInputElement[][] = [];
  let shownBasis = '';

  function build(s: CurveFigureState): void {
    const b = basis(s.basis);
    shownBasis = b.id;
    caption.textContent = `Geometry vector G (${b.name})`;
    body.replaceChildren();
    inputs = b.labels.map((label, row) => {
      const cells = (['x', 'y'] as const).map((axis, col) => {
        const input = h('input', {
          type: 'text',
          inputmode: 'decimal',
          autocomplete: 'off',
          spellcheck: 'false',
          'aria-label': `${label} ${axis}`,
          'data-row': row,
          'data-col': col,
        });
        input.addEventListener('input', () => commit(input, row, col));
        input.addEventListener('change', () => commit(input, row, col));
        input.addEventListener('blur', () => {
          input.removeAttribute('aria-invalid');
          show(store.get());
        });
        input.addEventListener('keydown', (e) => {
          if (e.key === 'Escape') {
            input.removeAttribute('aria-invalid');
            message.textContent = '';
            show(store.get(), true);
          }
        });
        return input;
      });
      const th = h(
        'th',
        { scope: 'row' },
        h('span', { class: 'row-swatch', 'aria-hidden': 'true' }),
        label,
      );
      th.style.setProperty('--row-color', `var(--geometry-${row})`);
      body.append(h('tr', {}, th, h('td', {}, cells[0]!), h('td', {}, cells[1]!)));
      return cells;
    });
  }

  function commit(input: HTMLInputElement, row: number, col: number): void {
    const parsed = parseNumber(input.value);
    const label = `${basis(store.get().basis).labels[row as 0 | 1 | 2 | 3]} ${col === 0 ? 'x' : 'y'}`;
    if (!parsed.ok) {
      input.setAttribute('aria-invalid', 'true');
      message.textContent = `${label}: ${parsed.message} Keeping ${formatDecimal(store.get().geometry[row as 0]![col as 0])}.`;
      return;
    }
    input.removeAttribute('aria-invalid');
    message.textContent = parsed.clamped
      ? `${label}: numbers are kept within ±${MAX_MAGNITUDE.toLocaleString('en')}; using ${formatDecimal(parsed.value)}.`
      : '';
    const s = store.get();
    const old = s.geometry[row as 0]!;
    const next: Vec2 = col === 0 ? [parsed.value, old[1]] : [old[0], parsed.value];
    if (next[0] !== old[0] || next[1] !== old[1]) store.set(withRow(s, row, next));
  }

  /** Shows the state's numbers, leaving alone a field the user is typing in. */
  function show(s: CurveFigureState, force = false): void {
    if (s.basis !== shownBasis) build(s);
    s.geometry.forEach((p, row) => {
      p.forEach((v, col) => {
        const input = inputs[row]?.[col];
        if (!input) return;
        if (!force && input.matches(':focus')) return;
        const text = formatDecimal(v);
        if (input.value !== text) input.value = text;
      });
    });
  }

  show(store.get());
  disposer.add(
    store.subscribe((s, prev) =>
      s.geometry !== prev.geometry || s.basis !== prev.basis ? show(s) : undefined,
    ),
  );

  return {
    element,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
