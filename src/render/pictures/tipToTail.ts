/**
 * Q(t) built tip to tail on the curve view (the blending scene): from the origin O, the arrow
 * B1(t)·G1, then B2(t)·G2 from its tip, and so on — a point row and a tangent row alike, since
 * the sum only ever scales and adds the rows — ending at Q(t).
 */
import type { Vec2 } from '../../math';
import { formatDecimal } from '../../math';
import type { Camera } from '../camera';
import { worldToScreen } from '../camera';
import type { Theme } from '../palette';
import { GEOMETRY_DASHES } from '../palette';
import type { Pen } from '../pen';
import { drawArrow, haloText } from '../shapes';
import { circlePath, ringedDot } from '../marks';

export interface TipToTailPicture {
  /** The weights B_j(t), and the partial sums from O (partial[0]) to Q(t) (partial[4]). */
  readonly weights: readonly number[];
  readonly partial: readonly Vec2[];
  /** The rows' names, for "0.784·P1". */
  readonly names: readonly string[];
  /** Where the figure's handles are: the weights are written on the side away from them. */
  readonly handles: readonly Vec2[];
}

export function drawTipToTailSum(pen: Pen, cam: Camera, th: Theme, v: TipToTailPicture): void {
  const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
  const n = v.handles.length;
  const centre = scr([
    v.handles.reduce((sum, p) => sum + p[0], 0) / n,
    v.handles.reduce((sum, p) => sum + p[1], 0) / n,
  ]);
  for (let j = 0; j < 4; j++) drawTerm(pen, cam, th, v, j, centre);
  drawJointsAndOrigin(pen, th, v.partial.map(scr));
}

/** The arrow of B_j(t)·G_j in the row's colour and dash, with its weight beside it. */
function drawTerm(
  pen: Pen,
  cam: Camera,
  th: Theme,
  v: TipToTailPicture,
  j: number,
  centre: Vec2,
): void {
  const k = th.strokeScale;
  const from = worldToScreen(cam, v.partial[j]![0], v.partial[j]![1]);
  let to = worldToScreen(cam, v.partial[j + 1]![0], v.partial[j + 1]![1]);
  const dx = to[0] - from[0];
  const dy = to[1] - from[1];
  const len = Math.hypot(dx, dy);
  // The last arrow stops at the rim of the Q(t) marker so its head stays visible.
  if (j === 3 && len > 14 * k) {
    const cut = 7 * k;
    to = [to[0] - (dx / len) * cut, to[1] - (dy / len) * cut];
  }
  // The scheme's row colours: the light ones read at only 3.3:1 on the dark canvas.
  const color = th.geometry[j]!;
  drawArrow(
    pen,
    from,
    to,
    color,
    2.75 * k,
    GEOMETRY_DASHES[j]!.map((d) => d * k),
  );
  if (!(len > 34 * k)) return;
  // "0.784·P1" beside the arrow's middle, on the side away from the handles.
  const mid: Vec2 = [(from[0] + to[0]) / 2, (from[1] + to[1]) / 2];
  let [nx, ny] = [dy / len, -dx / len];
  if (nx * (mid[0] - centre[0]) + ny * (mid[1] - centre[1]) < 0) [nx, ny] = [-nx, -ny];
  const label = `${formatDecimal(v.weights[j]!)}·${v.names[j]}`;
  const width = label.length * th.fontSize * 0.6;
  const x = mid[0] + nx * 10 * k - (nx < 0 ? width : 0);
  const y = mid[1] + ny * 10 * k + (ny > 0 ? th.fontSize : 0);
  // Kept inside the view, so a sum near the edge still shows its weights.
  const inX = Math.min(Math.max(x, 4), cam.width - width - 4);
  const inY = Math.min(Math.max(y, th.fontSize + 4), cam.height - 4);
  haloText(pen, label, inX, inY, color, th.background, `600 ${th.fontSize}px ${th.fontFamily}`);
}

/** Dots where one weighted row ends and the next begins, and O, where the sum starts. */
function drawJointsAndOrigin(pen: Pen, th: Theme, partial: readonly Vec2[]): void {
  const k = th.strokeScale;
  const origin = partial[0]!;
  pen.save();
  pen.fillStyle = th.label;
  for (let j = 1; j < 4; j++) {
    circlePath(pen, partial[j]![0], partial[j]![1], 2.75 * k);
    pen.fill();
  }
  // O: a solid dot, so it never reads as the ring of Q(t).
  ringedDot(pen, origin[0], origin[1], 4 * k, th.point, th.background, 2 * k);
  pen.restore();
  const font = `700 ${th.fontSize + 1}px ${th.fontFamily}`;
  haloText(
    pen,
    'O',
    origin[0] - th.fontSize - 6 * k,
    origin[1] - 5 * k,
    th.point,
    th.background,
    font,
  );
}
