/**
 * The constraints scene's plot of the student's own basis: the blending functions
 * B(t) = T(t)·M, one per geometry row, over 0 ≤ t ≤ 1, with the constraints' t marked.
 */
import type { BlendingSamples, Rational } from '../../math';
import { formatDecimal } from '../../math';
import type { Theme } from '../palette';
import type { Pen } from '../pen';
import { drawBlendingCurves } from './blendingCurves';
import type { PlotFrame } from './plotFrame';
import { drawPlotFrame } from './plotFrame';
import { strokeLine } from '../marks';

export interface BasisPlotValues {
  /** The blending functions sampled from t = 0 to 1, with their range. */
  readonly blending: BlendingSamples;
  /** The distinct t the constraints are at: where the basis was told something. */
  readonly ts: readonly Rational[];
}

export function drawBasisPlot(
  pen: Pen,
  width: number,
  height: number,
  th: Theme,
  v: BasisPlotValues,
): void {
  pen.fillStyle = th.background;
  pen.fillRect(0, 0, width, height);
  const lo = v.blending.min - 0.05;
  const hi = v.blending.max + 0.05;
  const x0 = th.fontSize * 3.2;
  const x1 = width - 14;
  const y0 = height - th.fontSize * 2.2;
  const y1 = th.fontSize * 1.6;
  const frame: PlotFrame = {
    x0,
    x1,
    y0,
    y1,
    lo,
    hi,
    X: (u) => x0 + u * (x1 - x0),
    Y: (value) => y0 - ((value - lo) / (hi - lo)) * (y0 - y1),
  };
  // Grid: t in tenths; weights at every half (quarters when the range is small).
  drawPlotFrame(pen, frame, th, hi - lo > 4 ? 1 : hi - lo > 2 ? 0.5 : 0.25);
  drawAxisLabels(pen, th, frame);
  drawConstraintTs(pen, th, frame, v.ts);
  drawBlendingCurves(pen, v.blending.values, frame, th);
}

/** Whole values up the side; 0, t and 1 along the foot. */
function drawAxisLabels(pen: Pen, th: Theme, { x0, y0, X, Y, lo, hi }: PlotFrame): void {
  pen.fillStyle = th.label;
  pen.font = `${th.fontSize}px ${th.fontFamily}`;
  pen.textAlign = 'right';
  pen.textBaseline = 'middle';
  for (let v = Math.ceil(lo); v <= hi; v += 1) pen.fillText(formatDecimal(v), x0 - 5, Y(v));
  pen.textAlign = 'center';
  pen.textBaseline = 'top';
  pen.fillText('0', X(0), y0 + 4);
  pen.fillText('1', X(1), y0 + 4);
  pen.font = `italic ${th.fontSize + 1}px ${th.fontFamily}`;
  pen.fillText('t', X(0.5), y0 + 4);
}

/** A dashed vertical at each constraint's t, labelled "t = 1/2" above the plot. */
function drawConstraintTs(pen: Pen, th: Theme, { y0, y1, X }: PlotFrame, ts: readonly Rational[]) {
  pen.save();
  pen.strokeStyle = th.axis;
  pen.setLineDash([3, 4]);
  pen.lineWidth = 1.25 * th.strokeScale;
  pen.font = `600 ${th.fontSize}px ${th.fontFamily}`;
  pen.fillStyle = th.label;
  pen.textBaseline = 'bottom';
  for (const t of ts) {
    const x = Math.round(X(t.toNumber())) + 0.5;
    strokeLine(pen, x, y1, x, y0);
    pen.textAlign = t.toNumber() < 0.05 ? 'left' : t.toNumber() > 0.95 ? 'right' : 'center';
    pen.fillText(`t = ${t.toString()}`, x, y1 - 2);
  }
  pen.restore();
}
