/**
 * The end tangents the Bezier points imply, R1 = 3(P2 − P1) and R4 = 3(P4 − P3), as the scene
 * shows them: full length or at a third, drawn under and named over the curve figure by
 * render/pictures/bezierMarks.ts, as are de Casteljau's levels at t.
 */
import type { GeometryVector, Vec2 } from '../../../math';
import { add, formatPoint, scale, sub } from '../../../math';
import type { Camera } from '../../../render/camera';
import type { Theme } from '../../../render/palette';
import { GEOMETRY_COLORS } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import type { TangentMark } from '../../../render/pictures/bezierMarks';
import { drawTangentMarkLabels, drawTangentMarks } from '../../../render/pictures/bezierMarks';
import { textWidth } from '../../kit/textWidth';

export { drawDeCasteljau } from '../../../render/pictures/bezierMarks';

/** Full length shows R itself; a third of it is exactly the polygon's leg P1→P2 (or P3→P4). */
export type TangentLength = 'full' | 'third';

/**
 * Each tangent wears the colour of the control point that sets it: R1 that of P2,
 * R4 that of P3 (the arrow runs through that point).
 */
export const TANGENT_COLORS = [GEOMETRY_COLORS[1], GEOMETRY_COLORS[2]] as const;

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

/** The arrows with their words, "R1 = (3, 9)". */
function tangentMarks(g: GeometryVector, length: TangentLength): TangentMark[] {
  return tangentArrows(g, length).map((a) => ({
    from: a.from,
    to: a.to,
    label: `${a.name} = ${formatPoint(a.vector)}`,
  }));
}

/** The arrows (and, at full length, ticks at the thirds), drawn under the curve. */
export function drawTangentArrows(
  pen: Pen,
  cam: Camera,
  th: Theme,
  g: GeometryVector,
  length: TangentLength,
): void {
  drawTangentMarks(pen, cam, th, tangentMarks(g, length), length === 'full');
}

/** "R1 = (3, 9)" beside each arrow, drawn over the curve so the numbers stay legible. */
export function drawTangentLabels(
  pen: Pen,
  cam: Camera,
  th: Theme,
  g: GeometryVector,
  length: TangentLength,
): void {
  drawTangentMarkLabels(pen, cam, th, tangentMarks(g, length), g, length === 'third', textWidth);
}
