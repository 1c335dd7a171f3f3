/**
 * The four constraint slots: a select per slot ("Constraint 1" … "Constraint 4") with
 * values, velocities and second derivatives at the menu's t, any other t typed as a
 * fraction, and the slide's mistaken row; under each, its row of A and where it comes from.
 */
import type { DerivativeOrder, Rational } from '../../../math';
import { Rational as R } from '../../../math';
import { GEOMETRY_COLORS } from '../../../render/palette';
import { rowDerivationTex } from '../../../tex/constraintTex';
import { labelTex } from '../../../tex/names';
import { appendChildren, Disposer, h } from '../../kit/dom';
import { LiveTex, renderTex } from '../../kit/katexView';
import { texParagraph } from '../../kit/texText';
import type { Store } from '../../kit/store';
import type { Slot, Slots } from './constraintSet';
import {
  MENU_TS,
  parseSlotToken,
  slotLabel,
  slot as makeSlot,
  slotToken,
  tProblem,
} from './constraintSet';
import type { ConstraintsState } from './state';
import { withSlots } from './state';

export interface SlotPicker {
  readonly element: HTMLElement;
  destroy(): void;
}

const KINDS: readonly { derivative: DerivativeOrder; group: string; prefix: string }[] = [
  { derivative: 0, group: 'Value Q(t): a point on the curve', prefix: 'v' },
  { derivative: 1, group: "Velocity Q'(t): a vector", prefix: 'd' },
  { derivative: 2, group: "Second derivative Q''(t): a vector", prefix: 'dd' },
];
/** The t a fresh "another t" choice starts from: one the menu doesn't offer. */
const DEFAULT_CUSTOM_T = R.of(1, 4);

const isMenuT = (t: Rational): boolean => MENU_TS.some((x) => x.equals(t));

/** The select's value for a slot: its token for a menu t, "v*"/"d*"/"dd*" for another t. */
function selectValue(s: Slot): string {
  if (s.kind === 'slide') return 'slide';
  const kind = KINDS[s.constraint.derivative]!;
  return isMenuT(s.constraint.t) ? slotToken(s) : `${kind.prefix}*`;
}

/** Where the slot's row comes from, as TeX. */
const derivationTex = (s: Slot): string =>
  rowDerivationTex(s.kind === 'slide' ? 'slide' : s.constraint);

/** A slot's select: values, velocities and second derivatives at the menu's t, another t, the slide's row. */
function slotSelect(id: string): HTMLSelectElement {
  const select = h('select', { id, class: 'select cs-select' });
  for (const kind of KINDS) {
    const group = h('optgroup', { label: kind.group });
    for (const t of MENU_TS) {
      const s = makeSlot(kind.derivative, t);
      appendChildren(group, h('option', { value: slotToken(s), text: slotLabel(s) }));
    }
    appendChildren(
      group,
      h('option', {
        value: `${kind.prefix}*`,
        text: `Q${['', "'", "''"][kind.derivative]}(t), t typed…`,
      }),
    );
    appendChildren(select, group);
  }
  appendChildren(
    select,
    h(
      'optgroup',
      { label: 'From the slide: [0 0 1 1], a slip (ERRATA 1)' },
      h('option', { value: 'slide', text: "Slide's Q'(0)" }),
    ),
  );
  return select;
}

interface SlotRow {
  readonly item: HTMLElement;
  readonly select: HTMLSelectElement;
  readonly tInput: HTMLInputElement;
  readonly tField: HTMLElement;
  readonly derivation: LiveTex;
  readonly message: HTMLElement;
}

/** Slot i's list item: its select, a field for another t, = G_i, its row's derivation, a message. */
function slotRowView(i: number): SlotRow {
  const id = `cs-slot-${i + 1}`;
  const select = slotSelect(id);
  const tId = `cs-t-${i + 1}`;
  const tInput = h('input', {
    id: tId,
    type: 'text',
    class: 'cs-t-input',
    inputmode: 'decimal',
    autocomplete: 'off',
    spellcheck: 'false',
    'aria-label': `t of constraint ${i + 1}`,
    'aria-describedby': `${tId}-message`,
    placeholder: '1/4',
  });
  const tField = h(
    'span',
    { class: 'cs-t-field' },
    h('label', { for: tId, class: 'cs-t-label' }, h('i', { text: 't' }), ' ='),
    tInput,
  );
  const gi = h('span', { class: 'cs-gi' });
  renderTex(gi, `= ${labelTex(`G${i + 1}`)}`);
  const derivation = h('div', { class: 'cs-derivation' });
  const message = h('p', {
    id: `${tId}-message`,
    class: 'field-message',
    role: 'status',
    'aria-live': 'polite',
  });
  const item = h(
    'li',
    { class: 'cs-slot' },
    h(
      'div',
      { class: 'cs-slot-head' },
      h('label', { for: id, class: 'control-label', text: `Constraint ${i + 1}` }),
      select,
      tField,
      gi,
    ),
    derivation,
    message,
  );
  item.style.setProperty('--row-color', GEOMETRY_COLORS[i] ?? '#333');
  return { item, select, tInput, tField, derivation: new LiveTex(derivation), message };
}

/** Shows slot x in its row: the select's choice, the typed t, the row's derivation. */
function showSlot(row: SlotRow, x: Slot, force: boolean): void {
  // While t is being typed, stay "another t" even when it passes a menu t (the 1 of 1/4).
  const typing = !force && row.tInput.matches(':focus');
  const value =
    typing && x.kind === 'constraint'
      ? `${KINDS[x.constraint.derivative]!.prefix}*`
      : selectValue(x);
  if (row.select.value !== value) row.select.value = value;
  const custom = value.endsWith('*');
  row.tField.hidden = !custom;
  if (custom && x.kind === 'constraint' && (force || !row.tInput.matches(':focus'))) {
    const text = x.constraint.t.toString();
    if (row.tInput.value !== text) row.tInput.value = text;
  }
  row.derivation.set(derivationTex(x));
}

/** What is wrong with a typed t, or undefined when it is one. */
function typedTProblem(text: string, t: Rational | undefined): string | undefined {
  return t === undefined
    ? `“${text.trim().slice(0, 20)}” is not a number like 1/4 or 0.25.`
    : tProblem(t);
}

/** The state with slot i replaced by `s`. */
function setSlot(store: Store<ConstraintsState>, i: number, s: Slot): void {
  store.set((state) => {
    const slots = state.slots.slice() as Slot[];
    slots[i] = s;
    return withSlots(state, slots as unknown as Slots);
  });
}

/** Slot i takes the menu's choice; "another t" keeps its own t or offers 1/4 to edit. */
function chooseFromMenu(store: Store<ConstraintsState>, row: SlotRow, i: number): void {
  const value = row.select.value;
  const kind = KINDS.find((k) => value === `${k.prefix}*`);
  if (!kind) {
    const parsed = parseSlotToken(value);
    if (parsed.ok) setSlot(store, i, parsed.slot);
    return;
  }
  const current = store.get().slots[i as 0];
  const t =
    current.kind === 'constraint' && !isMenuT(current.constraint.t)
      ? current.constraint.t
      : DEFAULT_CUSTOM_T;
  setSlot(store, i, makeSlot(kind.derivative, t));
  requestAnimationFrame(() => {
    row.tInput.focus();
    row.tInput.select();
  });
}

/** Slot i takes the t being typed, once it is one; else a message, and its t stays. */
function typeT(store: Store<ConstraintsState>, row: SlotRow, i: number): void {
  const current = store.get().slots[i as 0];
  if (current.kind !== 'constraint') return;
  const text = row.tInput.value;
  const t = R.parse(text);
  const problem = typedTProblem(text, t);
  if (problem || !t) {
    row.tInput.setAttribute('aria-invalid', 'true');
    row.message.textContent = `Constraint ${i + 1}: ${problem} Keeping t = ${current.constraint.t.toString()}.`;
    return;
  }
  row.tInput.removeAttribute('aria-invalid');
  row.message.textContent = '';
  if (!t.equals(current.constraint.t))
    setSlot(store, i, makeSlot(current.constraint.derivative, t));
}

export function createSlotPicker(store: Store<ConstraintsState>): SlotPicker {
  const disposer = new Disposer();
  const rows = [0, 1, 2, 3].map(slotRowView);
  const rule = texParagraph(
    "Each says (its row)$\\,\\mathbf{M}\\mathbf{G} = \\mathbf{G}_i$, e.g. $Q'(0) = \\mathbf{T}'(0)\\,\\mathbf{M}\\mathbf{G} = \\mathbf{G}_3$.",
    'cs-rule',
  );
  const element = h(
    'section',
    { class: 'part cs-slots', 'aria-labelledby': 'cs-slots-title' },
    h('h2', {
      class: 'part-title',
      id: 'cs-slots-title',
      text: 'Four constraints, four rows of A',
    }),
    rule,
    h('ol', { class: 'cs-slot-list' }, ...rows.map((r) => r.item)),
  );

  const show = (s: ConstraintsState, force = false): void =>
    s.slots.forEach((x, i) => showSlot(rows[i]!, x, force));
  rows.forEach((row, i) => {
    disposer.listen(row.select, 'change', () => chooseFromMenu(store, row, i));
    disposer.listen(row.tInput, 'input', () => typeT(store, row, i));
    // As every number field (numberField): leaving it shows the t in use and the reason stays
    // readable beside it; Escape also clears the reason.
    disposer.listen(row.tInput, 'blur', () => {
      row.tInput.removeAttribute('aria-invalid');
      show(store.get(), true);
    });
    disposer.listen(row.tInput, 'keydown', (e) => {
      if ((e as KeyboardEvent).key !== 'Escape') return;
      row.tInput.removeAttribute('aria-invalid');
      row.message.textContent = '';
      show(store.get(), true);
    });
  });
  show(store.get());
  disposer.add(store.subscribe((s, prev) => (s.slots !== prev.slots ? show(s) : undefined)));

  return {
    element,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
