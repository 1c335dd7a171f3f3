/**
 * Undo and redo in the page: a scene's history (undoHistory.ts) over its store, the
 * gestures that make its steps, the Undo and Redo buttons beside Reset, and the keys.
 *
 * - A drag of a handle is one step, from press to release; a run of arrow-key presses on
 *   one handle is one step once the keys rest for BURST_PAUSE_MS. The plane says when
 *   (emitGesture); watchGestures hears it anywhere in the scene.
 * - Typing into a number field is one step when the field commits (Enter or leaving it),
 *   never one per keystroke; a slider's drag is one step when it is let go.
 * - Reset is one step; so is any other change of the tracked state (a basis switch, a
 *   continuity level), named by the scene's `describe`.
 * - t, play, zoom and pan are not in the history: they are how one looks at the state,
 *   not the state one built (as a drawing program's history leaves out its scroll bars).
 */
import type { Store } from './store';
import type { HistoryOptions, UndoHistory } from './undoHistory';
import { createUndoHistory } from './undoHistory';
import { appendChildren, h } from './dom';
import { TEXT_FIELD } from './undoKeys';

/** The event a plane sends from a handle: a drag begins or ends, or a key moved it. */
export const GESTURE_EVENT = 'curves-lab:gesture';

export interface GestureDetail {
  readonly phase: 'begin' | 'end' | 'step';
  /** The handle's name ("P4", "D3"). */
  readonly label: string;
}

export function emitGesture(from: Element, phase: GestureDetail['phase'], label: string): void {
  const detail: GestureDetail = { phase, label };
  from.dispatchEvent(new CustomEvent(GESTURE_EVENT, { bubbles: true, detail }));
}

/** What the store's history tracks, and how a tracked value goes back into the state. */
export interface StoreHistoryOptions<S, T> extends Omit<HistoryOptions<T>, 'read' | 'write'> {
  pick(state: S): T;
  put(state: S, value: T): S;
}

/** A history over one store: every frame of the store settles changes made outside gestures. */
export function storeHistory<S, T>(
  store: Store<S>,
  options: StoreHistoryOptions<S, T>,
): UndoHistory {
  const history = createUndoHistory<T>({
    ...options,
    read: () => options.pick(store.get()),
    write: (value) => store.set((s) => options.put(s, value)),
  });
  const unsubscribe = store.subscribe(() => history.settle());
  return { ...history, destroy: () => (unsubscribe(), history.destroy()) };
}

/** The field's name in a step: its own for the history, or its label ("P1 x", "D3 y"). */
function fieldName(input: HTMLInputElement): string {
  const label =
    input.dataset.historyName ??
    input.getAttribute('aria-label') ??
    input.labels?.[0]?.textContent ??
    '';
  return label.trim() || 'a value';
}

/**
 * Listens in `root` for the gestures that make steps: the planes' handle gestures, and
 * typing into number fields or dragging sliders (one step when the field commits).
 */
export function watchGestures(root: HTMLElement, history: UndoHistory): () => void {
  const onGesture = (e: Event): void => {
    const { phase, label } = (e as CustomEvent<GestureDetail>).detail;
    const name = `move ${label}`;
    if (phase === 'begin') history.begin(name, `drag ${label}`);
    else if (phase === 'end') history.end();
    else history.burst(name, `keys ${label}`);
  };
  const fieldOf = (e: Event): HTMLInputElement | undefined => {
    const t = e.target;
    return t instanceof HTMLInputElement && (t.matches(TEXT_FIELD) || t.type === 'range')
      ? t
      : undefined;
  };
  const onInput = (e: Event): void => {
    const field = fieldOf(e);
    if (field) history.begin(`set ${fieldName(field)}`, `field ${fieldName(field)}`);
  };
  const onChange = (e: Event): void => {
    const field = fieldOf(e);
    if (!field) return;
    const value = field.value.trim();
    const name = fieldName(field);
    // The field's own listener (at the target) has committed the value by now.
    const label = value && value.length <= 12 ? `set ${name} to ${value}` : `set ${name}`;
    history.end(label, `field ${name}`);
  };
  // Typing that ends where it began fires no change: leaving the field still ends it.
  const onFocusOut = (e: Event): void => {
    const field = fieldOf(e);
    if (field) history.end(undefined, `field ${fieldName(field)}`);
  };
  root.addEventListener(GESTURE_EVENT, onGesture);
  // The gesture opens before the field's own listener commits the first keystroke…
  root.addEventListener('input', onInput, true);
  // …and closes after the field's own listener committed on change.
  root.addEventListener('change', onChange);
  root.addEventListener('focusout', onFocusOut);
  return () => {
    root.removeEventListener(GESTURE_EVENT, onGesture);
    root.removeEventListener('input', onInput, true);
    root.removeEventListener('change', onChange);
    root.removeEventListener('focusout', onFocusOut);
  };
}

const SVG = 'http://www.w3.org/2000/svg';

/** A curved arrow (mirrored for redo), drawn in the text colour. */
function arrowIcon(mirror: boolean): SVGSVGElement {
  const svg = document.createElementNS(SVG, 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('aria-hidden', 'true');
  svg.setAttribute('class', 'history-icon');
  const path = document.createElementNS(SVG, 'path');
  path.setAttribute('d', 'M5.5 3 2 6.5 5.5 10 M2.5 6.5h7a4 4 0 0 1 0 8H7');
  if (mirror) path.setAttribute('transform', 'matrix(-1 0 0 1 16 0)');
  appendChildren(svg, path);
  return svg;
}

const MAC = typeof navigator !== 'undefined' && /Mac|iPhone|iPad/.test(navigator.userAgent);
const KEYS = MAC ? { undo: '⌘Z', redo: '⇧⌘Z' } : { undo: 'Ctrl+Z', redo: 'Ctrl+Shift+Z' };

export interface HistoryControls {
  /** Undo, Redo (and Reset, when given), kept together at the toolbar's end. */
  readonly element: HTMLElement;
  destroy(): void;
}

/**
 * The Undo and Redo buttons, named by the step they would take ("Undo: move P4"), and a
 * polite status that says what was undone. Nothing to undo leaves the button in the tab
 * order, marked aria-disabled, so the focus stays put after the last undo.
 */
export function createHistoryControls(
  history: UndoHistory,
  reset?: { onReset(): void },
): HistoryControls {
  const button = (action: 'undo' | 'redo'): HTMLButtonElement =>
    h(
      'button',
      { type: 'button', class: `chip history-button ${action}` },
      arrowIcon(action === 'redo'),
      h('span', { class: 'history-text', text: action === 'undo' ? 'Undo' : 'Redo' }),
    );
  const undo = button('undo');
  const redo = button('redo');
  const status = h('span', { class: 'visually-hidden', role: 'status' });
  const element = h('div', { class: 'history-controls toolbar-end' }, undo, redo);
  if (reset) {
    const resetButton = h('button', { type: 'button', class: 'chip reset', text: 'Reset' });
    resetButton.addEventListener('click', () => history.record('reset', reset.onReset));
    appendChildren(element, resetButton);
  }
  appendChildren(element, status);

  const show = (): void => {
    for (const [b, label, verb, keys] of [
      [undo, history.undoLabel(), 'Undo', KEYS.undo],
      [redo, history.redoLabel(), 'Redo', KEYS.redo],
    ] as const) {
      b.setAttribute('aria-label', label ? `${verb}: ${label}` : verb);
      b.setAttribute('aria-disabled', String(!label));
      b.title = label ? `${verb}: ${label} (${keys})` : `Nothing to ${verb.toLowerCase()}`;
    }
  };
  const say = (text: string): void => {
    // The same words twice are still news: a trailing no-break space makes them a change.
    status.textContent = status.textContent === text ? `${text}\u00a0` : text;
  };
  const unsubscribe = history.subscribe((event) => {
    show();
    if (event.kind === 'undo') say(`Undone: ${event.label}.`);
    else if (event.kind === 'redo') say(`Redone: ${event.label}.`);
  });
  undo.addEventListener('click', () => history.undo());
  redo.addEventListener('click', () => history.redo());
  show();
  return { element, destroy: unsubscribe };
}
