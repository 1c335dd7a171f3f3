/**
 * The marks the Bezier scene adds to the shared curve figure: the end tangents
 * R1 = 3(P2 − P1) and R4 = 3(P4 − P3) as arrows, and de Casteljau's levels at t.
 */
import type { GeometryVector, Vec2 } from '../../../math';
import { add, formatPoint, scale, sub } from '../../../math';
import type { Camera } from '../../../render/camera';
import { worldToScreen } from '../../../render/camera';
import type { Theme } from '../../../render/palette';
import { GEOMETRY_COLORS } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import { drawArrow, haloText } from '../../../render/shapes';
import { textWidth } from '../../kit/textWidth';

/** Full length shows R itself; a third of it is exactly the polygon's leg P1→P2 (or P3→P4). */
export type TangentLength = 'full' | 'third';

/**
 * Each tangent wears the colour of the control point that sets it: R1 that of P2,
 * R4 that of P3 (the arrow runs through that point).
 */
export const TANGENT_COLORS = [GEOMETRY_COLORS[1], GEOMETRY_COLORS[2]] as const;

/**
 * One colour and one shape per de Casteljau level: sky blue squares, then triangles
 * in the velocity's purple — the last level's segment points along Q′(t).
 */
export function levelColor(level: number, th: Theme): string {
  return level === 1 ? LEVEL_1_COLOR : th.velocity;
}
export const LEVEL_1_COLOR = '#56B4E9';

export interface TangentArrow {
  readonly name: 'R1' | 'R4';
  readonly vector: Vec2;
  /** Tail and head of the arrow as drawn (world). */
  readonly from: Vec2;
  readonly to: Vec2;
}

/** R1 = 3(P2 − P1) and R4 = 3(P4 − P3): the Hermite tangents the Bezier points imply. */
export function bezierTangents(g: GeometryVector): readonly [Vec2, Vec2] {
  const [p1, p2, p3, p4] = g;
  return [scale(sub(p2, p1), 3), scale(sub(p4, p3), 3)];
}

/** The arrows as drawn: R1 leaves P1, R4 arrives at P4 (as the Hermite view draws them). */
export function tangentArrows(
  g: GeometryVector,
  length: TangentLength,
  tangents: readonly [Vec2, Vec2] = bezierTangents(g),
): readonly [TangentArrow, TangentArrow] {
  const k = length === 'full' ? 1 : 1 / 3;
  const [r1, r4] = tangents;
  return [
    { name: 'R1', vector: r1, from: g[0], to: add(g[0], scale(r1, k)) },
    { name: 'R4', vector: r4, from: sub(g[3], scale(r4, k)), to: g[3] },
  ];
}

/** The arrows (and, at full length, ticks at the thirds), drawn under the curve. */
export function drawTangentArrows(
  pen: Pen,
  cam: Camera,
  th: Theme,
  g: GeometryVector,
  length: TangentLength,
): void {
  const k = th.strokeScale;
  const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
  tangentArrows(g, length).forEach((arrow, i) => {
    const color = th.geometry[i + 1]!;
    const a = scr(arrow.from);
    const b = scr(arrow.to);
    drawArrow(pen, a, b, color, 2.75 * k);
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const len = Math.hypot(dx, dy);
    if (length !== 'full' || !(len > 1)) return;
    // Ticks at the thirds: the control point sits on one of them (R = 3 × the leg).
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

/** "R1 = (3, 9)" beside each arrow, drawn over the curve so the numbers stay legible. */
export function drawTangentLabels(
  pen: Pen,
  cam: Camera,
  th: Theme,
  g: GeometryVector,
  length: TangentLength,
): void {
  const k = th.strokeScale;
  const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
  // Labels go on the side away from the polygon's centre, off the curve.
  const centre = scr(scale(add(add(g[0], g[1]), add(g[2], g[3])), 0.25));
  // A narrow view (a phone) has no room for the reminder; the legend says it.
  const note = length === 'third' && cam.width >= 560 ? ' · drawn at ⅓' : '';
  const font = `600 ${th.fontSize + 1}px ${th.fontFamily}`;
  tangentArrows(g, length).forEach((arrow, i) => {
    const a = scr(arrow.from);
    const b = scr(arrow.to);
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const len = Math.hypot(dx, dy);
    const [ux, uy] = len > 1 ? [dx / len, dy / len] : [1, 0];
    const mid: Vec2 = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
    let [nx, ny] = [-uy, ux];
    if (nx * (mid[0] - centre[0]) + ny * (mid[1] - centre[1]) < 0) [nx, ny] = [-nx, -ny];
    const text = `${arrow.name} = ${formatPoint(arrow.vector)}${note}`;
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

/** de Casteljau's levels after the control polygon: lines between lerps, marks per level. */
export function drawDeCasteljau(
  pen: Pen,
  cam: Camera,
  th: Theme,
  levels: readonly (readonly Vec2[])[],
): void {
  const k = th.strokeScale;
  const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
  // levels[0] is the control polygon (drawn by the curve figure); the last is Q(t) itself.
  for (let level = 1; level < levels.length - 1; level++) {
    const pts = (levels[level] ?? []).map(scr);
    const color = levelColor(level, th);
    pen.save();
    pen.strokeStyle = color;
    pen.lineWidth = (level === levels.length - 2 ? 2.25 : 1.75) * k;
    pen.lineCap = 'round';
    pen.beginPath();
    pts.forEach(([x, y], i) => (i === 0 ? pen.moveTo(x, y) : pen.lineTo(x, y)));
    pen.stroke();
    for (const [x, y] of pts) {
      pen.fillStyle = color;
      pen.strokeStyle = th.background;
      pen.lineWidth = 1.5 * k;
      pen.beginPath();
      const r = 5 * Math.sqrt(k);
      if (level === 1) {
        // Squares for the first level, triangles for the second: shape as well as colour.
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
    pen.restore();
  }
}
