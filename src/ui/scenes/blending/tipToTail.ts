/**
 * Q(t) built tip to tail on the curve view: from the origin O, the arrow
 * B1(t)·G1, then B2(t)·G2 from its tip, and so on — a point row and a tangent
 * row alike, since the sum only ever scales and adds the rows — ending at Q(t).
 */
import type { Vec2 } from '../../../math';
import { basis, formatDecimal } from '../../../math';
import { weightedSum } from '../../../math/weightedSum';
import type { WeightedSum } from '../../../math/weightedSum';
import type { Camera } from '../../../render/camera';
import { worldToScreen } from '../../../render/camera';
import type { Theme } from '../../../render/palette';
import { GEOMETRY_DASHES } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import { drawArrow, haloText } from '../../../render/shapes';
import type { CurveFigureState } from '../../parts/curveState';
import { handlesOf } from '../../parts/curveState';

export function sumOf(s: CurveFigureState): WeightedSum {
  return weightedSum(basis(s.basis).matrix, s.geometry, s.t);
}

/** The origin and every partial sum: what a fit must keep in view. */
export function tipToTailPoints(s: CurveFigureState): readonly Vec2[] {
  return sumOf(s).partial;
}

export function drawTipToTail(pen: Pen, cam: Camera, th: Theme, s: CurveFigureState): void {
  const k = th.strokeScale;
  const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
  const b = basis(s.basis);
  const { weights, partial } = sumOf(s);
  const origin = scr([0, 0]);
  // Labels go on the side of each arrow away from the handles, off the curve and its points.
  const handles = handlesOf(s.basis, s.geometry);
  const centre = scr([
    handles.reduce((sum, hd) => sum + hd.position[0], 0) / handles.length,
    handles.reduce((sum, hd) => sum + hd.position[1], 0) / handles.length,
  ]);

  const font = `600 ${th.fontSize}px ${th.fontFamily}`;
  for (let j = 0; j < 4; j++) {
    const from = scr(partial[j]!);
    let to = scr(partial[j + 1]!);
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
    if (len > 34 * k) {
      // "0.784·P1" beside the arrow's middle.
      const mid: Vec2 = [(from[0] + to[0]) / 2, (from[1] + to[1]) / 2];
      let [nx, ny] = [dy / len, -dx / len];
      if (nx * (mid[0] - centre[0]) + ny * (mid[1] - centre[1]) < 0) [nx, ny] = [-nx, -ny];
      const label = `${formatDecimal(weights[j]!)}·${b.labels[j as 0]}`;
      const width = label.length * th.fontSize * 0.6;
      const x = mid[0] + nx * 10 * k - (nx < 0 ? width : 0);
      const y = mid[1] + ny * 10 * k + (ny > 0 ? th.fontSize : 0);
      // Kept inside the view, so a sum near the edge still shows its weights.
      haloText(
        pen,
        label,
        Math.min(Math.max(x, 4), cam.width - width - 4),
        Math.min(Math.max(y, th.fontSize + 4), cam.height - 4),
        color,
        th.background,
        font,
      );
    }
  }
  // The joints where one weighted row ends and the next begins.
  pen.save();
  pen.fillStyle = th.label;
  for (let j = 1; j < 4; j++) {
    const [x, y] = scr(partial[j]!);
    pen.beginPath();
    pen.arc(x, y, 2.75 * k, 0, Math.PI * 2);
    pen.fill();
  }
  // O, where the sum starts: a solid dot, so it never reads as the ring of Q(t).
  pen.strokeStyle = th.background;
  pen.fillStyle = th.point;
  pen.lineWidth = 2 * k;
  pen.beginPath();
  pen.arc(origin[0], origin[1], 4 * k, 0, Math.PI * 2);
  pen.fill();
  pen.stroke();
  pen.restore();
  haloText(
    pen,
    'O',
    origin[0] - th.fontSize - 6 * k,
    origin[1] - 5 * k,
    th.point,
    th.background,
    `700 ${th.fontSize + 1}px ${th.fontFamily}`,
  );
}
