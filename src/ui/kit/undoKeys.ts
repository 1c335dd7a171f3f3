/**
 * The undo keys, on their own so the app shell (and the contents page, which has no
 * scene) loads only this, not the history and its buttons.
 */

/** Fields whose own text undo (the browser's) must keep Ctrl+Z. */
export const TEXT_FIELD =
  'input:not([type]), input[type="text"], input[type="search"], input[type="number"], textarea, [contenteditable]:not([contenteditable="false"])';

/**
 * Ctrl+Z / Cmd+Z undoes, Ctrl+Shift+Z / Cmd+Shift+Z / Ctrl+Y redoes — except in a text
 * field, where the browser undoes the typing, and in a dialog.
 */
export function undoShortcut(ev: KeyboardEvent): 'undo' | 'redo' | undefined {
  if (ev.defaultPrevented || ev.altKey || !(ev.ctrlKey || ev.metaKey)) return undefined;
  // A layout without Latin letters still has the keys where Z and Y sit on a QWERTY one.
  const key = /^[a-z]$/i.test(ev.key)
    ? ev.key.toLowerCase()
    : ({ KeyZ: 'z', KeyY: 'y' } as Record<string, string>)[ev.code];
  const action =
    key === 'z' ? (ev.shiftKey ? 'redo' : 'undo') : key === 'y' && ev.ctrlKey ? 'redo' : undefined;
  if (!action) return undefined;
  const target = ev.composedPath()[0];
  if (target instanceof Element && target.closest(`${TEXT_FIELD}, dialog`)) return undefined;
  return action;
}
