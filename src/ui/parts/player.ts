/**
 * The one Play loop: a Play / Pause button that, while it plays, runs a parameter (t along a
 * curve, t along a chain, u round a circle) from 0 to its end at a steady rate, and round
 * again. Constant dt on purpose: a change of speed along the curve is felt, not smoothed.
 * A hidden tab pauses it rather than jumping when it returns.
 */
import { Disposer, h } from '../kit/dom';
import type { Store } from '../kit/store';

/** A state that can play. */
export interface Playable {
  readonly playing: boolean;
}

/** The parameter a control shows: where it is in a state, how to set it, and its end. */
export interface Parameter<S> {
  read(s: S): number;
  write(s: S, value: number): S;
  /** The largest value: 1 for one segment, n along a chain of n, 2π round a circle. */
  max(s: S): number;
}

export interface PlayOptions<S> extends Parameter<S> {
  /** Seconds for the value to grow by `unit` while playing. */
  readonly seconds: number;
  /** Default 1 (one segment); 2π for a whole turn. */
  readonly unit?: number;
  /** The button's name while paused: what Play will do. */
  readonly playLabel: string;
  /** Its name while playing (default "Pause the moving point"). */
  readonly pauseLabel?: string;
}

export interface Player {
  readonly button: HTMLButtonElement;
  destroy(): void;
}

/** The longest step one frame may take (a stalled frame does not make the point jump). */
const MAX_FRAME_SECONDS = 0.1;

/** The value `dt` seconds later: round again past `max`, else kept to 4 decimals (short URLs). */
export function advance(
  value: number,
  dt: number,
  seconds: number,
  unit: number,
  max: number,
): number {
  const next = value + (dt / seconds) * unit;
  return next >= max ? next - max : Math.round(next * 1e4) / 1e4;
}

export function createPlayer<S extends Playable>(store: Store<S>, options: PlayOptions<S>): Player {
  const disposer = new Disposer();
  const unit = options.unit ?? 1;
  const button = h('button', { type: 'button', class: 'chip play', 'aria-pressed': 'false' });
  // Play at the end starts again from 0.
  disposer.listen(button, 'click', () =>
    store.set((s) => {
      const value = options.read(s);
      const from = !s.playing && value >= options.max(s) ? 0 : value;
      return { ...options.write(s, from), playing: !s.playing };
    }),
  );

  let frame = 0;
  let last = 0;
  const tick = (now: number): void => {
    frame = 0;
    const s = store.get();
    if (!s.playing) return;
    const dt = last ? Math.min(MAX_FRAME_SECONDS, (now - last) / 1000) : 0;
    last = now;
    store.set(
      options.write(s, advance(options.read(s), dt, options.seconds, unit, options.max(s))),
    );
    frame = requestAnimationFrame(tick);
  };

  let shown: boolean | undefined;
  const show = (s: S): void => {
    if (s.playing !== shown) {
      shown = s.playing;
      button.textContent = s.playing ? 'Pause' : 'Play';
      button.setAttribute('aria-pressed', String(s.playing));
      button.setAttribute(
        'aria-label',
        s.playing ? (options.pauseLabel ?? 'Pause the moving point') : options.playLabel,
      );
    }
    if (s.playing && !frame) {
      last = 0;
      frame = requestAnimationFrame(tick);
    }
  };
  show(store.get());
  disposer.add(store.subscribe((s) => show(s)));
  disposer.add(() => cancelAnimationFrame(frame));
  disposer.listen(document, 'visibilitychange', () => {
    if (document.hidden && store.get().playing) store.set((s) => ({ ...s, playing: false }));
  });
  return { button, destroy: () => disposer.dispose() };
}
