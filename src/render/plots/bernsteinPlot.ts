/**
 * The Bernstein plot: B_{0,n} … B_{n,n} over t ∈ [0, 1] as lines (maxima marked at i/n) or as
 * stacked areas filling the unit square (Σ B_i = 1), the t cursor, and the chosen function's
 * mirror pair B_{n−i,n} drawn against it. Also the colours of the n + 1 functions, which the
 * scene's legend and formulas wear too.
 */
import { Rational, bernstein, formatDecimal } from '../../math';
import { GEOMETRY_COLORS, GEOMETRY_DASHES } from '../palette';
import type { Theme } from '../palette';
import type { Pen } from '../pen';
import { haloText } from '../shapes';
import { drawPlotFrame } from './plotFrame';
import { circlePath, ringedDot, strokeLine } from '../marks';

// Viridis, a perceptually uniform sequential map readable with the common colour-vision
// deficiencies; its darkest end is dropped on dark pages and its palest on light ones.
const VIRIDIS = [
  '#440154',
  '#482475',
  '#414487',
  '#355f8d',
  '#2a788e',
  '#21918c',
  '#22a884',
  '#44bf70',
  '#7ad151',
  '#bddf26',
  '#fde725',
].map((hex) => [1, 3, 5].map((k) => parseInt(hex.slice(k, k + 2), 16)) as [number, number, number]);

function viridis(x: number): string {
  const at = Math.max(0, Math.min(1, x)) * (VIRIDIS.length - 1);
  const k = Math.min(VIRIDIS.length - 2, Math.floor(at));
  const f = at - k;
  const a = VIRIDIS[k]!;
  const b = VIRIDIS[k + 1]!;
  const hex = (j: 0 | 1 | 2): string =>
    Math.round(a[j] + (b[j] - a[j]) * f)
      .toString(16)
      .padStart(2, '0');
  return `#${hex(0)}${hex(1)}${hex(2)}`;
}

/**
 * The colour of B_{i,n}: for n ≤ 3 the Okabe–Ito colours of the lecture's P1…P4 (so the cubic
 * case matches the Bezier views), beyond that evenly spaced steps of viridis.
 */
export function functionColor(n: number, i: number, dark: boolean): string {
  if (n <= 3) return GEOMETRY_COLORS[i] ?? GEOMETRY_COLORS[0];
  const [lo, hi] = dark ? [0.3, 1] : [0, 0.84];
  return viridis(lo + ((hi - lo) * i) / n);
}

/** Dash pattern of B_{i,n}, cycling solid, dashed, dotted, dash-dot: a cue besides colour. */
export const functionDash = (i: number): readonly number[] => GEOMETRY_DASHES[i % 4] ?? [];

/** B₀, B₁₂: a short canvas label with Unicode subscripts. */
export function subscriptLabel(i: number): string {
  const SUB = '₀₁₂₃₄₅₆₇₈₉';
  return `B${String(i)
    .split('')
    .map((d) => SUB[Number(d)])
    .join('')}`;
}

const SAMPLES = 241;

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

type Map1 = (v: number) => number;

export interface PlotBox {
  /** The t axis from x0 (t = 0) to x1 (t = 1); value 0 at y0, value 1 at y1. */
  readonly x0: number;
  readonly x1: number;
  readonly y0: number;
  readonly y1: number;
}

/** Where the unit square sits on a `width` × `height` canvas (pointer hits read it too). */
export function bernsteinPlotBox(width: number, height: number, th: Theme): PlotBox {
  return {
    x0: th.fontSize * 3.4,
    x1: width - th.fontSize * 1.6,
    y0: height - th.fontSize * 2.9,
    y1: th.fontSize * 2.4,
  };
}

/** Screen y of a value: 0 at the box's foot, 1 at its top. */
const valueY =
  (box: PlotBox): Map1 =>
  (value) =>
    box.y0 - value * (box.y0 - box.y1);

/**
 * The function drawn at (t, y), y in CSS px: in the stack, the band holding y; as lines, the
 * nearest curve within 14 px (more when projected); undefined where there is none.
 */
export function bernsteinAt(
  box: PlotBox,
  th: Theme,
  v: Pick<BernsteinPlotValues, 'n' | 'stacked'>,
  t: number,
  y: number,
): number | undefined {
  const Y = valueY(box);
  if (v.stacked) {
    let sum = 0;
    for (let i = 0; i <= v.n; i++) {
      const next = sum + bernstein(v.n, i, t);
      if (y <= Y(sum) && y >= Y(next)) return i;
      sum = next;
    }
    return undefined;
  }
  let best: number | undefined;
  let bestDistance = 14 * th.strokeScale;
  for (let i = 0; i <= v.n; i++) {
    const d = Math.abs(Y(bernstein(v.n, i, t)) - y);
    if (d < bestDistance) {
      bestDistance = d;
      best = i;
    }
  }
  return best;
}

export interface BernsteinPlotValues {
  /** The degree: n + 1 functions. */
  readonly n: number;
  readonly t: number;
  /** The function drawn strongest, with its mirror B_{n−i,n}. */
  readonly emphasis: number;
  /** Stacked areas instead of lines. */
  readonly stacked: boolean;
}

/** What the pieces of the plot share. */
interface Plot extends BernsteinPlotValues {
  readonly pen: Pen;
  readonly th: Theme;
  readonly width: number;
  readonly box: PlotBox;
  readonly X: Map1;
  readonly Y: Map1;
  readonly data: Float64Array[];
  readonly color: (i: number) => string;
  /** The chosen function or its mirror. */
  readonly isPair: (i: number) => boolean;
}

export function drawBernsteinPlot(
  pen: Pen,
  width: number,
  height: number,
  th: Theme,
  v: BernsteinPlotValues,
): void {
  const box = bernsteinPlotBox(width, height, th);
  const dark = th.dark;
  const plot: Plot = {
    ...v,
    pen,
    th,
    width,
    box,
    X: (t) => box.x0 + t * (box.x1 - box.x0),
    Y: valueY(box),
    data: samplesOf(v.n),
    color: (i) => functionColor(v.n, i, dark),
    isPair: (i) => i === v.emphasis || i === v.n - v.emphasis,
  };
  pen.fillStyle = th.background;
  pen.fillRect(0, 0, width, height);
  // Grid: t in tenths, values in quarters.
  drawPlotFrame(pen, { ...box, X: plot.X, Y: plot.Y, lo: 0.25, hi: 1 }, th, 0.25);
  drawMirrorLine(plot);
  drawAxisLabels(plot);
  if (v.stacked) drawStacked(plot);
  else drawLines(plot);
  drawCursor(plot);
}

/** The mirror of the symmetry B_i(t) = B_{n−i}(1 − t). */
function drawMirrorLine({ pen, th, X, box }: Plot): void {
  pen.save();
  pen.strokeStyle = th.polygon;
  pen.setLineDash([3, 4]);
  strokeLine(pen, Math.round(X(0.5)) + 0.5, box.y1 - 6, Math.round(X(0.5)) + 0.5, box.y0);
  pen.restore();
}

/** Axis labels; the t axis is ticked at every i/n, where the maxima sit. */
function drawAxisLabels({ pen, th, n, X, Y, box }: Plot): void {
  const k = th.strokeScale;
  pen.fillStyle = th.label;
  pen.font = `${th.fontSize}px ${th.fontFamily}`;
  pen.textAlign = 'right';
  pen.textBaseline = 'middle';
  for (const v of [0, 0.25, 0.5, 0.75, 1]) pen.fillText(formatDecimal(v), box.x0 - 6, Y(v));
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
    // B_{i,n} peaks at t = i/n, written reduced.
    pen.fillText(Rational.of(i, n).toString(), X(i / n), Y(0) + 7 * k);
  }
  pen.font = `italic ${th.fontSize + 1}px ${th.fontFamily}`;
  pen.textAlign = 'left';
  pen.fillText('t', box.x1 + 5, Y(0) - th.fontSize / 2 - 2);
}

/** The cursor at t and its value. */
function drawCursor({ pen, th, t, X, box }: Plot): void {
  const cx = X(t);
  pen.save();
  pen.strokeStyle = th.curve;
  pen.lineWidth = 1.5 * th.strokeScale;
  strokeLine(pen, cx, box.y1 - 4, cx, box.y0);
  pen.restore();
  haloText(
    pen,
    `t = ${formatDecimal(t)}`,
    cx > (box.x0 + box.x1) / 2 ? cx - 8 - 7 * th.fontSize * 0.6 : cx + 6,
    box.y1 - 6,
    th.curve,
    th.background,
    `600 ${th.fontSize + 1}px ${th.fontFamily}`,
  );
}

function path(pen: Pen, row: Float64Array, X: Map1, Y: Map1): void {
  pen.beginPath();
  for (let q = 0; q < SAMPLES; q++) {
    const px = X(q / (SAMPLES - 1));
    const py = Y(row[q]!);
    if (q === 0) pen.moveTo(px, py);
    else pen.lineTo(px, py);
  }
}

function drawLines(plot: Plot): void {
  drawCurves(plot);
  drawPeaks(plot);
  drawPairDrops(plot);
  drawSymmetryAtT(plot);
  drawValuesAtT(plot);
}

/** Others first, lighter; the chosen pair on top. */
function drawCurves({ pen, th, data, X, Y, color, isPair }: Plot): void {
  const k = th.strokeScale;
  const order = [...data.keys()].sort((a, b) => Number(isPair(a)) - Number(isPair(b)));
  for (const i of order) {
    const pair = isPair(i);
    pen.save();
    pen.strokeStyle = color(i);
    pen.globalAlpha = pair ? 1 : 0.55;
    pen.lineWidth = (pair ? 3.5 : 2) * k;
    pen.lineCap = 'round';
    pen.lineJoin = 'round';
    pen.setLineDash(functionDash(i).map((d) => d * k));
    path(pen, data[i]!, X, Y);
    pen.stroke();
    pen.restore();
  }
}

/** Maxima at t = i/n: a dot and a label on each peak. */
function drawPeaks({ pen, th, n, width, X, Y, color, isPair }: Plot): void {
  const k = th.strokeScale;
  const font = `700 ${th.fontSize + 1}px ${th.fontFamily}`;
  for (let i = 0; i <= n; i++) {
    const t = i / n;
    const px = X(t);
    const py = Y(bernstein(n, i, t));
    pen.save();
    ringedDot(pen, px, py, (isPair(i) ? 5.5 : 4) * k, color(i), th.background, 2);
    pen.restore();
    const label = subscriptLabel(i);
    const w = label.length * (th.fontSize + 1) * 0.6;
    const lx = Math.min(Math.max(px - w / 2, 2), width - w - 2);
    haloText(pen, label, lx, py - 8 * k, color(i), th.background, font);
  }
}

/** The chosen pair's peaks, with the drop to t = i/n. */
function drawPairDrops({ pen, th, n, emphasis, X, Y, color }: Plot): void {
  for (const i of new Set([emphasis, n - emphasis])) {
    const t = i / n;
    pen.save();
    pen.strokeStyle = color(i);
    pen.lineWidth = 1.25 * th.strokeScale;
    pen.setLineDash([2, 3]);
    strokeLine(pen, X(t), Y(bernstein(n, i, t)), X(t), Y(0));
    pen.restore();
  }
}

/** Symmetry at the cursor: B_i(t) and B_{n−i}(1 − t) stand at the same height. */
function drawSymmetryAtT({ pen, th, n, t, emphasis, X, Y, color }: Plot): void {
  const k = th.strokeScale;
  const ax = X(t);
  const bx = X(1 - t);
  const ay = Y(bernstein(n, emphasis, t));
  pen.save();
  pen.strokeStyle = th.curve;
  pen.lineWidth = 1.25 * k;
  pen.setLineDash([6, 4]);
  strokeLine(pen, ax, ay, bx, ay);
  pen.setLineDash([]);
  ringedDot(pen, ax, ay, 5.5 * k, th.background, color(emphasis), 3 * k);
  ringedDot(pen, bx, ay, 5.5 * k, th.background, color(n - emphasis), 3 * k);
  pen.restore();
}

/** The other values at t, small, on the cursor. */
function drawValuesAtT({ pen, th, n, t, emphasis, X, Y, color }: Plot): void {
  for (let i = 0; i <= n; i++) {
    if (i === emphasis) continue;
    pen.save();
    pen.fillStyle = color(i);
    circlePath(pen, X(t), Y(bernstein(n, i, t)), 3 * th.strokeScale);
    pen.fill();
    pen.restore();
  }
}

function drawStacked(plot: Plot): void {
  drawBands(plot);
  drawUnitTop(plot);
  drawRunningSums(plot);
}

/** Each function as a band on top of the ones before it, labelled where it is thickest. */
function drawBands({ pen, th, n, data, X, Y, color, isPair }: Plot): void {
  const below = new Float64Array(SAMPLES);
  const above = new Float64Array(SAMPLES);
  for (let i = 0; i <= n; i++) {
    const row = data[i]!;
    for (let q = 0; q < SAMPLES; q++) above[q] = below[q]! + row[q]!;
    pen.save();
    pen.beginPath();
    for (let q = 0; q < SAMPLES; q++) {
      const px = X(q / (SAMPLES - 1));
      if (q === 0) pen.moveTo(px, Y(above[q]!));
      else pen.lineTo(px, Y(above[q]!));
    }
    for (let q = SAMPLES - 1; q >= 0; q--) pen.lineTo(X(q / (SAMPLES - 1)), Y(below[q]!));
    pen.closePath();
    pen.fillStyle = color(i);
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
      const font = `700 ${th.fontSize + 1}px ${th.fontFamily}`;
      haloText(pen, label, lx, Y(mid) + th.fontSize / 2, th.curve, th.background, font);
    }
    below.set(above);
  }
}

/** The stack's top is exactly 1 for every t. */
function drawUnitTop({ pen, th, X, Y }: Plot): void {
  pen.save();
  pen.strokeStyle = th.curve;
  pen.lineWidth = 2.5 * th.strokeScale;
  strokeLine(pen, X(0), Y(1), X(1), Y(1));
  pen.restore();
  const font = `700 ${th.fontSize + 1}px ${th.fontFamily}`;
  haloText(pen, 'Σ Bᵢ(t) = 1', X(0) + 6, Y(1) - 6, th.curve, th.background, font);
}

/** Boundaries at the cursor: the running sums up to 1. */
function drawRunningSums({ pen, th, n, t, X, Y }: Plot): void {
  let sum = 0;
  for (let i = 0; i <= n; i++) {
    sum += bernstein(n, i, t);
    pen.save();
    pen.fillStyle = th.curve;
    circlePath(pen, X(t), Y(sum), 3 * th.strokeScale);
    pen.fill();
    pen.restore();
  }
}
