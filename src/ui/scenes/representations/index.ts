/**
 * Scene `representations`: one curve that is not a function — a circle of radius 2 — in the
 * slide's three forms side by side. Explicit y = f(x) fails the vertical-line test (the line
 * x = c meets it twice); implicit f(x, y) = 0 is a level set, found by the sign of f on a grid;
 * parametric (f(u), g(u)) is traced by a point as u runs.
 */
import './representations.css';
import type { Vec2 } from '../../../math';
import { formatDecimal, formatPoint, formatPrecise, formatShowingSign } from '../../../math';
import type { Theme } from '../../../render/palette';
import {
  drawExplicitView,
  drawImplicitView,
  drawParametricView,
  formColors,
} from '../../../render/pictures/curveForms';
import type {
  ExplicitView,
  ImplicitView,
  ParametricView,
} from '../../../render/pictures/curveForms';
import { explicitCircleTex } from '../../../tex/circleTex';
import { appendChildren, h, setChildren } from '../../kit/dom';
import { renderTex } from '../../kit/katexView';
import { bindNumberField } from '../../parts/numberField';
import type { Plane, PlaneHandle, PlaneOptions } from '../../parts/plane';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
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
import type { Disposer } from '../../kit/dom';
import type { SceneKit } from '../../kit/scene';
import { defineScene } from '../../kit/scene';
import { texParagraph } from '../../kit/texText';
import { keyboardScrollable } from '../../kit/scrollable';
import { createPlayControl } from '../../parts/tControl';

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
// What a sentence compares is printed as exactly as it is held (the URL's and a drag's six
// decimals), and a value compared with 0 with the digits that show its sign: never "x = 2
// meets the circle at 0 points" for x = 2.0001, nor "f = 0 > 0".
const exact = (x: number): string => formatPrecise(x);
const signed = formatShowingSign;
const round3 = (x: number): number => Math.round(x * 1000) / 1000 || 0;

/** What each of the three pictures shows of the state. */
const explicitPicture = (s: RepresentationsState): ExplicitView => ({
  halves: EXPLICIT_HALVES,
  c: s.c,
  ys: explicitValues(s.c),
  handleY: LINE_HANDLE_Y,
});
const implicitPicture = (s: RepresentationsState): ImplicitView => ({
  f: implicitValue,
  probe: s.probe,
});
const parametricPicture = (s: RepresentationsState): ParametricView => ({
  point: parametricPoint,
  period: TAU,
  u: s.u,
});

/** The explicit form, its halves coloured as drawn. */
const explicitTex = (th: Theme): string =>
  explicitCircleTex(formColors(th).upper, formColors(th).lower);

export const scene = defineScene({
  intro: [
    'The slide asks: what if the curve isn’t a function? Here one circle of radius 2 is written the slide’s three ways.',
    'Explicitly, one $x$ may need two values of $y$, so $y = f(x)$ breaks into two halves; implicitly, $f(x, y) = 0$ holds the whole curve but hands you no points; parametrically, each $u$ gives one point, and $u$ sweeps the whole curve.',
  ],
  parse: parseRepresentationsParams,
  defaults: defaultRepresentationsState,
  params: representationsParams,
  // Undo tracks the line x = c and the probe; u, like t, is where one looks along the curve.
  history: {
    pick: (s: RepresentationsState) => ({ c: s.c, probe: s.probe }),
    put: (s, v) => ({ ...s, ...v }),
  },
  build(kit) {
    const views = [explicitView(kit), implicitView(kit), parametricView(kit)];
    kit.controls(...views.flatMap((v) => (v.control ? [v.control] : [])));
    appendChildren(
      kit.frame.body,
      h('div', { class: 'repr-grid' }, ...views.map((v) => v.element)),
    );
    kit.disposer.add(
      kit.store.subscribe((s, previous) => views.forEach((v) => v.show(s, previous))),
    );
    // A change of colour scheme recolours the handles and the explicit formula.
    kit.disposer.add(kit.theme.onChange(() => views.forEach((v) => v.recolor())));
    views.forEach((v) => v.show(kit.store.get()));
  },
});

/** One of the three forms: its panel, a control in the toolbar, and how it shows a state. */
interface FormView {
  readonly element: HTMLElement;
  readonly control?: HTMLElement;
  show(s: RepresentationsState, previous?: RepresentationsState): void;
  recolor(): void;
}

/** A drag's beginning: Escape puts `key` back as it was then. */
function keepForEscape(
  store: Store<RepresentationsState>,
  key: 'c' | 'probe' | 'u',
): () => () => void {
  return () => {
    const before = store.get()[key];
    return () => store.set((s) => ({ ...s, [key]: before }));
  };
}

/** A view's handles, made again only for a new state (or a new scheme, after `reset`). */
interface Handles {
  get(s: RepresentationsState): PlaneHandle[];
  reset(): void;
}

function memoHandles(make: (s: RepresentationsState) => PlaneHandle[]): Handles {
  let madeFor: RepresentationsState | undefined;
  let made: PlaneHandle[] = [];
  return {
    get(s) {
      if (s !== madeFor) {
        madeFor = s;
        made = make(s);
      }
      return made;
    },
    reset: () => (madeFor = undefined),
  };
}

/** A form's panel: its name, its formula (typeset), its plane and its readout. */
function panel(
  { disposer, own }: SceneKit<RepresentationsState>,
  view: string,
  tex: string,
  planeOptions: PlaneOptions,
  readout: HTMLElement,
): { element: HTMLElement; plane: Plane } {
  const name = view[0]!.toUpperCase() + view.slice(1);
  const plane = own(createPlane(planeOptions));
  const formula = h('div', { class: 'repr-formula', 'data-formula': view });
  renderTex(formula, tex, true);
  disposer.add(keyboardScrollable(formula, `${name} formula`));
  const element = h(
    'section',
    { class: 'part repr-panel', 'data-view': view, 'aria-label': `${name} form` },
    h('h2', { class: 'part-title', text: name }),
    formula,
    h('figure', { class: 'repr-figure' }, plane.element, plane.live),
    readout,
  );
  return { element, plane };
}

function explicitSentence(s: RepresentationsState): string {
  const ys = explicitValues(s.c);
  return ys.length === 0
    ? `x = ${exact(s.c)} misses the circle: no value of y.`
    : `x = ${exact(s.c)} meets the circle at ${ys.length === 1 ? '1 point' : '2 points'}: y = ${ys.map(fmt).join(' and y = ')}.`;
}

/** Explicit: the vertical-line test, with x = c typed or dragged. */
function explicitView(kit: SceneKit<RepresentationsState>): FormView {
  const { store, theme } = kit;
  const field = cField(store, kit.disposer);
  const countOut = h('strong', { 'data-explicit': 'count' });
  const countUnit = h('span');
  const yList = h('span', { class: 'y-list' });
  const verdict = h('p', { class: 'repr-verdict' });
  const cValue = h('span', { 'data-explicit': 'c' });
  const handles = memoHandles((s) => [
    {
      label: 'x = c',
      position: [s.c, LINE_HANDLE_Y],
      color: formColors(theme.current()).line,
      shape: 'tangent',
      description: `Vertical line x = ${exact(s.c)}`,
    },
  ]);
  const { element, plane } = panel(
    kit,
    'explicit',
    explicitTex(theme.current()),
    explicitPlane(store, theme, handles),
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
      verdict,
    ),
  );
  return {
    element,
    control: field.control,
    show(s, previous) {
      if (previous && previous.c === s.c) return;
      plane.render();
      const ys = explicitValues(s.c);
      if (!field.input.matches(':focus')) {
        field.input.value = exact(s.c);
        field.input.removeAttribute('aria-invalid');
        field.message.textContent = '';
      }
      countOut.textContent = String(ys.length);
      cValue.textContent = exact(s.c);
      countUnit.textContent = ys.length === 1 ? ' point' : ' points';
      setChildren(yList, ...yValues(s.c, ys));
      verdict.textContent =
        ys.length === 2
          ? 'One x, two values of y: the vertical-line test fails, so no single function y = f(x) draws the circle — it takes two, one per half.'
          : ys.length === 1
            ? 'The line just touches the circle, where its two halves meet.'
            : 'Here neither half is defined at all: x is outside the circle’s shadow on the x axis.';
    },
    recolor() {
      handles.reset();
      const formula = element.querySelector<HTMLElement>('[data-formula="explicit"]');
      if (formula) renderTex(formula, explicitTex(theme.current()), true);
      plane.requestRender();
    },
  };
}

/** The values of y on the line x = c, each in its half's colour; or why there are none. */
function yValues(c: number, ys: readonly number[]): (HTMLElement | string)[] {
  if (ys.length === 0)
    return [h('span', { text: `no real y: 4 − x² = ${signed(4 - c * c)} is negative` })];
  return ys.flatMap((y, i) => [
    ...(i > 0 ? [' and '] : []),
    h(
      'span',
      { class: `y-value ${y < 0 || i === 1 ? 'lower' : 'upper'}` },
      'y = ',
      h('strong', { 'data-explicit': 'y', text: fmt(y) }),
    ),
  ]);
}

/** Implicit: the level set, and a probe P that reads the sign of f where it stands. */
function implicitView(kit: SceneKit<RepresentationsState>): FormView {
  const { store, theme } = kit;
  const probeValue = h('strong', { 'data-implicit': 'value' });
  const probeAt = h('span', { 'data-implicit': 'at' });
  const probeSide = h('span', { 'data-implicit': 'side' });
  const handles = memoHandles((s) => [
    {
      label: 'P',
      position: s.probe,
      color: theme.current().curve,
      description: `Probe P at ${formatPoint(s.probe, exact)}`,
    },
  ]);
  const { element, plane } = panel(
    kit,
    'implicit',
    'f(x, y) = x^2 + y^2 - 4 = 0',
    implicitPlane(store, theme, handles),
    h(
      'div',
      { class: 'repr-readout' },
      h('p', { class: 'repr-line' }, 'f', probeAt, ' = ', probeValue, probeSide),
      h(
        'p',
        { class: 'repr-key' },
        // Each mark with its words, so a line never parts them.
        h(
          'span',
          { class: 'key-item' },
          h('span', { class: 'key-cell key-inside', text: '−' }),
          ' f < 0 inside',
        ),
        h(
          'span',
          { class: 'key-item' },
          h('span', { class: 'key-cell key-outside', text: '+' }),
          ' f > 0 outside',
        ),
        h('span', { class: 'key-item' }, h('span', { class: 'key-line' }), ' f = 0, the curve'),
        h(
          'span',
          { class: 'key-item' },
          h('span', { class: 'key-cell key-crossed' }),
          ' f changes sign: the curve crosses the cell',
        ),
      ),
      texParagraph(
        'Hard to work with: no formula hands you a point of the curve; it has to be searched for where $f$ changes sign, cell by cell, as drawn here.',
        'repr-verdict',
      ),
    ),
  );
  return {
    element,
    show(s, previous) {
      if (previous && previous.probe === s.probe) return;
      plane.render();
      const v = implicitValue(s.probe[0], s.probe[1]);
      probeAt.textContent = formatPoint(s.probe, exact);
      probeValue.textContent = signed(v);
      probeSide.textContent =
        v < 0 ? ' < 0: P is inside' : v > 0 ? ' > 0: P is outside' : ': P is on the curve';
    },
    recolor() {
      handles.reset();
      plane.requestRender();
    },
  };
}

/** Parametric: the moving point, with u on a slider and Play round the circle. */
function parametricView(kit: SceneKit<RepresentationsState>): FormView {
  const { store, theme } = kit;
  const uAt = h('span');
  const qx = h('strong', { 'data-param': 'x' });
  const qy = h('strong', { 'data-param': 'y' });
  const handles = memoHandles((s) => {
    const q = parametricPoint(s.u);
    return [
      {
        label: '(f(u), g(u))',
        position: q,
        color: formColors(theme.current()).point,
        description: `Point (f(u), g(u)) = ${formatPoint(q)} at u = ${fmt(s.u)}`,
      },
    ];
  });
  const { element, plane } = panel(
    kit,
    'parametric',
    '(f(u),\\, g(u)) = (2\\cos u,\\; 2\\sin u),\\quad 0 \\le u \\le 2\\pi',
    parametricPlane(store, theme, handles),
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
  // The grid of every t control's keys (sliderKeys.ts): Alt+arrow steps 0.001.
  const u = kit.own(
    createPlayControl(store, {
      id: 'repr-u',
      symbol: 'u',
      className: 'control u-control',
      read: (s) => s.u,
      write: (s, value) => ({ ...s, u: value }),
      max: () => TAU,
      format: (value) => `${fmt(value)} (${fmt((value * 180) / Math.PI)}°)`,
      seconds: SWEEP_SECONDS,
      unit: TAU,
      playLabel: 'Play: move the point round the circle',
    }),
  );
  u.output.dataset.param = 'u';
  return {
    element,
    control: u.element,
    show(s, previous) {
      if (previous && previous.u === s.u && previous.playing === s.playing) return;
      plane.render();
      const q = parametricPoint(s.u);
      qx.textContent = fmt(q[0]);
      qy.textContent = fmt(q[1]);
      uAt.textContent = fmt(s.u);
    },
    recolor() {
      handles.reset();
      plane.requestRender();
    },
  };
}

/** The field for c, x = c typed: refused or clamped with the app's one field rule (numberField). */
function cField(
  store: Store<RepresentationsState>,
  disposer: Disposer,
): { control: HTMLElement; input: HTMLInputElement; message: HTMLElement } {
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
  const control = h(
    'div',
    { class: 'control' },
    h('label', { for: 'repr-c', class: 'control-label' }, h('i', { text: 'x' }), ' = c'),
    cInput,
    cMessage,
  );
  return { control, input: cInput, message: cMessage };
}

/** The explicit view's plane: the halves, the line x = c and its handle. */
function explicitPlane(
  store: Store<RepresentationsState>,
  theme: FigureTheme,
  handles: Handles,
): PlaneOptions {
  return {
    caption: 'Explicit: y = f(x)',
    label:
      'Explicit view: the halves y = +√(4 − x²) and y = −√(4 − x²) and the vertical line x = c. Focus the line’s handle and use the left and right arrow keys.',
    theme,
    handles: () => handles.get(store.get()),
    moveHandle(_i, to) {
      store.set((s) => ({ ...s, c: Math.max(-C_LIMIT, Math.min(C_LIMIT, to[0])) }));
    },
    beginDrag: keepForEscape(store, 'c'),
    draw: (pen, cam, th) => drawExplicitView(pen, cam, th, explicitPicture(store.get())),
    fitPoints: () => FRAME,
    describe: () =>
      `The circle x² + y² = 4 written as two halves, y = +√(4 − x²) and y = −√(4 − x²). ${explicitSentence(store.get())}`,
    announce: () => explicitSentence(store.get()),
  };
}

/** The implicit view's plane: the signs of f on a grid, the curve f = 0 and the probe P. */
function implicitPlane(
  store: Store<RepresentationsState>,
  theme: FigureTheme,
  handles: Handles,
): PlaneOptions {
  return {
    caption: 'Implicit: f(x, y) = 0',
    label:
      'Implicit view: the sign of f(x, y) on a grid of cells and the curve f = 0. Focus the probe P and use the arrow keys.',
    theme,
    handles: () => handles.get(store.get()),
    moveHandle(_i, to) {
      store.set((s) => ({ ...s, probe: to }));
    },
    beginDrag: keepForEscape(store, 'probe'),
    draw: (pen, cam, th) => drawImplicitView(pen, cam, th, implicitPicture(store.get())),
    fitPoints: () => FRAME,
    describe: () => {
      const [x, y] = store.get().probe;
      const f = implicitValue(x, y);
      const side = f < 0 ? 'inside the circle' : f > 0 ? 'outside the circle' : 'on the curve';
      return `The circle as the level set f(x, y) = x² + y² − 4 = 0, with f < 0 inside and f > 0 outside. The probe P at ${formatPoint([x, y], exact)}: f = ${signed(f)}, ${side}.`;
    },
    announce: () => {
      const s = store.get();
      return `P at ${formatPoint(s.probe, exact)}: f = ${signed(implicitValue(s.probe[0], s.probe[1]))}`;
    },
  };
}

/** The parametric view's plane: the circle traced so far and the moving point. */
function parametricPlane(
  store: Store<RepresentationsState>,
  theme: FigureTheme,
  handles: Handles,
): PlaneOptions {
  return {
    caption: 'Parametric: (f(u), g(u))',
    label:
      'Parametric view: the point (f(u), g(u)) and the part of the circle traced so far. Drag the point round the circle, or use the u slider.',
    theme,
    handles: () => handles.get(store.get()),
    moveHandle(_i, to) {
      if (Math.hypot(to[0], to[1]) < 1e-9) return;
      store.set((s) => ({ ...s, u: round3(parameterOf(to)), playing: false }));
    },
    beginDrag: keepForEscape(store, 'u'),
    draw: (pen, cam, th) => drawParametricView(pen, cam, th, parametricPicture(store.get())),
    fitPoints: () => FRAME,
    describe: () => {
      const s = store.get();
      return `The circle traced by (f(u), g(u)) = (2 cos u, 2 sin u) for 0 ≤ u ≤ 2π. At u = ${fmt(s.u)} the point is ${formatPoint(parametricPoint(s.u))}.`;
    },
    announce: () => {
      const s = store.get();
      return `u = ${fmt(s.u)}: the point is ${formatPoint(parametricPoint(s.u))}`;
    },
  };
}
