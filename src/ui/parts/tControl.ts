/** The t control: a slider 0..1, its value, and play/pause to sweep t along the curve. */
import { formatDecimal } from '../../math';
import { Disposer, h } from '../kit/dom';
import { bindSliderKeys } from '../kit/sliderKeys';
import type { Store } from '../kit/store';

export interface TControl {
  readonly element: HTMLElement;
  destroy(): void;
}

/** Seconds for t to run from 0 to 1 while playing. */
const SWEEP_SECONDS = 4;

let idCounter = 0;

/** Any figure state with a parameter t and a playing flag: the lab's curve, the cubic scene, …. */
export interface PlayableT {
  readonly t: number;
  readonly playing: boolean;
}

export function createTControl<S extends PlayableT>(store: Store<S>): TControl {
  const disposer = new Disposer();
  const id = `t-slider-${++idCounter}`;
  const slider = h('input', { id, type: 'range', min: 0, max: 1, step: 0.001, class: 't-slider' });
  const output = h('output', { for: id, class: 't-value' });
  const play = h('button', { type: 'button', class: 'chip play', 'aria-pressed': 'false' });
  const element = h(
    'div',
    { class: 'control t-control' },
    h('label', { for: id, class: 'control-label' }, h('i', { text: 't' })),
    slider,
    output,
    play,
  );

  disposer.listen(slider, 'input', () => {
    const t = Number(slider.value);
    if (Number.isFinite(t)) store.set((s) => ({ ...s, t, playing: false }));
  });
  bindSliderKeys(slider, disposer);
  disposer.listen(play, 'click', () =>
    store.set((s) => ({ ...s, playing: !s.playing, t: !s.playing && s.t >= 1 ? 0 : s.t })),
  );

  let frame = 0;
  let last = 0;
  const tick = (now: number): void => {
    frame = 0;
    const s = store.get();
    if (!s.playing) return;
    const dt = last ? Math.min(0.1, (now - last) / 1000) : 0;
    last = now;
    const t = s.t + dt / SWEEP_SECONDS;
    store.set({ ...s, t: t >= 1 ? t - 1 : Math.round(t * 1e4) / 1e4 });
    frame = requestAnimationFrame(tick);
  };

  // What the control shows now: a drag changes neither, and then costs no DOM write.
  let shownT: number | undefined;
  let shownPlaying: boolean | undefined;

  function show(s: S): void {
    if (s.t !== shownT) {
      shownT = s.t;
      const text = String(s.t);
      if (slider.value !== text) slider.value = text;
      output.textContent = formatDecimal(s.t);
    }
    if (s.playing !== shownPlaying) {
      shownPlaying = s.playing;
      play.textContent = s.playing ? 'Pause' : 'Play';
      play.setAttribute('aria-pressed', String(s.playing));
      play.setAttribute(
        'aria-label',
        s.playing ? 'Pause the moving point' : 'Play: move the point along the curve',
      );
    }
    if (s.playing && !frame) {
      last = 0;
      frame = requestAnimationFrame(tick);
    }
  }
  show(store.get());
  disposer.add(store.subscribe((s) => show(s)));
  disposer.add(() => cancelAnimationFrame(frame));
  // A hidden tab stops the sweep rather than jumping when it returns.
  disposer.listen(document, 'visibilitychange', () => {
    if (document.hidden && store.get().playing) store.set((s) => ({ ...s, playing: false }));
  });

  return {
    element,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
