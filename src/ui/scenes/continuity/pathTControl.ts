/**
 * t along the whole path (0 to n) with Play: the point moves at constant dt, one segment every
 * SECONDS_PER_SEGMENT seconds, so a change of speed at a joint is felt as a lurch. The speed
 * |Q'(t)| reads beside it.
 */
import { formatDecimal } from '../../../math';
import { Disposer, h } from '../../kit/dom';
import { bindSliderKeys } from '../../kit/sliderKeys';
import type { Store } from '../../kit/store';
import type { ChainCurves } from './chainCurves';
import type { ChainState } from './chainState';
import { locate } from './chainState';

export const SECONDS_PER_SEGMENT = 2.5;

export interface PathTControl {
  readonly element: HTMLElement;
  show(s: ChainState): void;
  destroy(): void;
}

const velocity = new Float64Array(2);

export function createPathTControl(store: Store<ChainState>, curves: ChainCurves): PathTControl {
  const disposer = new Disposer();
  const slider = h('input', {
    id: 'continuity-t',
    type: 'range',
    min: 0,
    step: 0.001,
    class: 't-slider',
  });
  const output = h('output', { for: 'continuity-t', class: 't-value' });
  const play = h('button', { type: 'button', class: 'chip play', 'aria-pressed': 'false' });
  const speed = h('output', { class: 'speed-value', 'aria-live': 'off' });
  const element = h(
    'div',
    { class: 'control t-control continuity-t-control' },
    h('label', { for: 'continuity-t', class: 'control-label' }, h('i', { text: 't' })),
    slider,
    output,
    play,
    h(
      'span',
      { class: 'speed' },
      h('span', { class: 'speed-label', text: 'speed |Q′(t)| =' }),
      speed,
    ),
  );

  disposer.listen(slider, 'input', () => {
    const t = Number(slider.value);
    if (Number.isFinite(t)) store.set((s) => ({ ...s, t, playing: false }));
  });
  bindSliderKeys(slider, disposer);
  disposer.listen(play, 'click', () =>
    store.set((s) => ({
      ...s,
      playing: !s.playing,
      t: !s.playing && s.t >= s.segments.length ? 0 : s.t,
    })),
  );

  let frame = 0;
  let last = 0;
  const tick = (now: number): void => {
    frame = 0;
    const s = store.get();
    if (!s.playing) return;
    const dt = last ? Math.min(0.1, (now - last) / 1000) : 0;
    last = now;
    const n = s.segments.length;
    // Constant dt: t advances by the same amount every second, whatever the curve does.
    const t = s.t + dt / SECONDS_PER_SEGMENT;
    store.set({ ...s, t: t >= n ? t - n : Math.round(t * 1e4) / 1e4 });
    frame = requestAnimationFrame(tick);
  };
  disposer.add(() => cancelAnimationFrame(frame));
  disposer.listen(document, 'visibilitychange', () => {
    if (document.hidden && store.get().playing) store.set((s) => ({ ...s, playing: false }));
  });

  function show(s: ChainState): void {
    const n = s.segments.length;
    const max = String(n);
    if (slider.max !== max) slider.max = max;
    const text = String(s.t);
    if (slider.value !== text) slider.value = text;
    output.textContent = formatDecimal(s.t);
    const playText = s.playing ? 'Pause' : 'Play';
    if (play.textContent !== playText) {
      play.textContent = playText;
      play.setAttribute('aria-pressed', String(s.playing));
      play.setAttribute(
        'aria-label',
        s.playing ? 'Pause the moving point' : 'Play: move the point along the path at constant dt',
      );
    }
    if (curves.count > 0) {
      const { segment, u } = locate(s.t, n);
      curves.at(segment, u, 1, velocity);
      speed.textContent = formatDecimal(Math.hypot(velocity[0]!, velocity[1]!));
    }
    if (s.playing && !frame) {
      last = 0;
      frame = requestAnimationFrame(tick);
    }
  }

  return {
    element,
    show,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
