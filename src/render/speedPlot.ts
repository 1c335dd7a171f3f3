/**
 * Speed over time for the two rides of a movement path: constant dt (the speed n·|Q'(u)| rises
 * and falls) against constant speed (a flat line at L / T), over one loop of T seconds, with the
 * joints of the constant-dt ride marked and a cursor at the ride's time.
 */
import { gridStep } from './camera';
import { tickLabel } from './drawGrid';
import type { Theme } from './palette';
import type { Pen } from './pen';

export interface SpeedPlotData {
  /** The constant-dt ride's speed at evenly spaced times over the loop, units per second. */
  readonly dt: Float64Array;
  /** The constant-speed ride's speed. */
  readonly constant: number;
  /** The ride's time now, a fraction of the loop. */
  readonly at: number;
  /** The loop's length in seconds. */
  readonly seconds: number;
  /** Segments of the loop: the constant-dt ride crosses a joint every 1/n of the time. */
  readonly segments: number;
  readonly colors: { readonly dt: string; readonly constant: string };
  /** Dash of the constant-dt line (colour is never the only cue). */
  readonly dtDash: readonly number[];
}

/** The plot's box in px: where the axes are. */
export interface SpeedPlotBox {
  readonly x0: number;
  readonly x1: number;
  readonly y0: number;
  readonly y1: number;
  readonly top: number;
  readonly step: number;
}

/** The value axis: from 0 to a round number above the fastest speed. */
export function speedPlotBox(
  width: number,
  height: number,
  th: Theme,
  data: SpeedPlotData,
): SpeedPlotBox {
  let fastest = data.constant;
  // Indexed: an iterator over the typed array is garbage in every frame of a drag.
  for (let i = 0; i < data.dt.length; i++) if (data.dt[i]! > fastest) fastest = data.dt[i]!;
  const x0 = 14 + th.fontSize * 2.6;
  const y0 = height - (th.fontSize + 14);
  // Room above the plot for the legend, then the unit's line.
  const y1 = th.fontSize * 2.8 + 16;
  const step = gridStep((y0 - y1) / Math.max(fastest, 1e-9), 36 + th.fontSize);
  const top = Math.max(step, Math.ceil((fastest * 1.05) / step) * step);
  return { x0, x1: width - 12, y0, y1, top, step };
}

/** Screen x of a time (a fraction of the loop) and screen y of a speed, in a box. */
function scales(box: SpeedPlotBox) {
  const { x0, x1, y0, y1, top } = box;
  return {
    X: (phi: number) => x0 + phi * (x1 - x0),
    Y: (v: number) => y0 - (v / top) * (y0 - y1),
  };
}

/**
 * What stays while a point is dragged: the background, the grid (every second, every value
 * step, and the joints the constant-dt ride crosses), the axes, their labels and the legend.
 */
export function drawSpeedPlotBackdrop(
  pen: Pen,
  width: number,
  height: number,
  th: Theme,
  data: SpeedPlotData,
  box: SpeedPlotBox,
): void {
  const { x0, x1, y0, y1, top, step } = box;
  const k = th.strokeScale;
  const { X, Y } = scales(box);
  const crisp = (v: number) => Math.round(v) + 0.5;
  pen.save();
  pen.fillStyle = th.background;
  pen.fillRect(0, 0, width, height);
  pen.lineWidth = 1;
  pen.strokeStyle = th.gridMinor;
  pen.beginPath();
  for (let s = 1; s <= data.seconds; s++) {
    pen.moveTo(crisp(X(s / data.seconds)), y1);
    pen.lineTo(crisp(X(s / data.seconds)), y0);
  }
  for (let v = step; v <= top + step / 1e6; v += step) {
    pen.moveTo(x0, crisp(Y(v)));
    pen.lineTo(x1, crisp(Y(v)));
  }
  pen.stroke();
  pen.strokeStyle = th.gridMajor;
  pen.setLineDash([3, 3]);
  pen.beginPath();
  for (let j = 1; j < data.segments; j++) {
    pen.moveTo(crisp(X(j / data.segments)), y1);
    pen.lineTo(crisp(X(j / data.segments)), y0);
  }
  pen.stroke();
  pen.setLineDash([]);
  pen.strokeStyle = th.axis;
  pen.lineWidth = 1.25 * k;
  pen.beginPath();
  pen.moveTo(x0, crisp(y0));
  pen.lineTo(x1, crisp(y0));
  pen.moveTo(crisp(x0), y1);
  pen.lineTo(crisp(x0), y0);
  pen.stroke();
  labels(pen, th, data, box, X, Y);
  pen.restore();
}

/** What moves: the two rides' speeds and the cursor at the ride's time. */
export function drawSpeedPlotLines(
  pen: Pen,
  th: Theme,
  data: SpeedPlotData,
  box: SpeedPlotBox,
): void {
  const k = th.strokeScale;
  const { X, Y } = scales(box);
  pen.save();
  pen.lineJoin = 'round';
  pen.lineWidth = 2.5 * k;
  pen.strokeStyle = data.colors.constant;
  pen.beginPath();
  pen.moveTo(X(0), Y(data.constant));
  pen.lineTo(X(1), Y(data.constant));
  pen.stroke();
  pen.strokeStyle = data.colors.dt;
  pen.setLineDash(data.dtDash.map((d) => d * k));
  pen.beginPath();
  data.dt.forEach((v, i) => {
    const x = X(i / (data.dt.length - 1));
    if (i === 0) pen.moveTo(x, Y(v));
    else pen.lineTo(x, Y(v));
  });
  pen.stroke();
  pen.setLineDash([]);
  cursor(pen, th, data, X, Y, box.y0, box.y1);
  pen.restore();
}

/** The whole plot (an export, a test): the backdrop, then the lines. */
export function drawSpeedPlot(
  pen: Pen,
  width: number,
  height: number,
  th: Theme,
  data: SpeedPlotData,
): SpeedPlotBox {
  const box = speedPlotBox(width, height, th, data);
  drawSpeedPlotBackdrop(pen, width, height, th, data, box);
  drawSpeedPlotLines(pen, th, data, box);
  return box;
}

function labels(
  pen: Pen,
  th: Theme,
  data: SpeedPlotData,
  box: SpeedPlotBox,
  X: (phi: number) => number,
  Y: (v: number) => number,
): void {
  const { x0, y0, top, step } = box;
  pen.fillStyle = th.label;
  pen.font = `${th.fontSize}px ${th.fontFamily}`;
  pen.textAlign = 'center';
  pen.textBaseline = 'top';
  const every = data.seconds > 8 ? 2 : 1;
  for (let s = 0; s <= data.seconds; s += every)
    pen.fillText(String(s), X(s / data.seconds), y0 + 4);
  pen.textAlign = 'right';
  pen.textBaseline = 'middle';
  for (let v = 0; v <= top + step / 1e6; v += step) pen.fillText(tickLabel(v, step), x0 - 5, Y(v));
  pen.textAlign = 'left';
  pen.textBaseline = 'bottom';
  pen.fillText('speed, units/s', 6, box.y1 - 6);
  pen.textAlign = 'right';
  pen.fillText('time, s', box.x1, y0 - 4);
  // The legend, in the lines' colours and styles (one font for both: each change of the
  // canvas's font is parsed anew, and the plot is drawn on every frame of a drag).
  pen.font = `600 ${th.fontSize}px ${th.fontFamily}`;
  pen.textAlign = 'left';
  pen.textBaseline = 'middle';
  const y = th.fontSize / 2 + 7;
  const entries = [
    { text: 'constant dt', color: data.colors.dt, dash: data.dtDash },
    { text: 'constant speed', color: data.colors.constant, dash: [] as readonly number[] },
  ];
  let x = x0;
  for (const e of entries) {
    pen.strokeStyle = e.color;
    pen.lineWidth = 2.5 * th.strokeScale;
    pen.setLineDash(e.dash.map((d) => d * th.strokeScale));
    pen.beginPath();
    pen.moveTo(x, y);
    pen.lineTo(x + 26, y);
    pen.stroke();
    pen.setLineDash([]);
    pen.fillStyle = e.color;
    pen.fillText(e.text, x + 32, y);
    x += 32 + e.text.length * th.fontSize * 0.62 + 18;
  }
}

function cursor(
  pen: Pen,
  th: Theme,
  data: SpeedPlotData,
  X: (phi: number) => number,
  Y: (v: number) => number,
  y0: number,
  y1: number,
): void {
  const k = th.strokeScale;
  const x = X(data.at);
  pen.strokeStyle = th.point;
  pen.lineWidth = 1.5 * k;
  pen.beginPath();
  pen.moveTo(Math.round(x) + 0.5, y1);
  pen.lineTo(Math.round(x) + 0.5, y0);
  pen.stroke();
  const n = data.dt.length - 1;
  const i = Math.min(n - 1, Math.max(0, Math.floor(data.at * n)));
  const f = data.at * n - i;
  const dtNow = data.dt[i]! * (1 - f) + data.dt[i + 1]! * f;
  for (const [v, color] of [
    [dtNow, data.colors.dt],
    [data.constant, data.colors.constant],
  ] as const) {
    pen.fillStyle = color;
    pen.strokeStyle = th.handleRing;
    pen.lineWidth = 1.5 * k;
    pen.beginPath();
    pen.arc(x, Y(v), 4.5 * Math.sqrt(k), 0, Math.PI * 2);
    pen.fill();
    pen.stroke();
  }
}
