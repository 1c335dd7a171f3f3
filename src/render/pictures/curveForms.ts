/**
 * One curve in the slide's three forms, one picture each (the representations scene): explicit
 * y = f(x) as two halves met by a vertical line x = c; implicit f(x, y) = 0 as the sign of f on
 * a grid of cells and its zero contour; parametric (f(u), g(u)) as a point tracing the curve.
 */
import type { Vec2 } from '../../math';
import { formatDecimal, formatShowingSign } from '../../math';
import type { Camera } from '../camera';
import { gridStep, screenToWorld, worldToScreen } from '../camera';
import type { Theme } from '../palette';
import type { Pen } from '../pen';
import { drawHandle, haloText, pathThrough } from '../shapes';
import { strokeLine } from '../marks';

export interface FormColors {
  /** The explicit halves, y = +√… and y = −√…. */
  readonly upper: string;
  readonly lower: string;
  /** The implicit cells' tints and sign glyphs, inside (f < 0) and outside (f > 0). */
  readonly insideFill: string;
  readonly outsideFill: string;
  readonly insideInk: string;
  readonly outsideInk: string;
  /** The parametric point, its angle and its coordinates. */
  readonly point: string;
  /** The vertical line x = c. */
  readonly line: string;
}

const LIGHT_COLORS: FormColors = {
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
const DARK_COLORS: FormColors = {
  upper: '#56B4E9',
  lower: '#E69F00',
  insideFill: 'rgba(86, 180, 233, 0.2)',
  outsideFill: 'rgba(230, 159, 0, 0.16)',
  insideInk: '#56B4E9',
  outsideInk: '#E69F00',
  point: '#2fc89a',
  line: '#CC79A7',
};

export function formColors(th: Theme): FormColors {
  return th.dark ? DARK_COLORS : LIGHT_COLORS;
}

/** The explicit halves differ in colour and line style (solid, dashed), so colour is never the only cue. */
const LOWER_DASH = [9, 5];

const labelFont = (th: Theme): string => `600 ${th.fontSize + 1}px ${th.fontFamily}`;
/** A rough width of a label in that font, enough to keep it in the view. */
const roughWidth = (text: string, th: Theme): number => text.length * (th.fontSize + 1) * 0.62;

export interface ExplicitView {
  /** The two halves as world polylines: y = f₁(x) above, y = f₂(x) below. */
  readonly halves: readonly [readonly Vec2[], readonly Vec2[]];
  /** The vertical line x = c, the y values where it meets the curve (top first). */
  readonly c: number;
  readonly ys: readonly number[];
  /** Where the line's handle sits (world y), with the count of values under it. */
  readonly handleY: number;
}

export function drawExplicitView(pen: Pen, cam: Camera, th: Theme, v: ExplicitView): void {
  const k = th.strokeScale;
  const colors = formColors(th);
  pen.save();
  pen.lineWidth = 3 * k;
  pen.lineCap = 'round';
  pen.strokeStyle = colors.upper;
  strokeWorld(pen, cam, v.halves[0]);
  pen.strokeStyle = colors.lower;
  pen.setLineDash(LOWER_DASH.map((d) => d * k));
  strokeWorld(pen, cam, v.halves[1]);
  pen.setLineDash([]);
  // The vertical line x = c across the whole view.
  const [sx] = worldToScreen(cam, v.c, 0);
  pen.strokeStyle = colors.line;
  pen.lineWidth = 2 * k;
  strokeLine(pen, sx, 0, sx, cam.height);
  pen.restore();
  v.ys.forEach((y, i) =>
    drawMeeting(pen, cam, th, v.c, y, y < 0 || (v.ys.length === 2 && i === 1)),
  );
  // The count under the line's handle, on whichever side has room.
  const label = `${v.ys.length} ${v.ys.length === 1 ? 'value' : 'values'} of y`;
  const w = roughWidth(label, th);
  const handleY = worldToScreen(cam, v.c, v.handleY)[1];
  const x = sx + 10 * k + w < cam.width - 4 ? sx + 10 * k : sx - 10 * k - w;
  haloText(
    pen,
    label,
    x,
    handleY + th.fontSize + 12 * k,
    colors.line,
    th.background,
    labelFont(th),
  );
}

function strokeWorld(pen: Pen, cam: Camera, pts: readonly Vec2[]): void {
  pathThrough(
    pen,
    pts.map((p) => worldToScreen(cam, p[0], p[1])),
  );
  pen.stroke();
}

/** Where x = c meets a half: a mark in the half's colour and shape, and "y = …" beside it. */
function drawMeeting(pen: Pen, cam: Camera, th: Theme, c: number, y: number, lower: boolean) {
  const k = th.strokeScale;
  const color = lower ? formColors(th).lower : formColors(th).upper;
  const at = worldToScreen(cam, c, y);
  drawHandle(pen, at, {
    color,
    ring: th.handleRing,
    radius: 6 * Math.sqrt(k),
    shape: lower ? 'tangent' : 'point',
    emphasis: 'none',
  });
  const text = `y = ${formatDecimal(y)}`;
  // Labels go right of the line unless that runs off the view.
  const w = roughWidth(text, th);
  const right = at[0] + 10 * k + w < cam.width - 4;
  const x = right ? at[0] + 10 * k : at[0] - 10 * k - w;
  haloText(pen, text, x, at[1] - 6 * k, color, th.background, labelFont(th));
}

export interface ImplicitView {
  /** f(x, y): negative inside the curve, zero on it, positive outside. */
  readonly f: (x: number, y: number) => number;
  /** The probe, with f's value written beside it. */
  readonly probe: Vec2;
}

/** The cells of the view, a nice step wide (about 25 px, larger when projected), on the grid. */
interface Cells {
  readonly cell: number;
  readonly i0: number;
  readonly i1: number;
  readonly j0: number;
  readonly j1: number;
}

function cellsInView(cam: Camera, th: Theme): Cells {
  const cell = gridStep(cam.scale, 14 + 12 * th.strokeScale);
  const [left, top] = screenToWorld(cam, 0, 0);
  const [right, bottom] = screenToWorld(cam, cam.width, cam.height);
  return {
    cell,
    i0: Math.floor(left / cell),
    i1: Math.ceil(right / cell),
    j0: Math.floor(bottom / cell),
    j1: Math.ceil(top / cell),
  };
}

export function drawImplicitView(pen: Pen, cam: Camera, th: Theme, v: ImplicitView): void {
  const k = th.strokeScale;
  const cells = cellsInView(cam, th);
  pen.save();
  drawSignCells(pen, cam, th, v.f, cells);
  drawSignGlyphs(pen, cam, th, v.f, cells);
  drawZeroContour(pen, cam, th, v.f, cells);
  pen.restore();
  const at = worldToScreen(cam, v.probe[0], v.probe[1]);
  const f = v.f(v.probe[0], v.probe[1]);
  const colors = formColors(th);
  const ink = f < 0 ? colors.insideInk : f > 0 ? colors.outsideInk : th.curve;
  haloText(
    pen,
    `f = ${formatShowingSign(f)}`,
    at[0] + 10 * k,
    at[1] + 20 * k,
    ink,
    th.background,
    labelFont(th),
  );
}

const CORNERS = [
  [0, 0],
  [1, 0],
  [1, 1],
  [0, 1],
] as const;

/**
 * Cell (i, j)'s side of the curve from its four corners: −1 all inside, +1 all outside, 0 where
 * f changes sign — the curve passes through that cell, which stays untinted (no tint past it).
 */
function cellSign(f: ImplicitView['f'], cell: number, i: number, j: number): -1 | 0 | 1 {
  let inside = 0;
  for (const [di, dj] of CORNERS) if (f((i + di) * cell, (j + dj) * cell) < 0) inside++;
  return inside === 4 ? -1 : inside === 0 ? 1 : 0;
}

/** Each cell wholly on one side tinted by it: inside in one pass, outside in the other. */
function drawSignCells(pen: Pen, cam: Camera, th: Theme, f: ImplicitView['f'], c: Cells) {
  const px = c.cell * cam.scale;
  for (let pass = 0; pass < 2; pass++) {
    pen.fillStyle = pass === 0 ? formColors(th).insideFill : formColors(th).outsideFill;
    pen.beginPath();
    for (let i = c.i0; i < c.i1; i++) {
      for (let j = c.j0; j < c.j1; j++) {
        if (cellSign(f, c.cell, i, j) !== (pass === 0 ? -1 : 1)) continue;
        const [x, y] = worldToScreen(cam, i * c.cell, (j + 1) * c.cell);
        pen.rect(x + 0.5, y + 0.5, px - 1, px - 1);
      }
    }
    pen.fill();
  }
}

/** Sign glyphs on every other tinted cell (by f at its centre), a cue besides the tint. */
function drawSignGlyphs(pen: Pen, cam: Camera, th: Theme, f: ImplicitView['f'], c: Cells) {
  const px = c.cell * cam.scale;
  pen.font = `700 ${Math.max(10, Math.min(16, px * 0.7))}px ${th.fontFamily}`;
  pen.textAlign = 'center';
  pen.textBaseline = 'middle';
  for (let i = c.i0; i < c.i1; i++) {
    for (let j = c.j0; j < c.j1; j++) {
      if (((i + j) & 1) !== 0 || cellSign(f, c.cell, i, j) === 0) continue;
      const inside = f((i + 0.5) * c.cell, (j + 0.5) * c.cell) < 0;
      const [x, y] = worldToScreen(cam, (i + 0.5) * c.cell, (j + 0.5) * c.cell);
      pen.fillStyle = inside ? formColors(th).insideInk : formColors(th).outsideInk;
      pen.globalAlpha = 0.55;
      pen.fillText(inside ? '−' : '+', x, y);
    }
  }
  pen.globalAlpha = 1;
}

/** The zero contour by marching squares on a grid three times finer: where f changes sign. */
function drawZeroContour(pen: Pen, cam: Camera, th: Theme, f: ImplicitView['f'], c: Cells) {
  pen.strokeStyle = th.curve;
  pen.lineWidth = 3 * th.strokeScale;
  pen.lineCap = 'round';
  pen.beginPath();
  const fine = c.cell / 3;
  const crossings: Vec2[] = [];
  const edge = (xa: number, ya: number, fa: number, xb: number, yb: number, fb: number): void => {
    const t = fa / (fa - fb);
    crossings.push(worldToScreen(cam, xa + (xb - xa) * t, ya + (yb - ya) * t));
  };
  for (let i = c.i0 * 3; i < c.i1 * 3; i++) {
    for (let j = c.j0 * 3; j < c.j1 * 3; j++) {
      const x0 = i * fine;
      const y0 = j * fine;
      const x1 = x0 + fine;
      const y1 = y0 + fine;
      const f00 = f(x0, y0);
      const f10 = f(x1, y0);
      const f11 = f(x1, y1);
      const f01 = f(x0, y1);
      crossings.length = 0;
      if (f00 < 0 !== f10 < 0) edge(x0, y0, f00, x1, y0, f10);
      if (f10 < 0 !== f11 < 0) edge(x1, y0, f10, x1, y1, f11);
      if (f11 < 0 !== f01 < 0) edge(x1, y1, f11, x0, y1, f01);
      if (f01 < 0 !== f00 < 0) edge(x0, y1, f01, x0, y0, f00);
      for (let k = 0; k + 1 < crossings.length; k += 2) {
        pen.moveTo(crossings[k]![0], crossings[k]![1]);
        pen.lineTo(crossings[k + 1]![0], crossings[k + 1]![1]);
      }
    }
  }
  pen.stroke();
}

export interface ParametricView {
  /** (f(u), g(u)), for u from 0 to `period`, once round the curve. */
  readonly point: (u: number) => Vec2;
  readonly period: number;
  /** How far the point has come. */
  readonly u: number;
}

const TRACE_STEPS = 180;

export function drawParametricView(pen: Pen, cam: Camera, th: Theme, v: ParametricView): void {
  pen.save();
  pen.lineCap = 'round';
  drawTrace(pen, cam, th, v);
  drawAngleAndCoordinates(pen, cam, th, v);
  pen.restore();
  drawParametricLabels(pen, cam, th, v);
}

/** The rest of the curve, still to come, faint and dotted; the part traced so far, u from 0. */
function drawTrace(pen: Pen, cam: Camera, th: Theme, v: ParametricView): void {
  const k = th.strokeScale;
  const along = (count: number, u: (i: number) => number): void => {
    pen.beginPath();
    for (let i = 0; i <= count; i++) {
      const [x, y] = v.point(u(i));
      const q = worldToScreen(cam, x, y);
      if (i === 0) pen.moveTo(q[0], q[1]);
      else pen.lineTo(q[0], q[1]);
    }
    pen.stroke();
  };
  pen.strokeStyle = th.polygon;
  pen.lineWidth = 1.5 * k;
  pen.setLineDash([2 * k, 5 * k]);
  along(TRACE_STEPS, (i) => (i / TRACE_STEPS) * v.period);
  pen.setLineDash([]);
  pen.strokeStyle = th.curve;
  pen.lineWidth = 3.5 * k;
  const n = Math.max(1, Math.ceil((v.u / v.period) * TRACE_STEPS));
  along(n, (i) => (v.u * i) / n);
}

/** The radius of the angle's arc, in world units. */
const ANGLE_RADIUS = 0.55;

/** The angle u at the origin, the radius to the point, and its projections f(u), g(u) on the axes. */
function drawAngleAndCoordinates(pen: Pen, cam: Camera, th: Theme, v: ParametricView): void {
  const k = th.strokeScale;
  const o = worldToScreen(cam, 0, 0);
  const q = v.point(v.u);
  const qs = worldToScreen(cam, q[0], q[1]);
  pen.strokeStyle = formColors(th).point;
  pen.lineWidth = 2 * k;
  pen.beginPath();
  pen.arc(o[0], o[1], ANGLE_RADIUS * cam.scale, 0, -v.u, true);
  pen.stroke();
  pen.strokeStyle = th.polygon;
  pen.lineWidth = 1.25 * k;
  strokeLine(pen, o[0], o[1], qs[0], qs[1]);
  pen.setLineDash([5 * k, 4 * k]);
  pen.strokeStyle = formColors(th).point;
  pen.beginPath();
  pen.moveTo(qs[0], qs[1]);
  pen.lineTo(qs[0], o[1]);
  pen.moveTo(qs[0], qs[1]);
  pen.lineTo(o[0], qs[1]);
  pen.stroke();
}

/** "u" in the angle, "f(u)" on the x axis under the point, "g(u)" on the y axis beside it. */
function drawParametricLabels(pen: Pen, cam: Camera, th: Theme, v: ParametricView): void {
  const k = th.strokeScale;
  const o = worldToScreen(cam, 0, 0);
  const q = v.point(v.u);
  const qs = worldToScreen(cam, q[0], q[1]);
  const r = ANGLE_RADIUS * cam.scale;
  const color = formColors(th).point;
  const font = labelFont(th);
  const mid = v.u / 2;
  const ux = o[0] + Math.cos(mid) * (r + 6 * k);
  const uy = o[1] - Math.sin(mid) * (r + 6 * k) + th.fontSize / 2;
  haloText(pen, 'u', ux, uy, color, th.background, `italic ${font}`);
  const fy = o[1] + (q[1] >= 0 ? th.fontSize + 10 : -6);
  haloText(pen, 'f(u)', qs[0] - 14 * k, fy, color, th.background, font);
  const gx = o[0] + (q[0] >= 0 ? -42 * k : 6);
  haloText(pen, 'g(u)', gx, qs[1] + 6, color, th.background, font);
}
