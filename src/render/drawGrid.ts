/** A light grid with labelled axes, in world units, y up. */
import type { Camera } from './camera';
import { gridStep, screenToWorld, worldToScreen } from './camera';
import type { Box } from './labelPlacement';
import { overlaps } from './labelPlacement';
import type { Pen } from './pen';
import type { Theme } from './palette';

/** The decimals a tick label needs so that ticks `step` apart read differently (0.0002 → 4). */
export function tickDecimals(step: number): number {
  // Steps are 1, 2 or 5 × 10^k: k < 0 needs -k decimals.
  return Math.max(0, Math.min(20, -Math.floor(Math.log10(step) + 1e-9)));
}

/**
 * Grid label text: a plain decimal (never an exponent, as every number the app prints), with
 * the precision the step needs, so neighbouring ticks never share a label; never "-0".
 */
export function tickLabel(value: number, step: number): string {
  // Snap to the step so 0.30000000000000004 reads 0.3.
  const snapped = Math.round(value / step) * step;
  const text = snapped.toFixed(tickDecimals(step));
  return /^-0(\.0*)?$/.test(text) ? text.slice(1) : text;
}

/**
 * Label every n-th tick (n = 1, 2, 5, 10, …) so labels `width` px wide never touch: long
 * labels (999990.0005) far out or deep in keep to every second or fifth line.
 */
export function labelEvery(spacingPx: number, widthPx: number): number {
  for (let n = 1; ; n *= 10) {
    for (const m of [1, 2, 5]) if (spacingPx * n * m >= widthPx + 8) return n * m;
    if (n > 1e6) return n;
  }
}

/** The drawn grid's step in world units; keyboard steps and drag precision derive from it. */
export function gridSpacing(scale: number, theme: Theme): number {
  // Labels grow with the type size (projector mode), so the lines spread out with them.
  return gridStep(scale, 56 + theme.fontSize * 2);
}

/** The minor lines at a fifth of `step`, then the major ones at `step`, pixel-aligned. */
function drawGridLines(pen: Pen, cam: Camera, theme: Theme, step: number): void {
  const [left, top] = screenToWorld(cam, 0, 0);
  const [right, bottom] = screenToWorld(cam, cam.width, cam.height);
  pen.lineWidth = 1;
  pen.setLineDash([]);
  for (let pass = 0; pass < 2; pass++) {
    pen.strokeStyle = pass === 0 ? theme.gridMinor : theme.gridMajor;
    pen.beginPath();
    const sub = pass === 0 ? 5 : 1;
    const s = step / sub;
    for (let i = Math.ceil(left / s); i <= Math.floor(right / s); i++) {
      if (pass === 0 && i % sub === 0) continue;
      const sx = Math.round(worldToScreen(cam, i * s, 0)[0]) + 0.5;
      pen.moveTo(sx, 0);
      pen.lineTo(sx, cam.height);
    }
    for (let i = Math.ceil(bottom / s); i <= Math.floor(top / s); i++) {
      if (pass === 0 && i % sub === 0) continue;
      const sy = Math.round(worldToScreen(cam, 0, i * s)[1]) + 0.5;
      pen.moveTo(0, sy);
      pen.lineTo(cam.width, sy);
    }
    pen.stroke();
  }
}

/** The axes through the origin, where they are in view. */
function drawAxes(pen: Pen, cam: Camera, theme: Theme): void {
  const [originX, originY] = worldToScreen(cam, 0, 0);
  pen.strokeStyle = theme.axis;
  pen.lineWidth = 1.25 * theme.strokeScale;
  pen.beginPath();
  if (originY >= 0 && originY <= cam.height) {
    pen.moveTo(0, Math.round(originY) + 0.5);
    pen.lineTo(cam.width, Math.round(originY) + 0.5);
  }
  if (originX >= 0 && originX <= cam.width) {
    pen.moveTo(Math.round(originX) + 0.5, 0);
    pen.lineTo(Math.round(originX) + 0.5, cam.height);
  }
  pen.stroke();
}

/** The grid's gap from the canvas edge and the axes to their labels, CSS px. */
const PAD = 4;

/** Where the axis is drawn: at the world's 0, or pinned to the view's edge when it is off. */
function axesAt(cam: Camera): { readonly axisX: number; readonly axisY: number } {
  const [originX, originY] = worldToScreen(cam, 0, 0);
  return {
    axisX: Math.min(Math.max(originX, 0), cam.width),
    axisY: Math.min(Math.max(originY, 0), cam.height),
  };
}

/**
 * The boxes of the axis names "x" (at the right end of the x axis) and "y" (at the top of the
 * y axis), as drawGrid places them: other labels keep off them (labelPlacement). `corner` is a
 * word the view writes in its top left corner (a draughtsman's view's name, "Top (x, y)"): a
 * name it would cover goes just below it, still beside its axis.
 */
export function axisNameBoxes(cam: Camera, theme: Theme, corner?: Box): readonly [x: Box, y: Box] {
  const { axisX, axisY } = axesAt(cam);
  const size = theme.fontSize + 1;
  // An italic x or y is narrower than its size; a box that wide leaves room for the halo.
  const w = size;
  const xBottom = axisY - PAD < theme.fontSize ? axisY + theme.fontSize + 2 * PAD : axisY - PAD;
  const yLeft = axisX + PAD * 2 > cam.width - 20 ? axisX - 14 : axisX + PAD * 2;
  const clear = (b: Box): Box =>
    corner && overlaps(b, corner) ? { ...b, y: corner.y + corner.h + PAD } : b;
  return [
    clear({ x: cam.width - PAD - w, y: xBottom - size, w, h: size }),
    clear({ x: yLeft, y: PAD, w, h: size }),
  ];
}

/**
 * The grid, its axes and their labels. `names` are the axis names written at the positive ends:
 * x and y in the plane; a draughtsman's view of space names its own two (x, z in the front view).
 * `corner`: the box of the view's own word in its top left corner, which no label covers.
 */
export function drawGrid(
  pen: Pen,
  cam: Camera,
  theme: Theme,
  names: readonly [string, string] = ['x', 'y'],
  corner?: Box,
): void {
  const step = gridSpacing(cam.scale, theme);
  pen.save();
  pen.fillStyle = theme.background;
  pen.fillRect(0, 0, cam.width, cam.height);
  drawGridLines(pen, cam, theme, step);
  drawAxes(pen, cam, theme);
  const [xName, yName] = axisNameBoxes(cam, theme, corner);
  drawTickLabels(pen, cam, theme, step, { corner, yName });
  // Axis names at the positive ends.
  pen.font = `italic ${theme.fontSize + 1}px ${theme.fontFamily}`;
  pen.textAlign = 'right';
  pen.textBaseline = 'bottom';
  pen.fillText(names[0], xName.x + xName.w, xName.y + xName.h);
  pen.textAlign = 'left';
  pen.textBaseline = 'top';
  pen.fillText(names[1], yName.x, yName.y);
  pen.restore();
}

/**
 * The tick labels and the origin's 0, pinned to the view's edge when an axis is off-screen.
 * Left out: a label the view's edge would cut, one the corner's word would cover, and those
 * where the y axis's name went (`yName`).
 */
function drawTickLabels(
  pen: Pen,
  cam: Camera,
  theme: Theme,
  step: number,
  keepOff: { readonly corner: Box | undefined; readonly yName: Box },
): void {
  const { corner, yName } = keepOff;
  const [left, top] = screenToWorld(cam, 0, 0);
  const [right, bottom] = screenToWorld(cam, cam.width, cam.height);
  const firstX = Math.ceil(left / step);
  const lastX = Math.floor(right / step);
  const firstY = Math.ceil(bottom / step);
  const lastY = Math.floor(top / step);
  const [originX, originY] = worldToScreen(cam, 0, 0);
  const pad = PAD;
  const { axisX, axisY } = axesAt(cam);
  pen.fillStyle = theme.label;
  pen.font = `${theme.fontSize}px ${theme.fontFamily}`;
  const labelY = Math.min(Math.max(axisY + pad, pad), cam.height - theme.fontSize - pad);
  pen.textAlign = 'center';
  pen.textBaseline = 'top';
  // The widest label decides how many lines one label may span (a digit is ~0.6 em).
  const widest = Math.max(
    tickLabel(firstX * step, step).length,
    tickLabel(lastX * step, step).length,
  );
  const every = labelEvery(step * cam.scale, widest * theme.fontSize * 0.6);
  // A label the view's edge would cut is left out (a digit is ~0.6 em, as above), and one the
  // corner's word would cover.
  const across = (text: string) => text.length * theme.fontSize * 0.6;
  const covered = (x: number, y: number, w: number): boolean =>
    corner !== undefined && overlaps({ x, y, w, h: theme.fontSize }, corner);
  for (let i = firstX; i <= lastX; i++) {
    if (i === 0 || i % every !== 0) continue;
    const [sx] = worldToScreen(cam, i * step, 0);
    if (sx < 12 || sx > cam.width - 28) continue; // leave room for the axis name
    const text = tickLabel(i * step, step);
    const half = across(text) / 2;
    if (sx - half < 0 || sx + half > cam.width || covered(sx - half, labelY, 2 * half)) continue;
    pen.fillText(text, sx, labelY);
  }
  const leftSide = axisX > cam.width - 40;
  pen.textAlign = leftSide ? 'right' : 'left';
  pen.textBaseline = 'middle';
  const labelX = leftSide ? Math.min(axisX - pad, cam.width - pad) : Math.max(axisX + pad, pad);
  const half = theme.fontSize / 2;
  for (let i = firstY; i <= lastY; i++) {
    if (i === 0) continue;
    const [, sy] = worldToScreen(cam, 0, i * step);
    // Room for the axis name, wherever it went.
    if (sy < theme.fontSize + 14 + yName.y - PAD || sy > cam.height - 10) continue;
    const text = tickLabel(i * step, step);
    const w = across(text);
    const [from, to] = leftSide ? [labelX - w, labelX] : [labelX, labelX + w];
    if (sy + half > cam.height || from < 0 || to > cam.width || covered(from, sy - half, w))
      continue;
    pen.fillText(text, labelX, sy);
  }
  const zeroFits =
    originX + pad + across('0') <= cam.width &&
    originY + pad + theme.fontSize <= cam.height &&
    !covered(originX + pad, originY + pad, across('0'));
  if (originX >= 0 && originY >= 0 && zeroFits) {
    pen.textAlign = 'left';
    pen.textBaseline = 'top';
    pen.fillText('0', originX + pad, originY + pad);
  }
}
