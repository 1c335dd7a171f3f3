/**
 * One text field holding a number, with the app's one refusal behaviour (fieldVerdict):
 * a refused entry marks the field aria-invalid, says why in the message beside it (linked by
 * aria-describedby) and keeps the last good value; a clamped one says so; leaving the field
 * or pressing Escape shows the value in use again.
 */
import type { Disposer } from '../kit/dom';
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
}

let messageIds = 0;

/** A fresh id for a message element, for aria-describedby. */
export function messageId(prefix = 'field-message'): string {
  return `${prefix}-${++messageIds}`;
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
    message.textContent = verdict.message;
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
