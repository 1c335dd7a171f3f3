/**
 * The blending plot: B(t) = T(t)·M, the four weights of the geometry rows, over t ∈ [0, 1],
 * with the t cursor and, beside the plot, the weights at t as bars.
 */
import type { BlendingSamples } from '../../math';
import { formatDecimal } from '../../math';
import type { Theme } from '../palette';
import type { Pen } from '../pen';
import { drawBlendingCurves } from './blendingCurves';
import type { PlotFrame } from './plotFrame';
import { drawPlotFrame } from './plotFrame';
import { ringedDot, strokeLine } from '../marks';

export interface BlendingPlotBox {
  /** The t axis from x0 (t = 0) to x1 (t = 1); the value axis from y0 (bottom) to y1. */
  readonly x0: number;
  readonly x1: number;
  readonly y0: number;
  readonly y1: number;
  /** Where the bars begin; they run to the canvas's right edge. */
  readonly barsX: number;
}

/** The plot's box on a `width` × `height` canvas (the pointer's t reads it too). */
export function blendingPlotBox(width: number, height: number, th: Theme): BlendingPlotBox {
  // Room for at least the word "weights" under the bars, even in a narrow plot.
  const barsW = Math.min(120, Math.max(width * 0.22, th.fontSize * 4.2));
  return {
    x0: th.fontSize * 3.2,
    x1: width - barsW - 16,
    y0: height - th.fontSize * 2.2,
    y1: th.fontSize * 1.2,
    barsX: width - barsW,
  };
}

export interface BlendingPlotValues {
  /** The basis's blending functions sampled over t, with their range. */
  readonly data: BlendingSamples;
  /** The weights B_j(t) at the cursor's t. */
  readonly weights: readonly number[];
  readonly t: number;
}

export function drawBlendingPlot(
  pen: Pen,
  width: number,
  height: number,
  th: Theme,
  v: BlendingPlotValues,
): void {
  const box = blendingPlotBox(width, height, th);
  const lo = Math.min(0, v.data.min - 0.05);
  const hi = Math.max(1, v.data.max + 0.05);
  const frame: PlotFrame = {
    ...box,
    lo,
    hi,
    X: (u) => box.x0 + u * (box.x1 - box.x0),
    Y: (value) => box.y0 - ((value - lo) / (hi - lo)) * (box.y0 - box.y1),
  };
  pen.fillStyle = th.background;
  pen.fillRect(0, 0, width, height);
  // Grid: t in tenths, weights in quarters.
  drawPlotFrame(pen, frame, th, 0.25);
  drawAxisLabels(pen, th, frame);
  drawBlendingCurves(pen, v.data.values, frame, th);
  drawCursor(pen, th, frame, v);
  drawBars(pen, th, frame, box.barsX, width, v.weights);
}

/** 0, ½ and 1 along t, and 0, ½, 1 up the side where the range has them. */
function drawAxisLabels(pen: Pen, th: Theme, { x0, y0, X, Y, lo, hi }: PlotFrame): void {
  pen.fillStyle = th.label;
  pen.font = `${th.fontSize}px ${th.fontFamily}`;
  pen.textAlign = 'center';
  pen.textBaseline = 'top';
  for (const u of [0, 0.5, 1]) pen.fillText(formatDecimal(u), X(u), y0 + 4);
  pen.font = `italic ${th.fontSize + 1}px ${th.fontFamily}`;
  pen.fillText('t', X(0.75), y0 + 4);
  pen.font = `${th.fontSize}px ${th.fontFamily}`;
  pen.textAlign = 'right';
  pen.textBaseline = 'middle';
  for (const v of [0, 0.5, 1]) if (v >= lo && v <= hi) pen.fillText(formatDecimal(v), x0 - 5, Y(v));
}

/** The t cursor, the weights at t on it, and "t = 0.3" on the side with room. */
function drawCursor(pen: Pen, th: Theme, f: PlotFrame, v: BlendingPlotValues): void {
  const k = th.strokeScale;
  const cx = f.X(v.t);
  pen.save();
  pen.strokeStyle = th.curve;
  pen.lineWidth = 1.5 * k;
  strokeLine(pen, cx, f.y1 - 4, cx, f.y0);
  v.weights.forEach((w, j) =>
    ringedDot(pen, cx, f.Y(w), 4.5 * k, th.geometry[j]!, th.background, 2),
  );
  const right = cx > (f.x0 + f.x1) / 2;
  pen.fillStyle = th.curve;
  pen.font = `600 ${th.fontSize}px ${th.fontFamily}`;
  pen.textAlign = right ? 'right' : 'left';
  pen.textBaseline = 'top';
  pen.fillText(`t = ${formatDecimal(v.t)}`, cx + (right ? -6 : 6), f.y1 - 4);
  pen.restore();
}

/** Bars: the weights at t, each from zero, in the row's colour (alternate ones hatched). */
function drawBars(
  pen: Pen,
  th: Theme,
  { y0, Y }: PlotFrame,
  barsX: number,
  width: number,
  weights: readonly number[],
): void {
  const bw = (width - barsX - 8) / 4;
  weights.forEach((v, j) => {
    const bx = barsX + j * bw;
    const top = Y(Math.max(0, v));
    const bottom = Y(Math.min(0, v));
    pen.save();
    pen.fillStyle = th.geometry[j]!;
    pen.globalAlpha = 0.85;
    pen.fillRect(bx + 3, top, bw - 6, Math.max(1, bottom - top));
    pen.globalAlpha = 1;
    if (j % 2 === 1) {
      // A hatch on alternate bars: a cue besides colour.
      pen.strokeStyle = th.background;
      pen.lineWidth = 1.5;
      pen.beginPath();
      for (let yy = top + 4; yy < bottom; yy += 5) {
        pen.moveTo(bx + 3, yy);
        pen.lineTo(bx + bw - 3, yy);
      }
      pen.stroke();
    }
    pen.restore();
  });
  pen.strokeStyle = th.axis;
  pen.lineWidth = 1;
  strokeLine(pen, barsX, Math.round(Y(0)) + 0.5, width - 8, Math.round(Y(0)) + 0.5);
  pen.fillStyle = th.label;
  pen.font = `${th.fontSize}px ${th.fontFamily}`;
  pen.textAlign = 'center';
  pen.textBaseline = 'top';
  const label = width - barsX - 8 >= th.fontSize * 6.8 ? 'weights at t' : 'weights';
  pen.fillText(label, barsX + (width - barsX - 8) / 2, y0 + 4);
}
