/**
 * Scene `representations`: one curve that is not a function — a circle of radius 2 — in the
 * slide's three forms side by side. Explicit y = f(x) fails the vertical-line test (the line
 * x = c meets it twice); implicit f(x, y) = 0 is a level set, found by the sign of f on a grid;
 * parametric (f(u), g(u)) is traced by a point as u runs.
 */
import './representations.css';
import type { Vec2 } from '../../../math';
import { formatDecimal, formatPoint, formatPrecise, formatShowingSign } from '../../../math';
import type { Camera } from '../../../render/camera';
import { gridStep, screenToWorld, worldToScreen } from '../../../render/camera';
import type { Theme } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import { drawHandle, haloText } from '../../../render/shapes';
import { explicitCircleTex } from '../../../tex/circleTex';
import { h } from '../../kit/dom';
import { renderTex } from '../../kit/katexView';
import { bindNumberField } from '../../parts/numberField';
import type { Plane, PlaneHandle, PlaneOptions } from '../../parts/plane';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
import { createPlane } from '../../parts/plane';
import type { RepresentationsState } from './circle';
import {
  C_LIMIT,
  RADIUS,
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

/** The explicit halves differ in colour and line style (solid, dashed), so colour is never the only cue. */
const LOWER_DASH = [9, 5];
const LIGHT_COLORS = {
  upper: '#0072B2',
  lower: '#D55E00',
  insideFill: 'rgba(0, 114, 178, 0.14)',
  outsideFill: 'rgba(230, 159, 0, 0.14)',
  insideInk: '#0072B2',
  outsideInk: '#a66a00',
  point: '#009E73',
  line: '#7a2e8e',
};
/** The same Okabe–Ito roles, in the lighter members of the set that read on a dark page. */
const DARK_COLORS: typeof LIGHT_COLORS = {
  upper: '#56B4E9',
  lower: '#E69F00',
  insideFill: 'rgba(86, 180, 233, 0.2)',
  outsideFill: 'rgba(230, 159, 0, 0.16)',
  insideInk: '#56B4E9',
  outsideInk: '#E69F00',
  point: '#2fc89a',
  line: '#CC79A7',
};
const colors = (th: Theme): typeof LIGHT_COLORS => (th.dark ? DARK_COLORS : LIGHT_COLORS);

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

function strokePolyline(pen: Pen, cam: Camera, pts: readonly Vec2[]): void {
  pen.beginPath();
  pts.forEach((p, i) => {
    const [x, y] = worldToScreen(cam, p[0], p[1]);
    if (i === 0) pen.moveTo(x, y);
    else pen.lineTo(x, y);
  });
  pen.stroke();
}

/** The explicit halves, sampled densely near x = ±2 where they turn vertical. */
const HALF_SAMPLES = 120;
const UPPER_HALF: readonly Vec2[] = Array.from({ length: HALF_SAMPLES + 1 }, (_, i) => {
  const x = RADIUS * Math.cos((Math.PI * i) / HALF_SAMPLES);
  return [x, Math.sqrt(Math.max(0, RADIUS * RADIUS - x * x))];
});
const LOWER_HALF: readonly Vec2[] = UPPER_HALF.map(([x, y]) => [x, -y]);

function drawExplicit(pen: Pen, cam: Camera, th: Theme, s: RepresentationsState): void {
  const k = th.strokeScale;
  pen.save();
  pen.lineWidth = 3 * k;
  pen.lineCap = 'round';
  pen.strokeStyle = colors(th).upper;
  strokePolyline(pen, cam, UPPER_HALF);
  pen.strokeStyle = colors(th).lower;
  pen.setLineDash(LOWER_DASH.map((d) => d * k));
  strokePolyline(pen, cam, LOWER_HALF);
  pen.setLineDash([]);
  // The vertical line x = c across the whole view.
  const [sx] = worldToScreen(cam, s.c, 0);
  pen.strokeStyle = colors(th).line;
  pen.lineWidth = 2 * k;
  pen.beginPath();
  pen.moveTo(sx, 0);
  pen.lineTo(sx, cam.height);
  pen.stroke();
  pen.restore();
  const font = `600 ${th.fontSize + 1}px ${th.fontFamily}`;
  const ys = explicitValues(s.c);
  ys.forEach((y, i) => {
    const at = worldToScreen(cam, s.c, y);
    const lower = y < 0 || (ys.length === 2 && i === 1);
    drawHandle(pen, at, {
      color: lower ? colors(th).lower : colors(th).upper,
      ring: th.handleRing,
      radius: 6 * Math.sqrt(k),
      shape: lower ? 'tangent' : 'point',
      emphasis: 'none',
    });
    const text = `y = ${fmt(y)}`;
    // Labels go right of the line unless that runs off the view (a rough width suffices).
    const w = text.length * (th.fontSize + 1) * 0.62;
    const right = at[0] + 10 * k + w < cam.width - 4;
    haloText(
      pen,
      text,
      right ? at[0] + 10 * k : at[0] - 10 * k - w,
      at[1] - 6 * k,
      lower ? colors(th).lower : colors(th).upper,
      th.background,
      font,
    );
  });
  // The count under the line's handle, on whichever side has room.
  const label = `${ys.length} ${ys.length === 1 ? 'value' : 'values'} of y`;
  const w = label.length * (th.fontSize + 1) * 0.62;
  const handleY = worldToScreen(cam, s.c, LINE_HANDLE_Y)[1];
  haloText(
    pen,
    label,
    sx + 10 * k + w < cam.width - 4 ? sx + 10 * k : sx - 10 * k - w,
    handleY + th.fontSize + 12 * k,
    colors(th).line,
    th.background,
    font,
  );
}

const CORNERS = [
  [0, 0],
  [1, 0],
  [1, 1],
  [0, 1],
] as const;

function drawImplicit(pen: Pen, cam: Camera, th: Theme, s: RepresentationsState): void {
  const k = th.strokeScale;
  // Cells a nice step wide (about 25 px, larger when projected), lined up with the grid.
  const cell = gridStep(cam.scale, 14 + 12 * k);
  const [left, top] = screenToWorld(cam, 0, 0);
  const [right, bottom] = screenToWorld(cam, cam.width, cam.height);
  const i0 = Math.floor(left / cell);
  const i1 = Math.ceil(right / cell);
  const j0 = Math.floor(bottom / cell);
  const j1 = Math.ceil(top / cell);
  const px = cell * cam.scale;
  // A cell's sign from its four corners: −1 all inside, +1 all outside, 0 where f changes
  // sign — the curve passes through that cell, which stays untinted (no tint past the circle).
  const sign = (i: number, j: number): number => {
    let inside = 0;
    for (const [di, dj] of CORNERS)
      if (implicitValue((i + di) * cell, (j + dj) * cell) < 0) inside++;
    return inside === 4 ? -1 : inside === 0 ? 1 : 0;
  };
  pen.save();
  for (let pass = 0; pass < 2; pass++) {
    pen.fillStyle = pass === 0 ? colors(th).insideFill : colors(th).outsideFill;
    pen.beginPath();
    for (let i = i0; i < i1; i++) {
      for (let j = j0; j < j1; j++) {
        if (sign(i, j) !== (pass === 0 ? -1 : 1)) continue;
        const [x, y] = worldToScreen(cam, i * cell, (j + 1) * cell);
        pen.rect(x + 0.5, y + 0.5, px - 1, px - 1);
      }
    }
    pen.fill();
  }
  // Sign glyphs on every other cell, a cue besides the tint.
  pen.font = `700 ${Math.max(10, Math.min(16, px * 0.7))}px ${th.fontFamily}`;
  pen.textAlign = 'center';
  pen.textBaseline = 'middle';
  for (let i = i0; i < i1; i++) {
    for (let j = j0; j < j1; j++) {
      if (((i + j) & 1) !== 0 || sign(i, j) === 0) continue;
      const v = implicitValue((i + 0.5) * cell, (j + 0.5) * cell);
      const [x, y] = worldToScreen(cam, (i + 0.5) * cell, (j + 0.5) * cell);
      pen.fillStyle = v < 0 ? colors(th).insideInk : colors(th).outsideInk;
      pen.globalAlpha = 0.55;
      pen.fillText(v < 0 ? '−' : '+', x, y);
    }
  }
  pen.globalAlpha = 1;
  // The zero contour by marching squares on a grid three times finer: where f changes sign.
  pen.strokeStyle = th.curve;
  pen.lineWidth = 3 * k;
  pen.lineCap = 'round';
  pen.beginPath();
  const fine = cell / 3;
  const crossings: Vec2[] = [];
  const edge = (xa: number, ya: number, fa: number, xb: number, yb: number, fb: number): void => {
    const t = fa / (fa - fb);
    crossings.push(worldToScreen(cam, xa + (xb - xa) * t, ya + (yb - ya) * t));
  };
  for (let i = i0 * 3; i < i1 * 3; i++) {
    for (let j = j0 * 3; j < j1 * 3; j++) {
      const x0 = i * fine;
      const y0 = j * fine;
      const x1 = x0 + fine;
      const y1 = y0 + fine;
      const f00 = implicitValue(x0, y0);
      const f10 = implicitValue(x1, y0);
      const f11 = implicitValue(x1, y1);
      const f01 = implicitValue(x0, y1);
      crossings.length = 0;
      if (f00 < 0 !== f10 < 0) edge(x0, y0, f00, x1, y0, f10);
      if (f10 < 0 !== f11 < 0) edge(x1, y0, f10, x1, y1, f11);
      if (f11 < 0 !== f01 < 0) edge(x1, y1, f11, x0, y1, f01);
      if (f01 < 0 !== f00 < 0) edge(x0, y1, f01, x0, y0, f00);
      for (let c = 0; c + 1 < crossings.length; c += 2) {
        pen.moveTo(crossings[c]![0], crossings[c]![1]);
        pen.lineTo(crossings[c + 1]![0], crossings[c + 1]![1]);
      }
    }
  }
  pen.stroke();
  pen.restore();
  const at = worldToScreen(cam, s.probe[0], s.probe[1]);
  const v = implicitValue(s.probe[0], s.probe[1]);
  haloText(
    pen,
    `f = ${signed(v)}`,
    at[0] + 10 * k,
    at[1] + 20 * k,
    v < 0 ? colors(th).insideInk : v > 0 ? colors(th).outsideInk : th.curve,
    th.background,
    `600 ${th.fontSize + 1}px ${th.fontFamily}`,
  );
}

function drawParametric(pen: Pen, cam: Camera, th: Theme, s: RepresentationsState): void {
  const k = th.strokeScale;
  const steps = 180;
  pen.save();
  pen.lineCap = 'round';
  // The rest of the curve, still to come, faint and dotted.
  pen.strokeStyle = th.polygon;
  pen.lineWidth = 1.5 * k;
  pen.setLineDash([2 * k, 5 * k]);
  pen.beginPath();
  for (let i = 0; i <= steps; i++) {
    const [x, y] = parametricPoint((i / steps) * TAU);
    const q = worldToScreen(cam, x, y);
    if (i === 0) pen.moveTo(q[0], q[1]);
    else pen.lineTo(q[0], q[1]);
  }
  pen.stroke();
  pen.setLineDash([]);
  // The part traced so far, u from 0 to now.
  pen.strokeStyle = th.curve;
  pen.lineWidth = 3.5 * k;
  pen.beginPath();
  const n = Math.max(1, Math.ceil((s.u / TAU) * steps));
  for (let i = 0; i <= n; i++) {
    const [x, y] = parametricPoint((s.u * i) / n);
    const q = worldToScreen(cam, x, y);
    if (i === 0) pen.moveTo(q[0], q[1]);
    else pen.lineTo(q[0], q[1]);
  }
  pen.stroke();
  // The angle u at the origin, and the point's coordinates f(u), g(u) on the axes.
  const o = worldToScreen(cam, 0, 0);
  const q = parametricPoint(s.u);
  const qs = worldToScreen(cam, q[0], q[1]);
  const r = 0.55 * cam.scale;
  pen.strokeStyle = colors(th).point;
  pen.lineWidth = 2 * k;
  pen.beginPath();
  pen.arc(o[0], o[1], r, 0, -s.u, true);
  pen.stroke();
  pen.strokeStyle = th.polygon;
  pen.lineWidth = 1.25 * k;
  pen.beginPath();
  pen.moveTo(o[0], o[1]);
  pen.lineTo(qs[0], qs[1]);
  pen.stroke();
  pen.setLineDash([5 * k, 4 * k]);
  pen.strokeStyle = colors(th).point;
  pen.beginPath();
  pen.moveTo(qs[0], qs[1]);
  pen.lineTo(qs[0], o[1]);
  pen.moveTo(qs[0], qs[1]);
  pen.lineTo(o[0], qs[1]);
  pen.stroke();
  pen.restore();
  const font = `600 ${th.fontSize + 1}px ${th.fontFamily}`;
  const mid = s.u / 2;
  haloText(
    pen,
    'u',
    o[0] + Math.cos(mid) * (r + 6 * k),
    o[1] - Math.sin(mid) * (r + 6 * k) + th.fontSize / 2,
    colors(th).point,
    th.background,
    `italic ${font}`,
  );
  haloText(
    pen,
    'f(u)',
    qs[0] - 14 * k,
    o[1] + (q[1] >= 0 ? th.fontSize + 10 : -6),
    colors(th).point,
    th.background,
    font,
  );
  haloText(
    pen,
    'g(u)',
    o[0] + (q[0] >= 0 ? -42 * k : 6),
    qs[1] + 6,
    colors(th).point,
    th.background,
    font,
  );
}

/** The explicit form, its halves coloured as drawn. */
const explicitTex = (th: Theme): string => explicitCircleTex(colors(th).upper, colors(th).lower);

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
    kit.frame.body.append(h('div', { class: 'repr-grid' }, ...views.map((v) => v.element)));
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
      color: colors(theme.current()).line,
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
      yList.replaceChildren(...yValues(s.c, ys));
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
        color: colors(theme.current()).point,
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
    draw: (pen, cam, th) => drawExplicit(pen, cam, th, store.get()),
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
    draw: (pen, cam, th) => drawImplicit(pen, cam, th, store.get()),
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
    draw: (pen, cam, th) => drawParametric(pen, cam, th, store.get()),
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
