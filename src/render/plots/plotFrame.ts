/**
 * The frame of a function plot over t ∈ [0, 1]: a light grid (t in tenths,
 * values every `valueStep`) and the two axes t = 0 and value 0. Shared by the
 * blending, constraint-basis and Bernstein plots so they read as one family.
 */
import type { Pen } from '../pen';
import type { Theme } from '../palette';

export interface PlotFrame {
  /** Left and right ends of the t axis, in CSS px. */
  readonly x0: number;
  readonly x1: number;
  /** Bottom and top of the value axis, in CSS px. */
  readonly y0: number;
  readonly y1: number;
  /** Screen x of t, screen y of a value. */
  readonly X: (t: number) => number;
  readonly Y: (value: number) => number;
  /** Value range shown. */
  readonly lo: number;
  readonly hi: number;
}

/** Grid lines and axes; the caller fills the background and writes the labels. */
export function drawPlotFrame(pen: Pen, f: PlotFrame, theme: Theme, valueStep: number): void {
  const { x0, x1, y0, y1, X, Y } = f;
  const crisp = (v: number): number => Math.round(v) + 0.5;
  pen.lineWidth = 1;
  pen.strokeStyle = theme.gridMinor;
  pen.beginPath();
  for (let i = 0; i <= 10; i++) {
    pen.moveTo(crisp(X(i / 10)), y1);
    pen.lineTo(crisp(X(i / 10)), y0);
  }
  for (let v = Math.ceil(f.lo / valueStep) * valueStep; v <= f.hi; v += valueStep) {
    pen.moveTo(x0, crisp(Y(v)));
    pen.lineTo(x1, crisp(Y(v)));
  }
  pen.stroke();
  pen.strokeStyle = theme.axis;
  pen.lineWidth = 1.25 * theme.strokeScale;
  pen.beginPath();
  pen.moveTo(x0, crisp(Y(0)));
  pen.lineTo(x1, crisp(Y(0)));
  pen.moveTo(crisp(x0), y1);
  pen.lineTo(crisp(x0), y0);
  pen.stroke();
}
