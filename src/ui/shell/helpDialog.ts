/** The keyboard help, opened with `?`: every shortcut the lecture hall needs. */
import { h } from '../kit/dom';

const SHORTCUTS: readonly (readonly [string, string])[] = [
  ['→  or  Page Down', 'next scene (presentation clickers send Page Down)'],
  ['←  or  Page Up', 'previous scene'],
  ['F', 'full screen on and off'],
  ['P', 'projector mode: large type, thick strokes'],
  ['Tab', 'move between controls and control points, in order'],
  ['Arrow keys on a point', 'move it (Shift: larger steps, Alt: finer steps)'],
  [
    'In a 3D view',
    'arrows on a point: along the two axes nearest the screen’s right and up; Page Up / Page Down: along the third; Shift-drag a point: up and down (z); arrows on the view itself: turn it, + and −: zoom, 0: the standard view',
  ],
  [
    'On a t slider',
    'arrows: t by 0.01 (Shift: 0.1, Alt: 0.001); Page Up / Page Down: by 0.1 (not a scene); Home / End: the ends',
  ],
  ['Esc', 'release the point (during a drag: put it back)'],
  ['Ctrl+Z  (Mac: ⌘Z)', 'undo the last move, typed value or reset (not in a text field)'],
  ['Ctrl+Shift+Z  or  Ctrl+Y', 'redo (Mac: ⇧⌘Z)'],
  ['?', 'this help'],
];

export function createHelpDialog(): { element: HTMLDialogElement; open(): void } {
  const close = h('button', { type: 'button', class: 'chip', text: 'Close' });
  const list = h(
    'dl',
    { class: 'shortcuts' },
    ...SHORTCUTS.flatMap(([key, what]) => [
      h('dt', {}, h('kbd', { text: key })),
      h('dd', { text: what }),
    ]),
  );
  const element = h(
    'dialog',
    { class: 'help-dialog', 'aria-labelledby': 'help-title' },
    h('h2', { id: 'help-title', text: 'Keyboard' }),
    list,
    h('div', { class: 'dialog-actions' }, close),
  );
  close.addEventListener('click', () => element.close());
  element.addEventListener('click', (e) => {
    if (e.target === element) element.close();
  });
  return {
    element,
    open() {
      if (!element.open) element.showModal();
    },
  };
}
