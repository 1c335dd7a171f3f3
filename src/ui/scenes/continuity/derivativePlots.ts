/**
 * Small multiples across the joints, on one shared t axis: Q(t) = (x, y), Q'(t) with the speed
 * |Q'(t)| behind it, and Q''(t). Each segment is drawn on its own, in its colour, so at a
 * joint the left segment's value (a disc) and the right one's (a ring) are drawn separately:
 * a jump shows as a gap between them, bridged by a dotted line. Drag on the plots (or use the
 * arrow keys) to move t.
 */
import type { JointReport } from '../../../math';
import { formatDecimal, formatPoint } from '../../../math';
import { tickLabel } from '../../../render/drawGrid';
import type { Theme } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import { haloText } from '../../../render/shapes';
import { createSurface } from '../../../render/surface';
import { Disposer, h } from '../../kit/dom';
import { registerFigurePart } from '../../kit/exportSources';
import { scrubT } from '../../parts/plotScrub';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
import { textWidth } from '../../kit/textWidth';
import type { ChainCurves } from './chainCurves';
import { JOINT_COLOR, segmentColor } from './chainFigure';
import type { ChainState } from './chainState';
import { locate } from './chainState';
import { jointReports } from './jointReports';
import { curvePixelsIn, placeVerdict } from './verdictPlace';

export interface DerivativePlots {
  readonly element: HTMLElement;
  draw(): void;
  destroy(): void;
}

const PANELS = [
  { order: 0, title: 'Q(t) = (x(t), y(t))', short: 'Q(t)' },
  { order: 1, title: 'Q′(t) = (x′, y′) and the speed |Q′|', short: 'Q′(t), |Q′|' },
  { order: 2, title: 'Q″(t) = (x″, y″)', short: 'Q″(t)' },
] as const;

/** Plot samples per segment: enough to be smooth, a few px apart at most. */
function plotSamples(n: number, plotWidth: number): number {
  return Math.max(3, Math.min(48, Math.ceil(plotWidth / n / 4)));
}

/** A 1, 2 or 5 × 10^k step near span / count. */
function niceStep(span: number, count: number): number {
  const raw = span / count;
  if (!(raw > 0) || !Number.isFinite(raw)) return 1;
  const power = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / power;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * power;
}

const SOLID: number[] = [];
const value = new Float64Array(2);
const other = new Float64Array(2);

export function createDerivativePlots(
  store: Store<ChainState>,
  curves: ChainCurves,
  figureTheme: FigureTheme,
): DerivativePlots {
  const disposer = new Disposer();
  const canvas = h('canvas', { class: 'plot-canvas', 'aria-hidden': 'true' });
  const cursor = h('div', {
    class: 'plot-slider',
    role: 'slider',
    tabindex: 0,
    'aria-valuemin': 0,
    'aria-label': 't on the plots',
  });
  const stage = h('div', { class: 'plot-stage continuity-plot-stage' }, canvas, cursor);
  const swatch = (cls: string): HTMLElement =>
    h('span', { class: `swatch ${cls}`, 'aria-hidden': 'true' });
  const legend = h(
    'ul',
    { class: 'plot-legend continuity-plot-legend' },
    h('li', {}, swatch('swatch-x'), 'x: solid'),
    h('li', {}, swatch('swatch-dashed swatch-y'), 'y: dashed'),
    h('li', {}, swatch('swatch-speed'), 'speed |Q′|: grey band'),
    h(
      'li',
      {},
      h('span', { class: 'marker-pair', 'aria-hidden': 'true', text: '● ○' }),
      'at a joint: the left segment’s end (disc) and the right one’s start (ring)',
    ),
  );
  const readout = h('p', { class: 'plot-readout', 'aria-live': 'off' });
  const element = h('div', { class: 'derivative-plots' }, stage, legend, readout);

  const surface = createSurface(canvas, () => draw());
  disposer.add(() => surface.destroy());
  registerFigurePart(canvas, {
    size: () => ({ width: surface.width, height: surface.height }),
    draw: (pen) => paint(pen),
  });

  function layout(th: Theme): {
    left: number;
    right: number;
    top: number;
    panelHeight: number;
    gap: number;
    axisY: number;
  } {
    const left = Math.round(th.fontSize * 4);
    const right = 12;
    const top = 4;
    const bottom = th.fontSize + 12;
    const gap = Math.round(th.fontSize * 0.9);
    const panelHeight = Math.max(24, (surface.height - top - bottom - 2 * gap) / 3);
    return { left, right, top, panelHeight, gap, axisY: top + 3 * panelHeight + 2 * gap };
  }

  function draw(): void {
    if (surface.width < 2 || curves.count === 0) return;
    const pen = surface.begin();
    pen.clearRect(0, 0, surface.width, surface.height);
    paint(pen);
  }

  /** The three panels at the canvas's size, onto the screen or an export's pen. */
  function paint(pen: Pen): void {
    const s = store.get();
    const n = curves.count;
    if (n === 0) return;
    const th = figureTheme.current();
    const k = th.strokeScale;
    pen.fillStyle = th.background;
    pen.fillRect(0, 0, surface.width, surface.height);
    const { left, right, top, panelHeight, gap, axisY } = layout(th);
    const plotWidth = surface.width - left - right;
    const X = (t: number): number => left + (t / n) * plotWidth;
    const samples = plotSamples(n, plotWidth);
    const font = `${th.fontSize}px ${th.fontFamily}`;
    const dashed = [7 * k, 4 * k];
    // Where each panel's verdict went (CSS px, "x,y,w,h;…"): for tests, as the curves move.
    const verdicts: string[] = [];

    const boxes: string[] = [];
    PANELS.forEach((panel, p) => {
      const y0 = top + p * (panelHeight + gap);
      const y1 = y0 + panelHeight;
      const order = panel.order;
      // The range over every segment (and the speed in the velocity panel), 0 always shown.
      let min = 0;
      let max = 0;
      for (let seg = 0; seg < n; seg++) {
        for (let i = 0; i < samples; i++) {
          curves.at(seg, i / (samples - 1), order, value);
          const a = value[0]!;
          const b = value[1]!;
          min = Math.min(min, a, b);
          max = Math.max(max, a, b);
          if (order === 1) max = Math.max(max, Math.hypot(a, b));
        }
      }
      if (max - min < 1e-9) {
        max += 1;
        min -= 1;
      }
      const pad = (max - min) * 0.08;
      min -= pad;
      max += pad;
      const step = niceStep(max - min, 3);
      const Y = (v: number): number => y1 - ((v - min) / (max - min)) * (y1 - y0);

      drawFrame(pen, th, left, surface.width - right, y0, y1, min, max, step, Y, font);

      // The joints: a dashed vertical at each t = j.
      pen.save();
      pen.strokeStyle = JOINT_COLOR;
      pen.globalAlpha = 0.8;
      pen.lineWidth = 1.25 * k;
      pen.setLineDash([4, 4]);
      pen.beginPath();
      if (n <= 200) {
        for (let j = 1; j < n; j++) {
          const x = Math.round(X(j)) + 0.5;
          pen.moveTo(x, y0);
          pen.lineTo(x, y1);
        }
      }
      pen.stroke();
      pen.restore();

      // The speed |Q'| as a grey band behind x' and y'.
      if (order === 1) {
        pen.save();
        pen.strokeStyle = th.polygon;
        pen.globalAlpha = 0.45;
        pen.lineWidth = 6 * k;
        pen.lineCap = 'butt';
        pen.beginPath();
        for (let seg = 0; seg < n; seg++) {
          for (let i = 0; i < samples; i++) {
            const u = i / (samples - 1);
            curves.at(seg, u, 1, value);
            const px = X(seg + u);
            const py = Y(Math.hypot(value[0]!, value[1]!));
            if (i === 0) pen.moveTo(px, py);
            else pen.lineTo(px, py);
          }
        }
        pen.stroke();
        pen.restore();
      }

      // x solid, y dashed, each segment in its colour and drawn on its own (a subpath each,
      // one path per colour, so a thousand segments are still a handful of strokes).
      pen.save();
      pen.lineWidth = 2.25 * k;
      pen.lineJoin = 'round';
      for (let c = 0; c < 2; c++) {
        pen.setLineDash(c === 0 ? SOLID : dashed);
        for (let parity = 0; parity < 2; parity++) {
          pen.strokeStyle = segmentColor(parity, th);
          pen.beginPath();
          for (let seg = parity; seg < n; seg += 2) {
            for (let i = 0; i < samples; i++) {
              const u = i / (samples - 1);
              curves.at(seg, u, order, value);
              const px = X(seg + u);
              const py = Y(value[c]!);
              if (i === 0) pen.moveTo(px, py);
              else pen.lineTo(px, py);
            }
          }
          pen.stroke();
        }
      }
      pen.restore();

      // Both sides of each joint: a disc for where the left segment ends, a ring for where the
      // right one starts; a dotted bridge where the math core sees a jump (continuityAt, the
      // same verdict as the badges), drawn when the two are more than a pixel apart.
      const reports = jointReports(s.basis, s.segments);
      let jumps = 0;
      let firstJump = 0;
      for (let j = 1; j < n; j++) {
        if (reports[j - 1]?.coincide[order] === false && jumps++ === 0) firstJump = j;
      }
      if (n <= 64) drawJointMarks(pen, th, curves, reports, order, X, Y);
      // Title, and whether this derivative is continuous: text and mark, not colour alone.
      const titleFont = `600 ${th.fontSize}px ${th.fontFamily}`;
      // Narrow plots (phones) keep the short names, so the verdict on the right stays clear.
      const title = plotWidth < 30 * th.fontSize ? panel.short : panel.title;
      haloText(pen, title, left + 6, y0 + th.fontSize + 5, th.label, th.background, titleFont);
      const verdict =
        jumps === 0
          ? '✓ continuous'
          : jumps === 1
            ? `✗ jumps at t = ${firstJump}`
            : `✗ jumps at ${jumps} joints`;
      verdicts.push(`${panel.short}: ${verdict}`);
      // Where the curves are not, so no line runs through the words.
      const spot = placeVerdict(
        textWidth(verdict, titleFont) + 6,
        th.fontSize + 6,
        { x0: left, x1: surface.width - right, y0, y1 },
        left + 6 + textWidth(title, titleFont),
        (box) => curvePixelsIn(curves, box, { n, left, plotWidth, order, Y }),
      );
      pen.save();
      pen.font = titleFont;
      pen.textAlign = 'left';
      pen.textBaseline = 'top';
      pen.fillStyle = th.background;
      pen.globalAlpha = 0.85;
      pen.fillRect(spot.x, spot.y, spot.w, spot.h);
      boxes.push([spot.x, spot.y, spot.w, spot.h].map((v) => Math.round(v)).join(','));
      pen.globalAlpha = 1;
      pen.fillStyle = jumps === 0 ? th.label : th.curve;
      pen.fillText(verdict, spot.x + 3, spot.y + 3);
      pen.restore();

      // The cursor's values in this panel.
      const { segment, u } = locate(s.t, n);
      curves.at(segment, u, order, value);
      pen.save();
      pen.fillStyle = segmentColor(segment, th);
      pen.strokeStyle = th.background;
      pen.lineWidth = 1.5;
      for (let c = 0; c < 2; c++) {
        pen.beginPath();
        pen.arc(X(s.t), Y(value[c]!), 4 * k, 0, Math.PI * 2);
        pen.fill();
        pen.stroke();
      }
      pen.restore();
    });

    // What each panel says, for tests and for authors checking a state (the canvas is hidden
    // from screen readers, whose words come from the badges and the table).
    const said = verdicts.join('; ');
    if (stage.dataset.verdicts !== said) stage.dataset.verdicts = said;
    // And where each verdict was placed (canvas px: x,y,w,h), for the test that no line crosses it.
    const placed = boxes.join(';');
    if (canvas.dataset.verdictBoxes !== placed) canvas.dataset.verdictBoxes = placed;

    // The shared t axis and the cursor through every panel.
    pen.save();
    pen.fillStyle = th.label;
    pen.font = font;
    pen.textAlign = 'center';
    pen.textBaseline = 'top';
    const tStep = n <= 4 ? 0.5 : niceStep(n, 8);
    for (let i = 0; i * tStep <= n + 1e-9; i++) {
      const t = i * tStep;
      pen.fillText(formatDecimal(t), X(t), axisY + 4);
    }
    pen.strokeStyle = th.curve;
    pen.lineWidth = 1.5 * k;
    const cx = Math.round(X(s.t)) + 0.5;
    pen.beginPath();
    pen.moveTo(cx, top);
    pen.lineTo(cx, axisY);
    pen.stroke();
    pen.restore();
    pen.save();
    pen.font = `italic ${th.fontSize + 1}px ${th.fontFamily}`;
    pen.fillStyle = th.label;
    pen.textAlign = 'right';
    pen.textBaseline = 'top';
    pen.fillText('t', left - th.fontSize * 1.6, axisY + 3);
    pen.restore();
  }

  function show(s: ChainState): void {
    const n = s.segments.length;
    cursor.setAttribute('aria-valuemax', String(n));
    cursor.setAttribute('aria-valuenow', String(s.t));
    const { segment, u } = locate(s.t, n);
    cursor.setAttribute(
      'aria-valuetext',
      `t = ${formatDecimal(s.t)}, segment ${segment + 1} at u = ${formatDecimal(u)}`,
    );
    if (curves.count === 0) return;
    curves.at(segment, u, 0, value);
    const q = formatPoint(value);
    curves.at(segment, u, 1, value);
    const v = formatPoint(value);
    const speed = formatDecimal(Math.hypot(value[0]!, value[1]!));
    curves.at(segment, u, 2, value);
    const a = formatPoint(value);
    readout.textContent = `At t = ${formatDecimal(s.t)} (segment ${segment + 1}, u = ${formatDecimal(u)}): Q = ${q}, Q′ = ${v}, |Q′| = ${speed}, Q″ = ${a}.`;
  }

  // Drag on the plots, or the keys on their cursor, move t along the whole chain.
  scrubT(disposer, {
    stage,
    cursor,
    tAt(x) {
      const { left, right } = layout(figureTheme.current());
      return ((x - left) / (surface.width - left - right)) * store.get().segments.length;
    },
    tMax: () => store.get().segments.length,
    setT: (next) => store.set((s) => ({ ...s, playing: false, t: next(s.t) })),
  });
  disposer.add(figureTheme.onChange(() => draw()));

  show(store.get());
  return {
    element,
    draw() {
      show(store.get());
      draw();
    },
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}

/** At each joint: the left segment's end (a disc), the right one's start (a ring), a jump's bridge. */
function drawJointMarks(
  pen: Pen,
  th: Theme,
  curves: ChainCurves,
  reports: readonly JointReport[],
  order: 0 | 1 | 2,
  X: (t: number) => number,
  Y: (v: number) => number,
): void {
  const k = th.strokeScale;
  pen.save();
  for (let j = 1; j <= reports.length; j++) {
    curves.at(j - 1, 1, order, value);
    curves.at(j, 0, order, other);
    const x = X(j);
    const jumped = reports[j - 1]?.coincide[order] === false;
    for (let c = 0; c < 2; c++) {
      const yl = Y(value[c]!);
      const yr = Y(other[c]!);
      if (jumped && Math.abs(yl - yr) > 1) {
        pen.strokeStyle = th.curve;
        pen.lineWidth = 1.5 * k;
        pen.setLineDash([2, 3]);
        pen.beginPath();
        pen.moveTo(x, yl);
        pen.lineTo(x, yr);
        pen.stroke();
        pen.setLineDash([]);
      }
      pen.lineWidth = 2 * k;
      pen.fillStyle = th.background;
      pen.strokeStyle = segmentColor(j, th);
      pen.beginPath();
      pen.arc(x, yr, 4.5 * k, 0, Math.PI * 2);
      pen.fill();
      pen.stroke();
      pen.fillStyle = segmentColor(j - 1, th);
      pen.beginPath();
      pen.arc(x, yl, 3 * k, 0, Math.PI * 2);
      pen.fill();
    }
  }
  pen.restore();
}

/** A panel's box, its horizontal grid at `step`, the zero line and the value labels. */
function drawFrame(
  pen: Pen,
  th: Theme,
  x0: number,
  x1: number,
  y0: number,
  y1: number,
  min: number,
  max: number,
  step: number,
  Y: (v: number) => number,
  font: string,
): void {
  pen.save();
  pen.lineWidth = 1;
  pen.strokeStyle = th.gridMinor;
  pen.beginPath();
  for (let v = Math.ceil(min / step) * step; v <= max; v += step) {
    const y = Math.round(Y(v)) + 0.5;
    pen.moveTo(x0, y);
    pen.lineTo(x1, y);
  }
  pen.stroke();
  pen.strokeStyle = th.gridMajor;
  pen.beginPath();
  pen.rect(x0 + 0.5, y0 + 0.5, x1 - x0 - 1, y1 - y0 - 1);
  pen.stroke();
  pen.strokeStyle = th.axis;
  pen.lineWidth = 1.25 * th.strokeScale;
  pen.beginPath();
  const zero = Math.round(Y(0)) + 0.5;
  pen.moveTo(x0, zero);
  pen.lineTo(x1, zero);
  pen.stroke();
  pen.fillStyle = th.label;
  pen.font = font;
  pen.textAlign = 'right';
  pen.textBaseline = 'middle';
  const labelStep = (y1 - y0) / ((max - min) / step) < th.fontSize * 1.8 ? step * 2 : step;
  for (let v = Math.ceil(min / labelStep) * labelStep; v <= max; v += labelStep) {
    const y = Y(v);
    // A label at the very edge would run into the next panel's.
    if (y < y0 + th.fontSize * 0.6 || y > y1 - th.fontSize * 0.6) continue;
    pen.fillText(tickLabel(v, labelStep), x0 - 6, y);
  }
  pen.restore();
}
