/**
 * The continuity scene's small multiples across the joints, on one shared t axis: Q(t) = (x, y),
 * Q'(t) with the speed |Q'(t)| behind it, and Q''(t). Each segment is drawn on its own, in its
 * colour, so at a joint the left segment's value (a disc) and the right one's (a ring) are
 * drawn separately: a jump shows as a gap between them, bridged by a dotted line. Each panel
 * says in words whether its derivative is continuous, by the math core's verdict.
 */
import type { JointReport } from '../../math';
import { formatDecimal } from '../../math';
import { niceStep } from '../camera';
import { tickLabel } from '../drawGrid';
import type { Theme } from '../palette';
import type { Box } from '../labelPlacement';
import type { Pen, TextWidth } from '../pen';
import type { ChainSamples } from '../pictures/chain';
import { JOINT_COLOR, segmentColor } from '../pictures/chain';
import { haloText } from '../shapes';
import { circlePath, ringedDot, strokeLine } from '../marks';
import { curvePixelsIn, placeVerdict } from './verdictPlace';

export const PANELS = [
  { order: 0, title: 'Q(t) = (x(t), y(t))', short: 'Q(t)' },
  { order: 1, title: 'Q′(t) = (x′, y′) and the speed |Q′|', short: 'Q′(t), |Q′|' },
  { order: 2, title: 'Q″(t) = (x″, y″)', short: 'Q″(t)' },
] as const;

type Panel = (typeof PANELS)[number];
type Order = Panel['order'];

export interface DerivativePlotsLayout {
  /** Margins of the plots in CSS px: the value labels on the left. */
  readonly left: number;
  readonly right: number;
  readonly top: number;
  readonly panelHeight: number;
  readonly gap: number;
  /** Where the shared t axis runs, under the last panel. */
  readonly axisY: number;
}

/** The panels' margins and heights on a canvas `height` px tall. */
export function derivativePlotsLayout(height: number, th: Theme): DerivativePlotsLayout {
  const left = Math.round(th.fontSize * 4);
  const right = 12;
  const top = 4;
  const bottom = th.fontSize + 12;
  const gap = Math.round(th.fontSize * 0.9);
  const panelHeight = Math.max(24, (height - top - bottom - 2 * gap) / 3);
  return { left, right, top, panelHeight, gap, axisY: top + 3 * panelHeight + 2 * gap };
}

export interface DerivativePlotsValues {
  readonly curves: ChainSamples;
  /** The math core's verdict at each joint: reports[j − 1] is joint j (t = j). */
  readonly reports: readonly JointReport[];
  /** The path parameter t ∈ [0, n], and the segment with its own u where it falls. */
  readonly t: number;
  readonly at: { readonly segment: number; readonly u: number };
}

/** Plot samples per segment: enough to be smooth, a few px apart at most. */
function plotSamples(n: number, plotWidth: number): number {
  return Math.max(3, Math.min(48, Math.ceil(plotWidth / n / 4)));
}

/** Whether the math core sees derivative `order` jump at joint j (t = j, 1-based). */
export function jumpsAt(reports: readonly JointReport[], order: Order, j: number): boolean {
  return reports[j - 1]?.coincide[order] === false;
}

/** What a panel says: "✓ continuous", "✗ jumps at t = 1" or "✗ jumps at 3 joints". */
export function verdictOf(reports: readonly JointReport[], order: Order, n: number): string {
  let jumps = 0;
  let first = 0;
  for (let j = 1; j < n; j++) if (jumpsAt(reports, order, j) && jumps++ === 0) first = j;
  if (jumps === 0) return '✓ continuous';
  return jumps === 1 ? `✗ jumps at t = ${first}` : `✗ jumps at ${jumps} joints`;
}

/** What one panel's drawing needs besides its own box. */
interface Plots {
  readonly pen: Pen;
  readonly th: Theme;
  readonly v: DerivativePlotsValues;
  readonly n: number;
  readonly X: (t: number) => number;
  /** Left and right ends of the plots. */
  readonly x0: number;
  readonly x1: number;
  readonly plotWidth: number;
  readonly samples: number;
  readonly measure: TextWidth;
}

/** A panel's box and its value scale. */
interface PanelBox {
  readonly y0: number;
  readonly y1: number;
  readonly Y: (value: number) => number;
}

/** What a panel says ("Q(t): ✓ continuous") and where its verdict went (canvas px). */
export interface PanelVerdict {
  readonly said: string;
  readonly box: Box;
}

/**
 * The three panels and the shared t axis on a `width` × `height` canvas, the verdicts' widths
 * by `measure`; returns what each panel says, for the page to keep beside the (hidden) canvas.
 */
export function drawDerivativePlots(
  pen: Pen,
  width: number,
  height: number,
  th: Theme,
  v: DerivativePlotsValues,
  measure: TextWidth,
): PanelVerdict[] {
  const n = v.curves.count;
  if (n === 0) return [];
  pen.fillStyle = th.background;
  pen.fillRect(0, 0, width, height);
  const layout = derivativePlotsLayout(height, th);
  const plotWidth = width - layout.left - layout.right;
  const plots: Plots = {
    pen,
    th,
    v,
    n,
    X: (t) => layout.left + (t / n) * plotWidth,
    x0: layout.left,
    x1: width - layout.right,
    plotWidth,
    samples: plotSamples(n, plotWidth),
    measure,
  };
  const verdicts = PANELS.map((panel, p) => {
    const y0 = layout.top + p * (layout.panelHeight + layout.gap);
    return drawPanel(plots, panel, y0, y0 + layout.panelHeight);
  });
  drawTAxis(plots, layout);
  return verdicts;
}

/** One derivative's panel; returns its verdict. */
function drawPanel(plots: Plots, panel: Panel, y0: number, y1: number): PanelVerdict {
  const { pen, th, v, n } = plots;
  const order = panel.order;
  const { min, max } = panelRange(plots, order);
  const box: PanelBox = { y0, y1, Y: (value) => y1 - ((value - min) / (max - min)) * (y1 - y0) };
  drawFrame(pen, th, plots.x0, plots.x1, box, min, max);
  drawJointLines(plots, box);
  if (order === 1) drawSpeedBand(plots, box);
  drawComponents(plots, box, order);
  if (n <= 64) drawJointMarks(plots, box, order);
  const verdict = verdictOf(v.reports, order, n);
  const placed = drawTitleAndVerdict(plots, panel, box, verdict);
  drawCursorValues(plots, box, order);
  return { said: `${panel.short}: ${verdict}`, box: placed };
}

const value = new Float64Array(2);
const other = new Float64Array(2);

/** The range over every segment (and the speed in the velocity panel), 0 always shown, padded. */
function panelRange(plots: Plots, order: Order): { min: number; max: number } {
  const { v, n, samples } = plots;
  let min = 0;
  let max = 0;
  for (let seg = 0; seg < n; seg++) {
    for (let i = 0; i < samples; i++) {
      v.curves.at(seg, i / (samples - 1), order, value);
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
  return { min: min - pad, max: max + pad };
}

/** A panel's box, its horizontal grid at a nice step, the zero line and the value labels. */
function drawFrame(
  pen: Pen,
  th: Theme,
  x0: number,
  x1: number,
  { y0, y1, Y }: PanelBox,
  min: number,
  max: number,
): void {
  const step = niceStep(max - min, 3);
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
  pen.font = `${th.fontSize}px ${th.fontFamily}`;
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

/** The joints: a dashed vertical at each t = j (while there are few enough to tell apart). */
function drawJointLines({ pen, th, n, X }: Plots, { y0, y1 }: PanelBox): void {
  pen.save();
  pen.strokeStyle = JOINT_COLOR;
  pen.globalAlpha = 0.8;
  pen.lineWidth = 1.25 * th.strokeScale;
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
}

/** The speed |Q'| as a grey band behind x' and y'. */
function drawSpeedBand({ pen, th, v, n, X, samples }: Plots, { Y }: PanelBox): void {
  pen.save();
  pen.strokeStyle = th.polygon;
  pen.globalAlpha = 0.45;
  pen.lineWidth = 6 * th.strokeScale;
  pen.lineCap = 'butt';
  pen.beginPath();
  for (let seg = 0; seg < n; seg++) {
    for (let i = 0; i < samples; i++) {
      const u = i / (samples - 1);
      v.curves.at(seg, u, 1, value);
      const px = X(seg + u);
      const py = Y(Math.hypot(value[0]!, value[1]!));
      if (i === 0) pen.moveTo(px, py);
      else pen.lineTo(px, py);
    }
  }
  pen.stroke();
  pen.restore();
}

const SOLID: number[] = [];

/**
 * x solid, y dashed, each segment in its colour and drawn on its own (a subpath each, one path
 * per colour, so a thousand segments are still a handful of strokes).
 */
function drawComponents({ pen, th, v, n, X, samples }: Plots, { Y }: PanelBox, order: Order): void {
  const k = th.strokeScale;
  const dashed = [7 * k, 4 * k];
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
          v.curves.at(seg, u, order, value);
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
}

/**
 * Both sides of each joint: a disc for where the left segment ends, a ring for where the right
 * one starts; a dotted bridge where the math core sees a jump (the same verdict as the badges),
 * drawn when the two are more than a pixel apart.
 */
function drawJointMarks({ pen, th, v, X }: Plots, { Y }: PanelBox, order: Order): void {
  const k = th.strokeScale;
  pen.save();
  for (let j = 1; j <= v.reports.length; j++) {
    v.curves.at(j - 1, 1, order, value);
    v.curves.at(j, 0, order, other);
    const x = X(j);
    const jumped = jumpsAt(v.reports, order, j);
    for (let c = 0; c < 2; c++) {
      const yl = Y(value[c]!);
      const yr = Y(other[c]!);
      if (jumped && Math.abs(yl - yr) > 1) {
        pen.strokeStyle = th.curve;
        pen.lineWidth = 1.5 * k;
        pen.setLineDash([2, 3]);
        strokeLine(pen, x, yl, x, yr);
        pen.setLineDash([]);
      }
      ringedDot(pen, x, yr, 4.5 * k, th.background, segmentColor(j, th), 2 * k);
      pen.fillStyle = segmentColor(j - 1, th);
      circlePath(pen, x, yl, 3 * k);
      pen.fill();
    }
  }
  pen.restore();
}

/**
 * The title, and whether this derivative is continuous: text and mark, not colour alone. The
 * verdict goes where no line runs (verdictPlace.ts), on a backing box; returns that box.
 */
function drawTitleAndVerdict(
  plots: Plots,
  panel: Panel,
  { y0, y1, Y }: PanelBox,
  verdict: string,
): Box {
  const { pen, th, measure } = plots;
  const titleFont = `600 ${th.fontSize}px ${th.fontFamily}`;
  // Narrow plots (phones) keep the short names, so the verdict on the right stays clear.
  const title = plots.plotWidth < 30 * th.fontSize ? panel.short : panel.title;
  haloText(pen, title, plots.x0 + 6, y0 + th.fontSize + 5, th.label, th.background, titleFont);
  const { n, plotWidth } = plots;
  const spot = placeVerdict(
    measure(verdict, titleFont) + 6,
    th.fontSize + 6,
    { x0: plots.x0, x1: plots.x1, y0, y1 },
    plots.x0 + 6 + measure(title, titleFont),
    (box) =>
      curvePixelsIn(plots.v.curves, box, { n, left: plots.x0, plotWidth, order: panel.order, Y }),
  );
  pen.save();
  pen.font = titleFont;
  pen.textAlign = 'left';
  pen.textBaseline = 'top';
  pen.fillStyle = th.background;
  pen.globalAlpha = 0.85;
  pen.fillRect(spot.x, spot.y, spot.w, spot.h);
  pen.globalAlpha = 1;
  pen.fillStyle = verdict.startsWith('✓') ? th.label : th.curve;
  pen.fillText(verdict, spot.x + 3, spot.y + 3);
  pen.restore();
  return spot;
}

/** The cursor's values in this panel: x and y at t, in the colour of t's segment. */
function drawCursorValues({ pen, th, v, X }: Plots, { Y }: PanelBox, order: Order): void {
  v.curves.at(v.at.segment, v.at.u, order, value);
  pen.save();
  const color = segmentColor(v.at.segment, th);
  for (let c = 0; c < 2; c++)
    ringedDot(pen, X(v.t), Y(value[c]!), 4 * th.strokeScale, color, th.background, 1.5);
  pen.restore();
}

/** The shared t axis under the panels, and the cursor through every panel. */
function drawTAxis({ pen, th, v, n, X, x0 }: Plots, { top, axisY }: DerivativePlotsLayout): void {
  pen.save();
  pen.fillStyle = th.label;
  pen.font = `${th.fontSize}px ${th.fontFamily}`;
  pen.textAlign = 'center';
  pen.textBaseline = 'top';
  const tStep = n <= 4 ? 0.5 : niceStep(n, 8);
  for (let i = 0; i * tStep <= n + 1e-9; i++) {
    const t = i * tStep;
    pen.fillText(formatDecimal(t), X(t), axisY + 4);
  }
  pen.strokeStyle = th.curve;
  pen.lineWidth = 1.5 * th.strokeScale;
  const cx = Math.round(X(v.t)) + 0.5;
  strokeLine(pen, cx, top, cx, axisY);
  pen.restore();
  pen.save();
  pen.font = `italic ${th.fontSize + 1}px ${th.fontFamily}`;
  pen.fillStyle = th.label;
  pen.textAlign = 'right';
  pen.textBaseline = 'top';
  pen.fillText('t', x0 - th.fontSize * 1.6, axisY + 3);
  pen.restore();
}
