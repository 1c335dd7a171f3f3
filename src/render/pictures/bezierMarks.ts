/**
 * The marks the Bezier scene adds to the curve figure: the end tangents R1 = 3(P2 − P1) and
 * R4 = 3(P4 − P3) as arrows with their values, and de Casteljau's levels at t.
 */
import type { Vec2 } from '../../math';
import type { Camera } from '../camera';
import { worldToScreen } from '../camera';
import type { Theme } from '../palette';
import type { Pen, TextWidth } from '../pen';
import { drawArrow, haloText, pathThrough } from '../shapes';

/** One tangent as drawn (world): R1 leaves P1, R4 arrives at P4; and its words, "R1 = (3, 9)". */
export interface TangentMark {
  readonly from: Vec2;
  readonly to: Vec2;
  readonly label: string;
}

/**
 * The arrows in the colours of P2 and P3 (each runs through its point) and, at full length,
 * ticks at the thirds: the control point sits on one of them (R = 3 × the leg).
 */
export function drawTangentMarks(
  pen: Pen,
  cam: Camera,
  th: Theme,
  marks: readonly TangentMark[],
  full: boolean,
): void {
  const k = th.strokeScale;
  marks.forEach((mark, i) => {
    const color = th.geometry[i + 1]!;
    const a = worldToScreen(cam, mark.from[0], mark.from[1]);
    const b = worldToScreen(cam, mark.to[0], mark.to[1]);
    drawArrow(pen, a, b, color, 2.75 * k);
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const len = Math.hypot(dx, dy);
    if (!full || !(len > 1)) return;
    const [ux, uy] = [dx / len, dy / len];
    pen.save();
    pen.strokeStyle = color;
    pen.lineWidth = 2 * k;
    pen.beginPath();
    for (const f of [1 / 3, 2 / 3]) {
      const mx = a[0] + dx * f;
      const my = a[1] + dy * f;
      pen.moveTo(mx - uy * 6 * k, my + ux * 6 * k);
      pen.lineTo(mx + uy * 6 * k, my - ux * 6 * k);
    }
    pen.stroke();
    pen.restore();
  });
}

/**
 * Each tangent's words beside its arrow, on the side away from the control polygon's centre
 * (off the curve), kept inside the view; drawn over the curve so the numbers stay legible.
 * `third` adds the reminder that the arrows are drawn at a third, where the view has room.
 */
export function drawTangentMarkLabels(
  pen: Pen,
  cam: Camera,
  th: Theme,
  marks: readonly TangentMark[],
  polygon: readonly Vec2[],
  third: boolean,
  textWidth: TextWidth,
): void {
  const k = th.strokeScale;
  const sum = polygon.reduce((acc, p): Vec2 => [acc[0] + p[0], acc[1] + p[1]], [0, 0]);
  const centre = worldToScreen(cam, sum[0] / polygon.length, sum[1] / polygon.length);
  // A narrow view (a phone) has no room for the reminder; the legend says it.
  const note = third && cam.width >= 560 ? ' · drawn at ⅓' : '';
  const font = `600 ${th.fontSize + 1}px ${th.fontFamily}`;
  marks.forEach((mark, i) => {
    const a = worldToScreen(cam, mark.from[0], mark.from[1]);
    const b = worldToScreen(cam, mark.to[0], mark.to[1]);
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const len = Math.hypot(dx, dy);
    const [ux, uy] = len > 1 ? [dx / len, dy / len] : [1, 0];
    const mid: Vec2 = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
    let [nx, ny] = [-uy, ux];
    if (nx * (mid[0] - centre[0]) + ny * (mid[1] - centre[1]) < 0) [nx, ny] = [-nx, -ny];
    const text = `${mark.label}${note}`;
    const width = textWidth(text, font);
    const off = 14 * k;
    // Anchor the text so it grows away from the arrow on the chosen side.
    const x = mid[0] + nx * off - (nx < -0.3 ? width : nx <= 0.3 ? width / 2 : 0);
    const y = mid[1] + ny * off + (ny > 0.3 ? th.fontSize + 2 : ny >= -0.3 ? th.fontSize / 2 : 0);
    // Kept inside the view, so a tangent near the edge still shows its numbers.
    const inX = Math.min(Math.max(x, 6), cam.width - width - 6);
    const inY = Math.min(Math.max(y, th.fontSize + 6), cam.height - 6);
    haloText(pen, text, inX, inY, th.geometry[i + 1]!, th.background, font);
  });
}

export const LEVEL_1_COLOR = '#56B4E9';

/**
 * One colour and one shape per de Casteljau level: sky blue squares, then triangles in the
 * velocity's purple — the last level's segment points along Q′(t).
 */
export function levelColor(level: number, th: Theme): string {
  return level === 1 ? LEVEL_1_COLOR : th.velocity;
}

/** de Casteljau's levels after the control polygon: lines between lerps, marks per level. */
export function drawDeCasteljau(
  pen: Pen,
  cam: Camera,
  th: Theme,
  levels: readonly (readonly Vec2[])[],
): void {
  const k = th.strokeScale;
  // levels[0] is the control polygon (drawn by the curve figure); the last is Q(t) itself.
  for (let level = 1; level < levels.length - 1; level++) {
    const pts = (levels[level] ?? []).map((p) => worldToScreen(cam, p[0], p[1]));
    const color = levelColor(level, th);
    pen.save();
    pen.strokeStyle = color;
    pen.lineWidth = (level === levels.length - 2 ? 2.25 : 1.75) * k;
    pen.lineCap = 'round';
    pathThrough(pen, pts);
    pen.stroke();
    for (const at of pts) levelMark(pen, th, at, level, color);
    pen.restore();
  }
}

/** Squares for the first level, triangles for the second: shape as well as colour. */
function levelMark(pen: Pen, th: Theme, [x, y]: Vec2, level: number, color: string): void {
  const k = th.strokeScale;
  pen.fillStyle = color;
  pen.strokeStyle = th.background;
  pen.lineWidth = 1.5 * k;
  pen.beginPath();
  const r = 5 * Math.sqrt(k);
  if (level === 1) {
    pen.rect(x - r, y - r, 2 * r, 2 * r);
  } else {
    pen.moveTo(x, y - r * 1.25);
    pen.lineTo(x + r * 1.15, y + r * 0.8);
    pen.lineTo(x - r * 1.15, y + r * 0.8);
    pen.closePath();
  }
  pen.fill();
  pen.stroke();
}
