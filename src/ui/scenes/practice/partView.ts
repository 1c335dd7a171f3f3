/** What the exercise view needs of each part's view: its element, what was given, the marks. */
import type { PartResponse, PartVerdict } from '../../../practice';
import type { Disposer } from '../../kit/dom';
import { clearChildren, h, setChildren } from '../../kit/dom';

export interface PartView {
  readonly id: string;
  readonly element: HTMLElement;
  /** What the student has given so far (undefined: nothing yet). */
  response(): PartResponse | undefined;
  /** Shows a check's verdict on every cell or choice; undefined clears the marks. */
  show(verdict: PartVerdict | undefined): void;
  /** The first control, to focus when the part opens. */
  first(): HTMLElement | undefined;
  destroy(): void;
}

export interface PartCallbacks {
  /** Something was typed, chosen or moved (the answers are kept, stale marks go). */
  onEdit(): void;
  /** Enter in a field: check. */
  onSubmit(): void;
}

let ids = 0;
/** A fresh id within the page (a page may embed several exercises). */
export const freshId = (what: string): string => `practice-${what}-${++ids}`;

/** The line under a part that says, in words and with a mark, how it stands after a check. */
export function verdictLine(): HTMLParagraphElement {
  return h('p', { class: 'part-verdict', id: freshId('verdict') });
}

/** Writes a verdict line: ✓ right, ✗ not right, or … still open, always with words. */
export function writeVerdict(
  line: HTMLElement,
  status: 'right' | 'wrong' | 'incomplete' | undefined,
  words: string,
): void {
  if (status === undefined) {
    clearChildren(line);
    delete line.dataset.status;
    return;
  }
  line.dataset.status = status;
  const mark = status === 'right' ? '✓' : status === 'wrong' ? '✗' : '…';
  setChildren(
    line,
    h('span', { class: 'verdict-mark', 'aria-hidden': 'true', text: mark }),
    ` ${words}`,
  );
}

/** "P12 x, P23 y and 2 more". */
export function listLabels(labels: readonly string[], max = 4): string {
  if (labels.length <= max) {
    return labels.length <= 1
      ? (labels[0] ?? '')
      : `${labels.slice(0, -1).join(', ')} and ${labels.at(-1)}`;
  }
  return `${labels.slice(0, max).join(', ')} and ${labels.length - max} more`;
}

/** Enter in a field checks the exercise (keyboard first: type, Enter, read the marks). */
export function checkOnEnter(
  disposer: Disposer,
  input: HTMLElement,
  callbacks: PartCallbacks,
): void {
  disposer.listen(input, 'keydown', (e) => {
    if ((e as KeyboardEvent).key !== 'Enter') return;
    e.preventDefault();
    callbacks.onSubmit();
  });
}
