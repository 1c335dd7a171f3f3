/**
 * Scrubbing t on a plot: a drag on the plot's stage puts t under the pointer,
 * and the keys of every t control (sliderKeys.ts: arrows, Page Up / Page Down, Home, End)
 * move it from the plot's focusable cursor. Shared by every plot with a t: the blending plot
 * (t in [0, 1]), the continuity scene's derivative plots (t in [0, n] along a chain) and the
 * Bernstein plot.
 */
import type { Disposer } from '../kit/dom';
import { h } from '../kit/dom';
import { moveValue, sliderMove } from '../kit/sliderKeys';

export interface PlotScrubOptions {
  /** The plot's stage, which takes the pointer. */
  readonly stage: HTMLElement;
  /** The focusable slider on the plot, which takes the keys. */
  readonly cursor: HTMLElement;
  /** The t under a pointer `x` CSS px from the stage's left edge (not yet clamped). */
  tAt(x: number): number;
  /** The largest t: 1 for one segment, n for a chain of n. */
  tMax(): number;
  /** Applies a new t computed from the current one (and stops any playing). */
  setT(next: (t: number) => number): void;
}

export interface PlotScrub {
  /** True while a pointer drags t (a plot's hover waits for it to end). */
  dragging(): boolean;
}

export function scrubT(disposer: Disposer, options: PlotScrubOptions): PlotScrub {
  const { stage, cursor } = options;
  const fit = (t: number): number =>
    Math.min(options.tMax(), Math.max(0, Math.round(t * 1000) / 1000));

  let dragging = -1;
  let rectLeft = 0;
  const setFromX = (clientX: number): void => {
    const t = fit(options.tAt(clientX - rectLeft));
    options.setT(() => t);
  };
  disposer.listen(stage, 'pointerdown', (e) => {
    const ev = e as PointerEvent;
    if (ev.button !== 0) return;
    dragging = ev.pointerId;
    stage.setPointerCapture(ev.pointerId);
    rectLeft = stage.getBoundingClientRect().left;
    cursor.focus({ preventScroll: true });
    setFromX(ev.clientX);
  });
  disposer.listen(stage, 'pointermove', (e) => {
    const ev = e as PointerEvent;
    if (ev.pointerId === dragging) setFromX(ev.clientX);
  });
  const stop = (e: Event): void => {
    if ((e as PointerEvent).pointerId === dragging) dragging = -1;
  };
  disposer.listen(stage, 'pointerup', stop);
  disposer.listen(stage, 'pointercancel', stop);
  disposer.listen(stage, 'lostpointercapture', stop);
  disposer.listen(cursor, 'keydown', (e) => {
    const move = sliderMove(e as KeyboardEvent);
    if (!move) return;
    e.preventDefault();
    options.setT((t) => moveValue(move, t, 0, options.tMax()));
  });
  return { dragging: () => dragging !== -1 };
}

/**
 * A plot's focusable t cursor, the slider the keys move (its place and value are the plot's to
 * set): t from 0 to `max`, or to a maximum set later (a chain's length) when `max` is undefined.
 */
export function plotCursor(label: string, max?: number): HTMLElement {
  return h('div', {
    class: 'plot-slider',
    role: 'slider',
    tabindex: 0,
    'aria-valuemin': 0,
    ...(max === undefined ? {} : { 'aria-valuemax': max }),
    'aria-label': label,
  });
}

/** Writes t and what the plot reads at t into its cursor, for screen readers. */
export function showCursorValue(cursor: HTMLElement, now: string, text: string): void {
  cursor.setAttribute('aria-valuenow', now);
  cursor.setAttribute('aria-valuetext', text);
}
