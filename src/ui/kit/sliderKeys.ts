/**
 * The keys of every t control, in one place: the range sliders (t, the continuity path's t,
 * the Bernstein t, the representations' u) and the focusable cursors on the plots. A native
 * range input steps by its `step` (0.001: a hundred presses to cross a tenth) and leaves
 * Page Up / Page Down to the page, where the lecture navigation took them for a scene change.
 *
 * Arrows 0.01 (Shift 0.1, Alt 0.001), Page Up / Page Down 0.1, Home / End the ends.
 */
import type { Disposer } from './dom';

/** t steps: the fine grid a slider drag lands on, and the key steps. */
export const T_STEP = { fine: 0.001, arrow: 0.01, large: 0.1 } as const;

const ROUND = 1 / T_STEP.fine;

type KeyPress = Pick<KeyboardEvent, 'key' | 'shiftKey' | 'altKey' | 'ctrlKey' | 'metaKey'>;

/** What a key does to a slider's value: a step, or one of the ends; undefined if not a slider key. */
export type SliderMove = { readonly by: number } | { readonly to: 'min' | 'max' };

export function sliderMove(key: KeyPress): SliderMove | undefined {
  // Ctrl and Cmd combinations stay the browser's and the app's (Ctrl+Z, zoom, …).
  if (key.ctrlKey || key.metaKey) return undefined;
  if (key.key === 'Home') return { to: 'min' };
  if (key.key === 'End') return { to: 'max' };
  const arrow = key.shiftKey ? T_STEP.large : key.altKey ? T_STEP.fine : T_STEP.arrow;
  const by: number | undefined = {
    ArrowLeft: -arrow,
    ArrowDown: -arrow,
    ArrowRight: arrow,
    ArrowUp: arrow,
    PageDown: -T_STEP.large,
    PageUp: T_STEP.large,
  }[key.key];
  return by === undefined ? undefined : { by };
}

/** The value after `move`, within [min, max], on the 0.001 grid. */
export function moveValue(move: SliderMove, value: number, min: number, max: number): number {
  if ('to' in move) return move.to === 'min' ? min : max;
  const from = Number.isFinite(value) ? value : min;
  return Math.min(max, Math.max(min, Math.round((from + move.by) * ROUND) / ROUND));
}

/**
 * Gives a range input the keys above. The new value goes through the input's own `input`
 * event, so the slider's listener (and nothing else) turns it into state, as for a drag.
 */
export function bindSliderKeys(slider: HTMLInputElement, disposer: Disposer): void {
  disposer.listen(slider, 'keydown', (ev) => {
    const move = sliderMove(ev);
    if (!move) return;
    // Handled here: neither the browser's own step nor the lecture navigation sees it.
    ev.preventDefault();
    const from = Number(slider.value);
    const to = moveValue(move, from, Number(slider.min), Number(slider.max));
    if (to === from) return;
    slider.value = String(to);
    slider.dispatchEvent(new Event('input', { bubbles: true }));
  });
}
