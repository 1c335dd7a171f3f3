/**
 * G for the student's basis as labelled inputs ("G1 x", "G3 y"), each row named by its
 * constraint. Two-way with dragging; refused input is explained beside the table. With a
 * singular A there is no curve for G to shape, so the inputs are disabled.
 */
import type { Vec2 } from '../../math';
import { formatDecimal } from '../../math';
import { GEOMETRY_COLORS } from '../../render/palette';
import { Disposer, h } from '../dom';
import { MAX_MAGNITUDE, parseNumber } from '../numberInput';
import type { Store } from '../store';
import { slotDerivative, slotLabel } from './constraintSet';
import type { ConstraintsState } from './state';
import { derive, withGeometry } from './state';

export interface GeometryRows {
  readonly element: HTMLElement;
  destroy(): void;
}

export function createGeometryRows(store: Store<ConstraintsState>): GeometryRows {
  const disposer = new Disposer();
  const names: HTMLElement[] = [];
  const kinds: HTMLElement[] = [];
  const inputs = [0, 1, 2, 3].map((row) => {
    const name = h('span', { class: 'cs-g-name' });
    const kind = h('span', { class: 'cs-g-kind' });
    names.push(name);
    kinds.push(kind);
    return (['x', 'y'] as const).map((axis) =>
      h('input', {
        type: 'text',
        inputmode: 'decimal',
        autocomplete: 'off',
        spellcheck: 'false',
        'aria-label': `G${row + 1} ${axis}`,
      }),
    );
  });
  const body = h(
    'tbody',
    {},
    ...inputs.map((cells, row) => {
      const th = h(
        'th',
        { scope: 'row' },
        h('span', { class: 'row-swatch', 'aria-hidden': 'true' }),
        `G${row + 1} `,
        names[row]!,
        kinds[row]!,
      );
      th.style.setProperty('--row-color', GEOMETRY_COLORS[row] ?? '#333');
      return h('tr', {}, th, h('td', {}, cells[0]!), h('td', {}, cells[1]!));
    }),
  );
  const table = h(
    'table',
    { class: 'geometry-table cs-geometry' },
    h('caption', { class: 'part-title', text: 'Geometry vector G: one row per constraint' }),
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

  function commit(input: HTMLInputElement, row: number, col: number): void {
    const parsed = parseNumber(input.value);
    const s = store.get();
    const old = s.geometry[row as 0];
    const label = `G${row + 1} ${col === 0 ? 'x' : 'y'}`;
    if (!parsed.ok) {
      input.setAttribute('aria-invalid', 'true');
      message.textContent = `${label}: ${parsed.message} Keeping ${formatDecimal(old[col as 0])}.`;
      return;
    }
    input.removeAttribute('aria-invalid');
    message.textContent = parsed.clamped
      ? `${label}: numbers are kept within ±${MAX_MAGNITUDE.toLocaleString('en')}; using ${formatDecimal(parsed.value)}.`
      : '';
    const next: Vec2 = col === 0 ? [parsed.value, old[1]] : [old[0], parsed.value];
    if (next[0] === old[0] && next[1] === old[1]) return;
    const g = s.geometry.slice() as Vec2[];
    g[row] = next;
    store.set(withGeometry(s, g as unknown as ConstraintsState['geometry']));
  }

  inputs.forEach((cells, row) =>
    cells.forEach((input, col) => {
      disposer.listen(input, 'input', () => commit(input, row, col));
      disposer.listen(input, 'blur', () => {
        input.removeAttribute('aria-invalid');
        show(store.get());
      });
      disposer.listen(input, 'keydown', (e) => {
        if ((e as KeyboardEvent).key !== 'Escape') return;
        input.removeAttribute('aria-invalid');
        message.textContent = '';
        show(store.get(), true);
      });
    }),
  );

  function show(s: ConstraintsState, force = false): void {
    const determined = !!derive(s).c;
    s.slots.forEach((slot, row) => {
      names[row]!.textContent = `= ${slotLabel(slot)}`;
      kinds[row]!.textContent = slotDerivative(slot) === 0 ? ' (point)' : ' (vector)';
    });
    inputs.forEach((cells, row) =>
      cells.forEach((input, col) => {
        input.disabled = !determined;
        if (!force && input.matches(':focus')) return;
        const text = formatDecimal(s.geometry[row as 0][col as 0]);
        if (input.value !== text) input.value = text;
      }),
    );
  }
  show(store.get());
  disposer.add(
    store.subscribe((s, prev) =>
      s.geometry !== prev.geometry || s.slots !== prev.slots ? show(s) : undefined,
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
