/**
 * One text field holding a number, with the app's one refusal behaviour (fieldVerdict):
 * a refused entry marks the field aria-invalid, says why in the message beside it (linked by
 * aria-describedby) and keeps the last good value; a clamped one says so; leaving the field
 * or pressing Escape shows the value in use again. In a table, the message sits in a row of
 * its own right under the field's row (RowMessages), never under the whole table.
 */
import type { Disposer } from '../kit/dom';
import { h } from '../kit/dom';
import { fieldVerdict } from '../kit/numberInput';

export interface NumberFieldOptions {
  /** The field's name in messages: "P1 x", "a y", "D3 x", "c". */
  label(): string;
  /** The value in use (the last good one). */
  current(): number;
  /** Uses a new value (already parsed and clamped). */
  commit(value: number): void;
  /** Where the message goes; it needs an id, for aria-describedby. */
  readonly message: HTMLElement;
  /** Shows the value in use again (after blur or Escape). */
  restore(): void;
  readonly max?: number;
  readonly format?: (x: number) => string;
  /** `input` checks every keystroke (tables two-way with dragging); `change` on commit. */
  readonly on?: 'input' | 'change';
  /** The table's other messages: a new verdict here clears them, so one message shows. */
  readonly peers?: RowMessages;
}

let messageIds = 0;

/** A fresh id for a message element, for aria-describedby. */
export function messageId(prefix = 'field-message'): string {
  return `${prefix}-${++messageIds}`;
}

/**
 * The messages of a table of number fields: one in a row of its own under each row of fields
 * (hidden while empty, styles.css), so the words stand beside the field they are about even
 * in a long table; only the latest verdict shows.
 */
export class RowMessages {
  private readonly messages = new Set<HTMLElement>();

  /** A polite message in a row spanning `columns` cells, to follow a row of fields. */
  row(columns: number): { readonly row: HTMLTableRowElement; readonly message: HTMLElement } {
    const message = h('p', {
      id: messageId('row-message'),
      class: 'field-message',
      role: 'status',
      'aria-live': 'polite',
    });
    this.messages.add(message);
    const row = h('tr', { class: 'field-message-row' }, h('td', { colspan: columns }, message));
    return { row, message };
  }

  /** Empties every message but `keep` (a verdict in another row is the newer one). */
  quietExcept(keep?: HTMLElement): void {
    for (const m of this.messages) if (m !== keep && m.textContent) m.textContent = '';
  }

  /** Forgets every message (the table's rows are built again). */
  clear(): void {
    this.messages.clear();
  }
}

export function bindNumberField(
  input: HTMLInputElement,
  options: NumberFieldOptions,
  disposer: Disposer,
): void {
  const { message } = options;
  if (!message.id) message.id = messageId();
  input.setAttribute('aria-describedby', message.id);
  const check = (): void => {
    const verdict = fieldVerdict(
      input.value,
      options.label(),
      options.current(),
      options.max,
      options.format,
    );
    options.peers?.quietExcept(message);
    const appears = verdict.message !== '' && message.textContent === '';
    message.textContent = verdict.message;
    // A field at the screen's foot would show its border and hide the reason under it.
    if (appears && message.getBoundingClientRect().bottom > window.innerHeight) {
      message.scrollIntoView({ block: 'nearest' });
    }
    if (verdict.invalid) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
    if (verdict.value !== undefined && verdict.value !== options.current()) {
      options.commit(verdict.value);
    }
  };
  disposer.listen(input, options.on ?? 'input', check);
  if ((options.on ?? 'input') === 'input') disposer.listen(input, 'change', check);
  disposer.listen(input, 'blur', () => {
    // The refusal stays readable beside the field; the field itself shows the value in use.
    input.removeAttribute('aria-invalid');
    options.restore();
  });
  disposer.listen(input, 'keydown', (e) => {
    if ((e as KeyboardEvent).key !== 'Escape') return;
    input.removeAttribute('aria-invalid');
    message.textContent = '';
    options.restore();
  });
}
