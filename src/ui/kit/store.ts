/**
 * One state per figure, many views. `set` records the new state and asks for
 * one animation frame; in that frame every subscriber renders from the latest
 * state, so a burst of pointer events costs one render, never one per event.
 */
export type Listener<S> = (state: S, previous: S) => void;

export interface Store<S> {
  get(): S;
  set(next: S | ((current: S) => S)): void;
  subscribe(listener: Listener<S>): () => void;
  /** Renders now if a frame is pending (tests, exports, the first paint). */
  flush(): void;
  destroy(): void;
}

/** Time of the input that caused the pending frame, for the bench's drag-update figure. */
export interface FrameProbe {
  onFlush?: (startedAt: number, endedAt: number) => void;
}

export const frameProbe: FrameProbe = {};

export function createStore<S>(initial: S): Store<S> {
  let state = initial;
  let rendered = initial;
  let frame = 0;
  let firstChangeAt = 0;
  let alive = true;
  const listeners = new Set<Listener<S>>();

  const flush = (): void => {
    if (frame) cancelAnimationFrame(frame);
    frame = 0;
    if (!alive) return;
    const previous = rendered;
    rendered = state;
    for (const listener of listeners) listener(state, previous);
    frameProbe.onFlush?.(firstChangeAt, performance.now());
  };

  return {
    get: () => state,
    set(next) {
      const value = typeof next === 'function' ? (next as (s: S) => S)(state) : next;
      if (Object.is(value, state)) return;
      state = value;
      if (!frame && alive) {
        firstChangeAt = performance.now();
        frame = requestAnimationFrame(flush);
      }
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
    flush,
    destroy() {
      alive = false;
      if (frame) cancelAnimationFrame(frame);
      frame = 0;
      listeners.clear();
    },
  };
}
