/**
 * The t control: a slider for a parameter, its value, and (for a state that plays) the Play
 * button. One control for every parameter a scene sweeps — t along a curve (0..1), t along a
 * chain (0..n), the Bernstein plot's t, u round the circle (0..2π); the keys of every one are
 * sliderKeys.ts's.
 */
import { formatDecimal } from '../../math';
import { appendChildren, Disposer, h } from '../kit/dom';
import { bindSliderKeys } from '../kit/sliderKeys';
import type { Store } from '../kit/store';
import type { Parameter, Playable, PlayOptions } from './player';
import { createPlayer } from './player';

export interface TControl {
  readonly element: HTMLElement;
  readonly slider: HTMLInputElement;
  readonly output: HTMLOutputElement;
  destroy(): void;
}

export interface ParameterOptions<S> extends Parameter<S> {
  /** The slider's id (default: a fresh `t-slider-N`). */
  readonly id?: string;
  /** The parameter's symbol, the slider's label: t (default) or u. */
  readonly symbol?: string;
  /** The control's class (default `control t-control`). */
  readonly className?: string;
  /** The value as the output shows it (default: formatDecimal). */
  format?(value: number): string;
}

/** Seconds for t to run from 0 to 1 while playing. */
const SWEEP_SECONDS = 4;

let idCounter = 0;

/** A slider, its label and its value, bound to one parameter of the store's state. */
export function createParameterControl<S>(store: Store<S>, options: ParameterOptions<S>): TControl {
  const disposer = new Disposer();
  const id = options.id ?? `t-slider-${++idCounter}`;
  const slider = h('input', { id, type: 'range', min: 0, step: 0.001, class: 't-slider' });
  const output = h('output', { for: id, class: 't-value' });
  const element = h(
    'div',
    { class: options.className ?? 'control t-control' },
    h('label', { for: id, class: 'control-label' }, h('i', { text: options.symbol ?? 't' })),
    slider,
    output,
  );
  disposer.listen(slider, 'input', () => {
    const value = Number(slider.value);
    if (Number.isFinite(value)) store.set((s) => options.write(s, value));
  });
  bindSliderKeys(slider, disposer);

  // What the control shows now: a drag changes neither, and then costs no DOM write.
  let shownValue: number | undefined;
  const show = (s: S): void => {
    const max = String(options.max(s));
    if (slider.max !== max) {
      slider.max = max;
      shownValue = undefined;
    }
    const value = options.read(s);
    if (value === shownValue) return;
    shownValue = value;
    const text = String(value);
    if (slider.value !== text) slider.value = text;
    output.textContent = (options.format ?? formatDecimal)(value);
  };
  show(store.get());
  disposer.add(store.subscribe((s) => show(s)));
  return {
    element,
    slider,
    output,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}

/** The slider with Play beside it; moving the slider stops the play. */
export function createPlayControl<S extends Playable>(
  store: Store<S>,
  options: ParameterOptions<S> & PlayOptions<S>,
): TControl {
  const control = createParameterControl(store, {
    ...options,
    write: (s, value) => ({ ...options.write(s, value), playing: false }),
  });
  const player = createPlayer(store, options);
  appendChildren(control.element, player.button);
  return {
    ...control,
    destroy() {
      player.destroy();
      control.destroy();
    },
  };
}

/** Any figure state with a parameter t in [0, 1] and a playing flag: the lab's curve, the cubic scene, …. */
export interface PlayableT extends Playable {
  readonly t: number;
}

/** t along one curve segment, 0 to 1, with Play. */
export function createTControl<S extends PlayableT>(store: Store<S>): TControl {
  return createPlayControl(store, {
    read: (s) => s.t,
    write: (s, t) => ({ ...s, t }),
    max: () => 1,
    seconds: SWEEP_SECONDS,
    playLabel: 'Play: move the point along the curve',
  });
}
