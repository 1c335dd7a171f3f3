/**
 * The Bernstein plot: B_{0,n} … B_{n,n} over t ∈ [0, 1] as lines (maxima marked at i/n) or as
 * stacked areas filling the unit square (Σ B_i = 1), with a t cursor to drag or move by
 * keyboard, and the chosen function's mirror pair B_{n−i,n} drawn against it.
 */
import { drawPlotFrame } from '../../../render/plotFrame';
import { bernstein, formatDecimal } from '../../../math';
import type { Theme } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import { createSurface } from '../../../render/surface';
import { haloText } from '../../../render/shapes';
import { Disposer, h } from '../../kit/dom';
import { registerFigurePart } from '../../kit/exportSources';
import type { FigureTheme } from '../../kit/figureTheme';
import { scrubT } from '../../parts/plotScrub';
import type { Store } from '../../kit/store';
import type { BernsteinState } from './state';
import { functionColor, functionDash, maximumAt, subscriptLabel } from './state';

const SAMPLES = 241;

export interface BernsteinPlot {
  readonly element: HTMLElement;
  render(): void;
  destroy(): void;
}

/** values[i][k] = B_{i,n}(k / (SAMPLES − 1)), computed once per degree. */
const cache = new Map<number, Float64Array[]>();
function samplesOf(n: number): Float64Array[] {
  let v = cache.get(n);
  if (!v) {
    v = Array.from({ length: n + 1 }, (_, i) => {
      const row = new Float64Array(SAMPLES);
      for (let k = 0; k < SAMPLES; k++) row[k] = bernstein(n, i, k / (SAMPLES - 1));
      return row;
    });
    cache.set(n, v);
  }
  return v;
}

export function createBernsteinPlot(
  store: Store<BernsteinState>,
  figureTheme: FigureTheme,
): BernsteinPlot {
  const disposer = new Disposer();
  const canvas = h('canvas', { class: 'plot-canvas', 'aria-hidden': 'true' });
  const cursor = h('div', {
    class: 'plot-slider',
    role: 'slider',
    tabindex: 0,
    'aria-valuemin': 0,
    'aria-valuemax': 1,
    'aria-label': 't on the Bernstein plot',
  });
  const element = h('div', { class: 'plot-stage bern-stage' }, canvas, cursor);
  const surface = createSurface(canvas, () => render());
  disposer.add(() => surface.destroy());
  // Drawn at the canvas's own size: the layout below reads it from the surface.
  registerFigurePart(canvas, {
    size: () => ({ width: surface.width, height: surface.height }),
    draw: (pen) => draw(pen, figureTheme.current(), store.get()),
  });

  function layout(th: Theme): { x0: number; x1: number; y0: number; y1: number } {
    return {
      x0: th.fontSize * 3.4,
      x1: surface.width - th.fontSize * 1.6,
      y0: surface.height - th.fontSize * 2.9,
      y1: th.fontSize * 2.4,
    };
  }

  function render(): void {
    if (surface.width < 2) return;
    const s = store.get();
    const th = figureTheme.current();
    const pen = surface.begin();
    pen.clearRect(0, 0, surface.width, surface.height);
    draw(pen, th, s);
    const values = Array.from({ length: s.n + 1 }, (_, i) => formatDecimal(bernstein(s.n, i, s.t)));
    cursor.setAttribute('aria-valuenow', formatDecimal(s.t));
    cursor.setAttribute('aria-valuetext', `t = ${formatDecimal(s.t)}; values ${values.join(', ')}`);
  }

  function draw(pen: Pen, th: Theme, s: BernsteinState): void {
    const k = th.strokeScale;
    const dark = th.dark;
    const { x0, x1, y0, y1 } = layout(th);
    const X = (t: number): number => x0 + t * (x1 - x0);
    const Y = (v: number): number => y0 - v * (y0 - y1);
    const n = s.n;
    const data = samplesOf(n);
    const emphasis = s.hover ?? s.focus;
    const mirror = n - emphasis;
    const isPair = (i: number): boolean => i === emphasis || i === mirror;

    pen.fillStyle = th.background;
    pen.fillRect(0, 0, surface.width, surface.height);
    // Grid: t in tenths, values in quarters.
    drawPlotFrame(pen, { x0, x1, y0, y1, X, Y, lo: 0.25, hi: 1 }, th, 0.25);
    // The mirror of the symmetry B_i(t) = B_{n−i}(1 − t).
    pen.save();
    pen.strokeStyle = th.polygon;
    pen.setLineDash([3, 4]);
    pen.beginPath();
    pen.moveTo(Math.round(X(0.5)) + 0.5, y1 - 6);
    pen.lineTo(Math.round(X(0.5)) + 0.5, y0);
    pen.stroke();
    pen.restore();

    // Axis labels; the t axis is ticked at every i/n, where the maxima sit.
    pen.fillStyle = th.label;
    pen.font = `${th.fontSize}px ${th.fontFamily}`;
    pen.textAlign = 'right';
    pen.textBaseline = 'middle';
    for (const v of [0, 0.25, 0.5, 0.75, 1]) pen.fillText(formatDecimal(v), x0 - 6, Y(v));
    pen.textAlign = 'center';
    pen.textBaseline = 'top';
    const labelEvery = n <= 8 ? 1 : n <= 12 ? 2 : 4;
    pen.strokeStyle = th.axis;
    pen.lineWidth = 1.25 * k;
    pen.beginPath();
    for (let i = 0; i <= n; i++) {
      const x = Math.round(X(i / n)) + 0.5;
      pen.moveTo(x, Y(0));
      pen.lineTo(x, Y(0) + 5 * k);
    }
    pen.stroke();
    for (let i = 0; i <= n; i++) {
      if (i % labelEvery !== 0 && i !== n) continue;
      pen.fillText(maximumAt(n, i).toString(), X(i / n), Y(0) + 7 * k);
    }
    pen.font = `italic ${th.fontSize + 1}px ${th.fontFamily}`;
    pen.textAlign = 'left';
    pen.fillText('t', x1 + 5, Y(0) - th.fontSize / 2 - 2);

    if (s.stacked) drawStacked(pen, th, s, data, X, Y, isPair);
    else drawLines(pen, th, s, data, X, Y, isPair, dark);

    // The cursor.
    const cx = X(s.t);
    pen.save();
    pen.strokeStyle = th.curve;
    pen.lineWidth = 1.5 * k;
    pen.beginPath();
    pen.moveTo(cx, y1 - 4);
    pen.lineTo(cx, y0);
    pen.stroke();
    pen.restore();
    haloText(
      pen,
      `t = ${formatDecimal(s.t)}`,
      cx > (x0 + x1) / 2 ? cx - 8 - 7 * th.fontSize * 0.6 : cx + 6,
      y1 - 6,
      th.curve,
      th.background,
      `600 ${th.fontSize + 1}px ${th.fontFamily}`,
    );
  }

  type Map1 = (v: number) => number;

  function path(pen: Pen, row: Float64Array, X: Map1, Y: Map1): void {
    pen.beginPath();
    for (let q = 0; q < SAMPLES; q++) {
      const px = X(q / (SAMPLES - 1));
      const py = Y(row[q]!);
      if (q === 0) pen.moveTo(px, py);
      else pen.lineTo(px, py);
    }
  }

  function drawLines(
    pen: Pen,
    th: Theme,
    s: BernsteinState,
    data: Float64Array[],
    X: Map1,
    Y: Map1,
    isPair: (i: number) => boolean,
    dark: boolean,
  ): void {
    const k = th.strokeScale;
    const n = s.n;
    const emphasis = s.hover ?? s.focus;
    const mirror = n - emphasis;
    // Others first, lighter; the chosen pair on top.
    const order = [...data.keys()].sort((a, b) => Number(isPair(a)) - Number(isPair(b)));
    for (const i of order) {
      const pair = isPair(i);
      pen.save();
      pen.strokeStyle = functionColor(n, i, dark);
      pen.globalAlpha = pair ? 1 : 0.55;
      pen.lineWidth = (pair ? 3.5 : 2) * k;
      pen.lineCap = 'round';
      pen.lineJoin = 'round';
      pen.setLineDash(functionDash(i).map((d) => d * k));
      path(pen, data[i]!, X, Y);
      pen.stroke();
      pen.restore();
    }
    // Maxima at t = i/n: a dot and a label on each peak.
    const font = `700 ${th.fontSize + 1}px ${th.fontFamily}`;
    for (let i = 0; i <= n; i++) {
      const t = i / n;
      const v = bernstein(n, i, t);
      const px = X(t);
      const py = Y(v);
      const color = functionColor(n, i, dark);
      pen.save();
      pen.fillStyle = color;
      pen.strokeStyle = th.background;
      pen.lineWidth = 2;
      pen.beginPath();
      pen.arc(px, py, (isPair(i) ? 5.5 : 4) * k, 0, Math.PI * 2);
      pen.fill();
      pen.stroke();
      pen.restore();
      const label = subscriptLabel(i);
      const w = label.length * (th.fontSize + 1) * 0.6;
      const lx = Math.min(Math.max(px - w / 2, 2), surface.width - w - 2);
      haloText(pen, label, lx, py - 8 * k, color, th.background, font);
    }
    // The chosen pair's peaks, with their value and the drop to t = i/n.
    for (const i of new Set([emphasis, mirror])) {
      const t = i / n;
      const v = bernstein(n, i, t);
      const color = functionColor(n, i, dark);
      pen.save();
      pen.strokeStyle = color;
      pen.lineWidth = 1.25 * k;
      pen.setLineDash([2, 3]);
      pen.beginPath();
      pen.moveTo(X(t), Y(v));
      pen.lineTo(X(t), Y(0));
      pen.stroke();
      pen.restore();
    }
    // Symmetry at the cursor: B_i(t) and B_{n−i}(1 − t) stand at the same height.
    const a = bernstein(n, emphasis, s.t);
    const ax = X(s.t);
    const bx = X(1 - s.t);
    const ay = Y(a);
    pen.save();
    pen.strokeStyle = th.curve;
    pen.lineWidth = 1.25 * k;
    pen.setLineDash([6, 4]);
    pen.beginPath();
    pen.moveTo(ax, ay);
    pen.lineTo(bx, ay);
    pen.stroke();
    pen.setLineDash([]);
    for (const [x, i] of [
      [ax, emphasis],
      [bx, mirror],
    ] as const) {
      pen.fillStyle = th.background;
      pen.strokeStyle = functionColor(n, i, dark);
      pen.lineWidth = 3 * k;
      pen.beginPath();
      pen.arc(x, ay, 5.5 * k, 0, Math.PI * 2);
      pen.fill();
      pen.stroke();
    }
    pen.restore();
    // The other values at t, small, on the cursor.
    for (let i = 0; i <= n; i++) {
      if (i === emphasis) continue;
      pen.save();
      pen.fillStyle = functionColor(n, i, dark);
      pen.beginPath();
      pen.arc(ax, Y(bernstein(n, i, s.t)), 3 * k, 0, Math.PI * 2);
      pen.fill();
      pen.restore();
    }
  }

  function drawStacked(
    pen: Pen,
    th: Theme,
    s: BernsteinState,
    data: Float64Array[],
    X: Map1,
    Y: Map1,
    isPair: (i: number) => boolean,
  ): void {
    const k = th.strokeScale;
    const n = s.n;
    const dark = th.dark;
    const below = new Float64Array(SAMPLES);
    const above = new Float64Array(SAMPLES);
    for (let i = 0; i <= n; i++) {
      const row = data[i]!;
      for (let q = 0; q < SAMPLES; q++) above[q] = below[q]! + row[q]!;
      const color = functionColor(n, i, dark);
      pen.save();
      pen.beginPath();
      for (let q = 0; q < SAMPLES; q++) {
        const px = X(q / (SAMPLES - 1));
        if (q === 0) pen.moveTo(px, Y(above[q]!));
        else pen.lineTo(px, Y(above[q]!));
      }
      for (let q = SAMPLES - 1; q >= 0; q--) pen.lineTo(X(q / (SAMPLES - 1)), Y(below[q]!));
      pen.closePath();
      pen.fillStyle = color;
      pen.globalAlpha = isPair(i) ? 0.85 : 0.5;
      pen.fill();
      pen.globalAlpha = 1;
      pen.strokeStyle = th.background;
      pen.lineWidth = 1.25;
      pen.stroke();
      pen.restore();
      // The band's label where it is thickest: at t = i/n.
      const q = Math.round((i / n) * (SAMPLES - 1));
      const mid = (above[q]! + below[q]!) / 2;
      if ((above[q]! - below[q]!) * (Y(0) - Y(1)) > th.fontSize + 4) {
        const label = subscriptLabel(i);
        const w = label.length * (th.fontSize + 1) * 0.6;
        const lx = Math.min(Math.max(X(i / n) - w / 2, X(0) + 2), X(1) - w - 2);
        haloText(
          pen,
          label,
          lx,
          Y(mid) + th.fontSize / 2,
          th.curve,
          th.background,
          `700 ${th.fontSize + 1}px ${th.fontFamily}`,
        );
      }
      below.set(above);
    }
    // The stack's top is exactly 1 for every t.
    pen.save();
    pen.strokeStyle = th.curve;
    pen.lineWidth = 2.5 * k;
    pen.beginPath();
    pen.moveTo(X(0), Y(1));
    pen.lineTo(X(1), Y(1));
    pen.stroke();
    pen.restore();
    haloText(
      pen,
      'Σ Bᵢ(t) = 1',
      X(0) + 6,
      Y(1) - 6,
      th.curve,
      th.background,
      `700 ${th.fontSize + 1}px ${th.fontFamily}`,
    );
    // Boundaries at the cursor: the running sums up to 1.
    let sum = 0;
    const cx = X(s.t);
    for (let i = 0; i <= n; i++) {
      sum += bernstein(n, i, s.t);
      pen.save();
      pen.fillStyle = th.curve;
      pen.beginPath();
      pen.arc(cx, Y(sum), 3 * k, 0, Math.PI * 2);
      pen.fill();
      pen.restore();
    }
  }

  // Pointer: a drag sets t (the one scrubber of every plot); hovering picks the function under it.
  let rect = { left: 0, top: 0 };
  const scrub = scrubT(disposer, {
    stage: element,
    cursor,
    tAt(x) {
      const { x0, x1 } = layout(figureTheme.current());
      return (x - x0) / (x1 - x0);
    },
    tMax: () => 1,
    setT: (next) => store.set((s) => ({ ...s, t: next(s.t) })),
  });
  function pick(clientX: number, clientY: number): number | undefined {
    const s = store.get();
    const th = figureTheme.current();
    const { x0, x1, y0, y1 } = layout(th);
    const t = Math.min(1, Math.max(0, (clientX - rect.left - x0) / (x1 - x0)));
    const y = clientY - rect.top;
    const Y = (v: number): number => y0 - v * (y0 - y1);
    if (s.stacked) {
      let sum = 0;
      for (let i = 0; i <= s.n; i++) {
        const next = sum + bernstein(s.n, i, t);
        if (y <= Y(sum) && y >= Y(next)) return i;
        sum = next;
      }
      return undefined;
    }
    let best: number | undefined;
    let bestDistance = 14 * th.strokeScale;
    for (let i = 0; i <= s.n; i++) {
      const d = Math.abs(Y(bernstein(s.n, i, t)) - y);
      if (d < bestDistance) {
        bestDistance = d;
        best = i;
      }
    }
    return best;
  }
  disposer.listen(element, 'pointermove', (e) => {
    const ev = e as PointerEvent;
    if (scrub.dragging() || ev.pointerType === 'touch') return;
    const r = element.getBoundingClientRect();
    rect = { left: r.left, top: r.top };
    const hover = pick(ev.clientX, ev.clientY);
    if (hover !== store.get().hover) store.set((s) => ({ ...s, hover }));
  });
  disposer.listen(element, 'pointerleave', () => {
    if (store.get().hover !== undefined) store.set((s) => ({ ...s, hover: undefined }));
  });
  disposer.add(figureTheme.onChange(() => render()));

  return {
    element,
    render,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
