/**
 * What a page's code holds on to, counted from the outside: an init script
 * (`page.addInitScript(instrumentHeld)`) wraps the browser APIs that keep a
 * figure alive after it is gone — listeners on the page's own targets, animation
 * frames, timers, and Resize/Intersection observers — and `readHeld` reports
 * what is outstanding now.
 */
import type { Page } from '@playwright/test';

export interface Held {
  /** Net listener registrations on window, document, the page's own nodes and non-node targets. */
  readonly listeners: string[];
  /** Animation frame callbacks requested and neither run nor cancelled. */
  readonly frames: number;
  /** Animation frames ever requested (a loop shows as a count that keeps rising). */
  readonly framesRequested: number;
  /** Timeouts not yet run nor cleared, and intervals not cleared. */
  readonly timeouts: number;
  /** Where each pending timeout was set: its delay and the calling frames (for a failure's message). */
  readonly pendingTimeouts: string[];
  readonly intervals: number;
  /** Targets observed by some ResizeObserver or IntersectionObserver. */
  readonly resizeObserved: number;
  readonly intersectionObserved: number;
}

/** The init script. Runs in the page before any of its scripts; keep it self-contained. */
export function instrumentHeld(): void {
  const state = {
    listeners: new Set<string>(),
    frames: new Set<number>(),
    framesRequested: 0,
    // Each pending timeout's delay and stack: a leak is found by where it was set.
    timeouts: new Map<number, string>(),
    intervals: new Set<number>(),
    resize: 0,
    intersection: 0,
  };
  (window as unknown as { __held: typeof state }).__held = state;

  const ids = new WeakMap<object, number>();
  let nextId = 0;
  const idOf = (o: object): number => {
    if (!ids.has(o)) ids.set(o, ++nextId);
    return ids.get(o)!;
  };
  // Listeners inside a figure's shadow root die with it; these targets outlive a figure.
  const nameOf = (t: EventTarget): string | undefined => {
    if (t === window) return 'window';
    if (t === document) return 'document';
    if (t instanceof Node) return t.getRootNode() === document ? `node${idOf(t)}` : undefined;
    return `${t.constructor.name}${idOf(t)}`;
  };
  const capture = (o: unknown): boolean =>
    typeof o === 'boolean' ? o : Boolean((o as { capture?: boolean } | undefined)?.capture);
  const add = EventTarget.prototype.addEventListener;
  const remove = EventTarget.prototype.removeEventListener;
  EventTarget.prototype.addEventListener = function (type, fn, options) {
    const name = nameOf(this);
    const once = typeof options === 'object' && options !== null && options.once;
    if (name && fn && !once)
      state.listeners.add(`${name}:${type}:${idOf(fn as object)}:${capture(options)}`);
    return add.call(this, type, fn, options);
  };
  EventTarget.prototype.removeEventListener = function (type, fn, options) {
    const name = nameOf(this);
    if (name && fn)
      state.listeners.delete(`${name}:${type}:${idOf(fn as object)}:${capture(options)}`);
    return remove.call(this, type, fn, options);
  };

  const raf = window.requestAnimationFrame.bind(window);
  const caf = window.cancelAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) => {
    state.framesRequested++;
    const id = raf((time) => {
      state.frames.delete(id);
      cb(time);
    });
    state.frames.add(id);
    return id;
  };
  window.cancelAnimationFrame = (id) => {
    state.frames.delete(id);
    caf(id);
  };

  const setT = window.setTimeout.bind(window);
  const clearT = window.clearTimeout.bind(window);
  const setI = window.setInterval.bind(window);
  const clearI = window.clearInterval.bind(window);
  window.setTimeout = ((fn: TimerHandler, ms?: number, ...args: unknown[]) => {
    const id = setT(
      (...a: unknown[]) => {
        state.timeouts.delete(id);
        if (typeof fn === 'function') (fn as (...x: unknown[]) => void)(...a);
      },
      ms,
      ...args,
    );
    const stack = (new Error().stack ?? '')
      .split('\n')
      .slice(2, 6)
      .map((l) => l.trim());
    state.timeouts.set(id, `${ms ?? 0} ms ${stack.join(' < ')}`);
    return id;
  }) as typeof window.setTimeout;
  window.clearTimeout = (id) => {
    if (id !== undefined) state.timeouts.delete(id as number);
    clearT(id);
  };
  window.setInterval = ((fn: TimerHandler, ms?: number, ...args: unknown[]) => {
    const id = setI(fn, ms, ...args);
    state.intervals.add(id);
    return id;
  }) as typeof window.setInterval;
  window.clearInterval = (id) => {
    if (id !== undefined) state.intervals.delete(id as number);
    clearI(id);
  };

  // Each observer's targets, counted through the prototypes (the same for both kinds).
  const count = (proto: ResizeObserver | IntersectionObserver, key: 'resize' | 'intersection') => {
    const targets = new WeakMap<object, Set<Element>>();
    const of = (o: object): Set<Element> => {
      if (!targets.has(o)) targets.set(o, new Set());
      return targets.get(o)!;
    };
    const p = proto as unknown as Record<string, (...a: unknown[]) => void>;
    const observe = p.observe!;
    const unobserve = p.unobserve!;
    const disconnect = p.disconnect!;
    p.observe = function (this: object, target: unknown, ...rest: unknown[]) {
      const set = of(this);
      if (!set.has(target as Element)) state[key]++;
      set.add(target as Element);
      observe.call(this, target, ...rest);
    };
    p.unobserve = function (this: object, target: unknown) {
      if (of(this).delete(target as Element)) state[key]--;
      unobserve.call(this, target);
    };
    p.disconnect = function (this: object) {
      state[key] -= of(this).size;
      of(this).clear();
      disconnect.call(this);
    };
  };
  count(ResizeObserver.prototype, 'resize');
  count(IntersectionObserver.prototype, 'intersection');
}

export function readHeld(page: Page): Promise<Held> {
  return page.evaluate(() => {
    const s = (
      window as unknown as {
        __held: {
          listeners: Set<string>;
          frames: Set<number>;
          framesRequested: number;
          timeouts: Map<number, string>;
          intervals: Set<number>;
          resize: number;
          intersection: number;
        };
      }
    ).__held;
    return {
      listeners: [...s.listeners].sort(),
      frames: s.frames.size,
      framesRequested: s.framesRequested,
      timeouts: s.timeouts.size,
      pendingTimeouts: [...s.timeouts.values()],
      intervals: s.intervals.size,
      resizeObserved: s.resize,
      intersectionObserved: s.intersection,
    };
  });
}
