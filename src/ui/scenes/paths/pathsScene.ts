/**
 * The movement-paths scene's body: the frame and its controls (Play, the ride's time, what is
 * shown), the path in the 3D view, the speed panel and the Frenet panel, and the URL.
 */
import { formatDecimal } from '../../../math';
import type { Disposer } from '../../kit/dom';
import { appendChildren, h } from '../../kit/dom';
import type { SceneBuilt, SceneKit } from '../../kit/scene';
import { bindSliderKeys } from '../../kit/sliderKeys';
import type { Store } from '../../kit/store';
import { onScreen, texParagraph } from '../../kit/texText';
import { createPlayer } from '../../parts/player';
import { createFramePanel } from './framePanel';
import { createPathFigure } from './pathFigure';
import type { PathsState } from './pathState';
import { pathOf } from './pathState';
import { RIDE_SECONDS } from './ride';
import { createSpeedPanel } from './speedPanel';

/** Play and the ride's time, in seconds of the loop. */
function createTimeControl(store: Store<PathsState>, disposer: Disposer) {
  const slider = h('input', {
    id: 'paths-time',
    type: 'range',
    min: 0,
    max: 1,
    step: 0.001,
    class: 't-slider',
    'aria-valuetext': '',
  });
  const output = h('output', { for: 'paths-time', class: 't-value paths-time-value' });
  // The one Play loop (parts/player.ts): one loop of the ride per RIDE_SECONDS, round and round.
  const player = createPlayer(store, {
    read: (s) => s.at,
    write: (s, at) => ({ ...s, at }),
    max: () => 1,
    seconds: RIDE_SECONDS,
    playLabel: 'Play: ride the path',
    pauseLabel: 'Pause the ride',
  });
  disposer.add(() => player.destroy());
  disposer.listen(slider, 'input', () => {
    const at = Number(slider.value);
    if (Number.isFinite(at)) store.set((s) => ({ ...s, at, playing: false }));
  });
  bindSliderKeys(slider, disposer);
  const element = h(
    'div',
    { class: 'control t-control' },
    player.button,
    h('label', { for: 'paths-time', class: 'control-label', text: 'Time' }),
    slider,
    output,
  );
  let shown: number | undefined;
  const show = (s: PathsState): void => {
    if (s.at !== shown) {
      shown = s.at;
      const seconds = `${formatDecimal(s.at * RIDE_SECONDS)} s of ${RIDE_SECONDS} s`;
      if (slider.value !== String(s.at)) slider.value = String(s.at);
      slider.setAttribute('aria-valuetext', seconds);
      output.textContent = `${(s.at * RIDE_SECONDS).toFixed(1)} s`;
      // The time as held (the slider rounds it to its step), for tests and authors.
      output.dataset.at = String(s.at);
    }
  };
  return { element, show };
}

/** A check box bound to one of the state's toggles. */
function toggle(
  store: Store<PathsState>,
  disposer: Disposer,
  text: string,
  key: 'showSteps' | 'showFrame',
) {
  const input = h('input', { type: 'checkbox' });
  disposer.listen(input, 'change', () => store.set((s) => ({ ...s, [key]: input.checked })));
  const label = h('label', { class: 'check' }, input, ` ${text}`);
  return { label, show: (s: PathsState) => (input.checked = s[key]) };
}

/** The rule that keeps the path C1, in the lecture's numbering. */
function c1Panel(): HTMLElement {
  return h(
    'section',
    { class: 'part paths-why' },
    h('h2', { class: 'part-title', text: 'C1 at every joint' }),
    texParagraph([
      'Number the control points along the loop as the lecture does: $P_1 \\dots P_4$, then $P_4 \\dots P_7$, …. Each joint keeps its two handles mirrored through it, $P_5 = 2P_4 - P_3$, so the velocities meet: $3(P_4 - P_3) = 3(P_5 - P_4)$.',
      onScreen(
        ' Drag a joint and its handles come along; drag a handle and its mirror follows.',
        ' A joint carries its handles along; a handle, its mirror.',
      ),
    ]),
  );
}

export function buildPaths(kit: SceneKit<PathsState>): SceneBuilt {
  const { store, disposer, theme, frame } = kit;
  const figure = kit.own(
    createPathFigure(store, theme, (on) => store.set((s) => ({ ...s, threeViews: on }))),
  );
  const speed = kit.own(createSpeedPanel(theme));
  frame.element.classList.add('paths-scene');
  const time = createTimeControl(store, disposer);
  const steps = toggle(store, disposer, 'Equal steps', 'showSteps');
  const frenet = toggle(store, disposer, 'Frenet frame', 'showFrame');
  kit.controls(time.element, steps.label, frenet.label);
  const framePanel = createFramePanel();
  const side = h('div', { class: 'paths-side' }, speed.element, framePanel.element, c1Panel());
  appendChildren(frame.body, h('div', { class: 'paths-grid' }, figure.element, side));

  const sync = (s: PathsState): void => {
    const glyphs = figure.glyphs();
    // The speed plot first: its canvas writes text when its axis is refitted, and a canvas's
    // font set after the views have moved their buttons restyles the page from the script.
    speed.show(pathOf(s.joints), s.at, glyphs);
    figure.render();
    framePanel.element.hidden = !s.showFrame;
    if (s.showFrame) framePanel.show(glyphs.find((g) => g.mode === 'constant-speed')?.sample.frame);
    time.show(s);
    steps.show(s);
    frenet.show(s);
    if (figure.view.threeViews() !== s.threeViews) figure.view.setThreeViews(s.threeViews);
  };
  sync(store.get());
  disposer.add(store.subscribe((s) => sync(s)));
  return { fit: () => figure.view.fit() };
}
