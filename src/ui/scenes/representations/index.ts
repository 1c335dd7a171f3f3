/**
 * Scene `representations`: one curve that is not a function — a circle of radius 2 — in the
 * slide's three forms side by side. Explicit y = f(x) fails the vertical-line test (the line
 * x = c meets it twice); implicit f(x, y) = 0 is a level set, found by the sign of f on a grid;
 * parametric (f(u), g(u)) is traced by a point as u runs.
 */
import './representations.css';
import type { Vec2 } from '../../../math';
import { formatDecimal, formatPrecise, formatShowingSign } from '../../../math';
import {
  drawExplicitView,
  drawImplicitView,
  drawParametricView,
  formColors,
} from '../../../render/pictures/curveForms';
import type {
  ExplicitView,
  FormColors,
  ImplicitView,
  ParametricView,
} from '../../../render/pictures/curveForms';
import { colorTex } from '../../../tex/matrixTex';
import { Disposer, h } from '../../kit/dom';
import { renderTex } from '../../kit/katexView';
import { bindNumberField } from '../../parts/numberField';
import type { Plane, PlaneHandle } from '../../parts/plane';
import { createPlane } from '../../parts/plane';
import type { RepresentationsState } from './circle';
import {
  C_LIMIT,
  EXPLICIT_HALVES,
  TAU,
  defaultRepresentationsState,
  explicitValues,
  implicitValue,
  parameterOf,
  parametricPoint,
  parseRepresentationsParams,
  representationsParams,
} from './circle';
import type { Scene } from '../../kit/scene';
import { addControl, createSceneFrame } from '../../kit/sceneFrame';
import { onSettingsChange, theme } from '../../kit/settings';
import { bindSliderKeys } from '../../kit/sliderKeys';
import { createStore } from '../../kit/store';
import { storeHistory } from '../../kit/undo';
import { texParagraph } from '../../kit/texText';
import { keyboardScrollable } from '../../kit/scrollable';

const colors = (): FormColors => formColors(theme());

/** Seconds for u to run once round the circle while playing. */
const SWEEP_SECONDS = 6;

/** Every view frames the same square around the circle, so the three pictures line up. */
const FRAME: readonly Vec2[] = [
  [-2.7, -2.7],
  [2.7, 2.7],
];
/** Where the vertical line's handle sits: just below the circle. */
const LINE_HANDLE_Y = -2.35;

const fmt = formatDecimal;
const fmtPair = (p: Vec2): string => `(${fmt(p[0])}, ${fmt(p[1])})`;
// What a sentence compares is printed as exactly as it is held (the URL's and a drag's six
// decimals), and a value compared with 0 with the digits that show its sign: never "x = 2
// meets the circle at 0 points" for x = 2.0001, nor "f = 0 > 0".
const exact = (x: number): string => formatPrecise(x);
const exactPair = (p: Vec2): string => `(${exact(p[0])}, ${exact(p[1])})`;
const signed = formatShowingSign;
const round3 = (x: number): number => Math.round(x * 1000) / 1000 || 0;

/** What each of the three pictures shows of the state. */
const explicitView = (s: RepresentationsState): ExplicitView => ({
  halves: EXPLICIT_HALVES,
  c: s.c,
  ys: explicitValues(s.c),
  handleY: LINE_HANDLE_Y,
});
const implicitView = (s: RepresentationsState): ImplicitView => ({
  f: implicitValue,
  probe: s.probe,
});
const parametricView = (s: RepresentationsState): ParametricView => ({
  point: parametricPoint,
  period: TAU,
  u: s.u,
});

/** The explicit form, its halves coloured as drawn. */
const explicitTex = (): string =>
  `y = ${colorTex('+\\sqrt{4 - x^2}', colors().upper)} \\;\\text{or}\\; y = ${colorTex('-\\sqrt{4 - x^2}', colors().lower)}`;

export const representationsScene: Scene = {
  id: 'representations',
  title: 'Three ways to write a curve',
  summary:
    'A curve that is not a function: explicit y = f(x) fails, implicit f(x, y) = 0 is a level set, parametric (f(u), g(u)) traces it.',
  mount(host, context) {
    const disposer = new Disposer();
    const parsed = parseRepresentationsParams(context.params);
    context.notify(parsed.messages);
    const store = createStore<RepresentationsState>(parsed.value);
    disposer.add(() => store.destroy());
    // Undo tracks the line x = c and the probe; u, like t, is where one looks along the curve.
    const history = storeHistory(store, {
      pick: (s) => ({ c: s.c, probe: s.probe }),
      put: (s, v) => ({ ...s, ...v }),
    });
    disposer.add(() => history.destroy());

    const frame = createSceneFrame({
      title: this.title,
      history,
      intro: [
        'The slide asks: what if the curve isn’t a function? Here one circle of radius 2 is written the slide’s three ways.',
        'Explicitly, one $x$ may need two values of $y$, so $y = f(x)$ breaks into two halves; implicitly, $f(x, y) = 0$ holds the whole curve but hands you no points; parametrically, each $u$ gives one point, and $u$ sweeps the whole curve.',
      ],
      onReset: () => store.set(defaultRepresentationsState()),
    });

    // Explicit: the vertical-line test.
    const cInput = h('input', {
      id: 'repr-c',
      'data-history-name': 'c',
      type: 'text',
      inputmode: 'decimal',
      class: 'repr-number',
    });
    // The app's one field rule (numberField): refused or clamped, said politely beside it.
    const cMessage = h('span', {
      id: 'repr-c-message',
      class: 'field-message',
      role: 'status',
      'aria-live': 'polite',
    });
    const countOut = h('strong', { 'data-explicit': 'count' });
    const countUnit = h('span');
    const yList = h('span', { class: 'y-list' });
    const explicitVerdict = h('p', { class: 'repr-verdict' });
    const explicitPlane = createPlane({
      caption: 'Explicit: y = f(x)',
      label:
        'Explicit view: the halves y = +√(4 − x²) and y = −√(4 − x²) and the vertical line x = c. Focus the line’s handle and use the left and right arrow keys.',
      handles: () => explicitHandles(store.get()),
      moveHandle(_i, to) {
        store.set((s) => ({ ...s, c: Math.max(-C_LIMIT, Math.min(C_LIMIT, to[0])) }));
      },
      beginDrag() {
        const before = store.get().c;
        return () => store.set((s) => ({ ...s, c: before }));
      },
      draw: (pen, cam, th) => drawExplicitView(pen, cam, th, explicitView(store.get())),
      fitPoints: () => FRAME,
      describe: () =>
        `The circle x² + y² = 4 written as two halves, y = +√(4 − x²) and y = −√(4 − x²). ${explicitSentence(store.get())}`,
      announce: () => explicitSentence(store.get()),
    });
    let explicitFor: RepresentationsState | undefined;
    let explicitList: PlaneHandle[] = [];
    function explicitHandles(s: RepresentationsState): PlaneHandle[] {
      if (s !== explicitFor) {
        explicitFor = s;
        explicitList = [
          {
            label: 'x = c',
            position: [s.c, LINE_HANDLE_Y],
            color: colors().line,
            shape: 'tangent',
            description: `Vertical line x = ${exact(s.c)}`,
          },
        ];
      }
      return explicitList;
    }
    function explicitSentence(s: RepresentationsState): string {
      const ys = explicitValues(s.c);
      return ys.length === 0
        ? `x = ${exact(s.c)} misses the circle: no value of y.`
        : `x = ${exact(s.c)} meets the circle at ${ys.length === 1 ? '1 point' : '2 points'}: y = ${ys.map(fmt).join(' and y = ')}.`;
    }

    const cValue = h('span', { 'data-explicit': 'c' });
    const explicitPanel = panel(
      'explicit',
      'Explicit',
      explicitTex(),
      explicitPlane,
      h(
        'div',
        { class: 'repr-readout' },
        h(
          'p',
          { class: 'repr-line' },
          'x = ',
          cValue,
          ' meets the circle at ',
          countOut,
          countUnit,
          ':',
        ),
        h('p', { class: 'repr-line' }, yList),
        explicitVerdict,
      ),
    );

    // Implicit: the level set.
    const probeValue = h('strong', { 'data-implicit': 'value' });
    const probeAt = h('span', { 'data-implicit': 'at' });
    const probeSide = h('span', { 'data-implicit': 'side' });
    const implicitPlane = createPlane({
      caption: 'Implicit: f(x, y) = 0',
      label:
        'Implicit view: the sign of f(x, y) on a grid of cells and the curve f = 0. Focus the probe P and use the arrow keys.',
      handles: () => implicitHandles(store.get()),
      moveHandle(_i, to) {
        store.set((s) => ({ ...s, probe: to }));
      },
      beginDrag() {
        const before = store.get().probe;
        return () => store.set((s) => ({ ...s, probe: before }));
      },
      draw: (pen, cam, th) => drawImplicitView(pen, cam, th, implicitView(store.get())),
      fitPoints: () => FRAME,
      describe: () => {
        const [x, y] = store.get().probe;
        const f = implicitValue(x, y);
        const side = f < 0 ? 'inside the circle' : f > 0 ? 'outside the circle' : 'on the curve';
        return `The circle as the level set f(x, y) = x² + y² − 4 = 0, with f < 0 inside and f > 0 outside. The probe P at ${exactPair([x, y])}: f = ${signed(f)}, ${side}.`;
      },
      announce: () => {
        const s = store.get();
        return `P at ${exactPair(s.probe)}: f = ${signed(implicitValue(s.probe[0], s.probe[1]))}`;
      },
    });
    let implicitFor: RepresentationsState | undefined;
    let implicitList: PlaneHandle[] = [];
    function implicitHandles(s: RepresentationsState): PlaneHandle[] {
      if (s !== implicitFor) {
        implicitFor = s;
        implicitList = [
          {
            label: 'P',
            position: s.probe,
            color: theme().curve,
            description: `Probe P at ${exactPair(s.probe)}`,
          },
        ];
      }
      return implicitList;
    }
    const implicitPanel = panel(
      'implicit',
      'Implicit',
      'f(x, y) = x^2 + y^2 - 4 = 0',
      implicitPlane,
      h(
        'div',
        { class: 'repr-readout' },
        h('p', { class: 'repr-line' }, 'f', probeAt, ' = ', probeValue, probeSide),
        h(
          'p',
          { class: 'repr-key' },
          h('span', { class: 'key-cell key-inside', text: '−' }),
          ' f < 0 inside ',
          h('span', { class: 'key-cell key-outside', text: '+' }),
          ' f > 0 outside ',
          h('span', { class: 'key-line' }),
          ' f = 0, the curve',
        ),
        texParagraph(
          'Hard to work with: no formula hands you a point of the curve; it has to be searched for where $f$ changes sign, cell by cell, as drawn here.',
          'repr-verdict',
        ),
      ),
    );

    // Parametric: the moving point.
    const uSlider = h('input', {
      id: 'repr-u',
      type: 'range',
      min: 0,
      max: TAU,
      // The grid of every t control's keys (sliderKeys.ts): Alt+arrow steps 0.001.
      step: 0.001,
      class: 't-slider',
    });
    const uOut = h('output', { for: 'repr-u', class: 't-value', 'data-param': 'u' });
    const play = h('button', { type: 'button', class: 'chip play', 'aria-pressed': 'false' });
    const uAt = h('span');
    const qx = h('strong', { 'data-param': 'x' });
    const qy = h('strong', { 'data-param': 'y' });
    const parametricPlane = createPlane({
      caption: 'Parametric: (f(u), g(u))',
      label:
        'Parametric view: the point (f(u), g(u)) and the part of the circle traced so far. Drag the point round the circle, or use the u slider.',
      handles: () => parametricHandles(store.get()),
      moveHandle(_i, to) {
        if (Math.hypot(to[0], to[1]) < 1e-9) return;
        store.set((s) => ({ ...s, u: round3(parameterOf(to)), playing: false }));
      },
      beginDrag() {
        const before = store.get().u;
        return () => store.set((s) => ({ ...s, u: before }));
      },
      draw: (pen, cam, th) => drawParametricView(pen, cam, th, parametricView(store.get())),
      fitPoints: () => FRAME,
      describe: () => {
        const s = store.get();
        return `The circle traced by (f(u), g(u)) = (2 cos u, 2 sin u) for 0 ≤ u ≤ 2π. At u = ${fmt(s.u)} the point is ${fmtPair(parametricPoint(s.u))}.`;
      },
      announce: () => {
        const s = store.get();
        return `u = ${fmt(s.u)}: the point is ${fmtPair(parametricPoint(s.u))}`;
      },
    });
    let parametricFor: RepresentationsState | undefined;
    let parametricList: PlaneHandle[] = [];
    function parametricHandles(s: RepresentationsState): PlaneHandle[] {
      if (s !== parametricFor) {
        parametricFor = s;
        const q = parametricPoint(s.u);
        parametricList = [
          {
            label: '(f(u), g(u))',
            position: q,
            color: colors().point,
            description: `Point (f(u), g(u)) = ${fmtPair(q)} at u = ${fmt(s.u)}`,
          },
        ];
      }
      return parametricList;
    }
    const parametricPanel = panel(
      'parametric',
      'Parametric',
      '(f(u),\\, g(u)) = (2\\cos u,\\; 2\\sin u),\\quad 0 \\le u \\le 2\\pi',
      parametricPlane,
      h(
        'div',
        { class: 'repr-readout' },
        h('p', { class: 'repr-line' }, 'At u = ', uAt, ': (f(u), g(u)) = (', qx, ', ', qy, ')'),
        texParagraph(
          'Easy to compute: each $u$ gives its point at once, and one formula covers both halves that $y = f(x)$ needed two for.',
          'repr-verdict',
        ),
      ),
    );

    addControl(
      frame,
      h(
        'div',
        { class: 'control' },
        h('label', { for: 'repr-c', class: 'control-label' }, h('i', { text: 'x' }), ' = c'),
        cInput,
        cMessage,
      ),
      h(
        'div',
        { class: 'control u-control' },
        h('label', { for: 'repr-u', class: 'control-label' }, h('i', { text: 'u' })),
        uSlider,
        uOut,
        play,
      ),
    );
    frame.body.append(
      h('div', { class: 'repr-grid' }, explicitPanel, implicitPanel, parametricPanel),
    );
    host.append(frame.element);

    function panel(
      view: string,
      name: string,
      tex: string,
      plane: Plane,
      readout: HTMLElement,
    ): HTMLElement {
      const formula = h('div', { class: 'repr-formula', 'data-formula': view });
      renderTex(formula, tex, true);
      disposer.add(keyboardScrollable(formula, `${name} formula`));
      return h(
        'section',
        { class: 'part repr-panel', 'data-view': view, 'aria-label': `${name} form` },
        h('h2', { class: 'part-title', text: name }),
        formula,
        h('figure', { class: 'repr-figure' }, plane.element, plane.live),
        readout,
      );
    }

    // Inputs.
    bindNumberField(
      cInput,
      {
        label: () => 'c',
        current: () => store.get().c,
        commit: (c) => store.set((s) => ({ ...s, c })),
        message: cMessage,
        restore: () => {
          cInput.value = exact(store.get().c);
        },
        max: C_LIMIT,
        format: exact,
        on: 'change',
      },
      disposer,
    );
    disposer.listen(uSlider, 'input', () => {
      const u = Number(uSlider.value);
      if (Number.isFinite(u)) store.set((s) => ({ ...s, u, playing: false }));
    });
    bindSliderKeys(uSlider, disposer);
    disposer.listen(play, 'click', () =>
      store.set((s) => ({ ...s, playing: !s.playing, u: !s.playing && s.u >= TAU ? 0 : s.u })),
    );
    let playFrame = 0;
    let last = 0;
    const tick = (now: number): void => {
      playFrame = 0;
      const s = store.get();
      if (!s.playing) return;
      const dt = last ? Math.min(0.1, (now - last) / 1000) : 0;
      last = now;
      const u = s.u + (dt / SWEEP_SECONDS) * TAU;
      store.set({ ...s, u: u >= TAU ? u - TAU : Math.round(u * 1e4) / 1e4 });
      playFrame = requestAnimationFrame(tick);
    };
    disposer.add(() => cancelAnimationFrame(playFrame));
    disposer.listen(document, 'visibilitychange', () => {
      if (document.hidden && store.get().playing) store.set((s) => ({ ...s, playing: false }));
    });

    function sync(s: RepresentationsState, previous?: RepresentationsState): void {
      if (!previous || previous.c !== s.c) {
        explicitPlane.render();
        const ys = explicitValues(s.c);
        if (!cInput.matches(':focus')) {
          cInput.value = exact(s.c);
          cInput.removeAttribute('aria-invalid');
          cMessage.textContent = '';
        }
        countOut.textContent = String(ys.length);
        cValue.textContent = exact(s.c);
        countUnit.textContent = ys.length === 1 ? ' point' : ' points';
        yList.replaceChildren(
          ...(ys.length === 0
            ? [h('span', { text: `no real y: 4 − x² = ${signed(4 - s.c * s.c)} is negative` })]
            : ys.flatMap((y, i) => [
                ...(i > 0 ? [' and '] : []),
                h(
                  'span',
                  { class: `y-value ${y < 0 || i === 1 ? 'lower' : 'upper'}` },
                  'y = ',
                  h('strong', { 'data-explicit': 'y', text: fmt(y) }),
                ),
              ])),
        );
        explicitVerdict.textContent =
          ys.length === 2
            ? 'One x, two values of y: the vertical-line test fails, so no single function y = f(x) draws the circle — it takes two, one per half.'
            : ys.length === 1
              ? 'The line just touches the circle, where its two halves meet.'
              : 'Here neither half is defined at all: x is outside the circle’s shadow on the x axis.';
      }
      if (!previous || previous.probe !== s.probe) {
        implicitPlane.render();
        const v = implicitValue(s.probe[0], s.probe[1]);
        probeAt.textContent = exactPair(s.probe);
        probeValue.textContent = signed(v);
        probeSide.textContent =
          v < 0 ? ' < 0: P is inside' : v > 0 ? ' > 0: P is outside' : ': P is on the curve';
      }
      if (!previous || previous.u !== s.u || previous.playing !== s.playing) {
        parametricPlane.render();
        const q = parametricPoint(s.u);
        qx.textContent = fmt(q[0]);
        qy.textContent = fmt(q[1]);
        uAt.textContent = fmt(s.u);
        if (Number(uSlider.value) !== s.u) uSlider.value = String(s.u);
        uOut.textContent = `${fmt(s.u)} (${fmt((s.u * 180) / Math.PI)}°)`;
        play.textContent = s.playing ? 'Pause' : 'Play';
        play.setAttribute('aria-pressed', String(s.playing));
        play.setAttribute(
          'aria-label',
          s.playing ? 'Pause the moving point' : 'Play: move the point round the circle',
        );
        if (s.playing && !playFrame) {
          last = 0;
          playFrame = requestAnimationFrame(tick);
        }
      }
      context.setParams(representationsParams(s));
    }
    disposer.add(store.subscribe((s, previous) => sync(s, previous)));
    // A change of colour scheme recolours the handles and the explicit formula.
    disposer.add(
      onSettingsChange(() => {
        explicitFor = implicitFor = parametricFor = undefined;
        const formula = explicitPanel.querySelector<HTMLElement>('[data-formula="explicit"]');
        if (formula) renderTex(formula, explicitTex(), true);
        explicitPlane.requestRender();
        implicitPlane.requestRender();
        parametricPlane.requestRender();
      }),
    );
    sync(store.get());

    return {
      history,
      destroy() {
        disposer.dispose();
        explicitPlane.destroy();
        implicitPlane.destroy();
        parametricPlane.destroy();
        frame.element.remove();
      },
    };
  },
};
