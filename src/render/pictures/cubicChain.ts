/**
 * The cubic scene's picture: the curve Q(t) = T·C, the rows of C laid tip to tail (d, then c,
 * b, a, ending at Q(1)), the same links weighted by T(t) ending at Q(t), and the velocity
 * Q'(t) = T'·C as an arrow at the moving point.
 */
import type { Vec2 } from '../../math';
import { formatDecimal } from '../../math';
import type { Camera } from '../camera';
import { worldToScreen } from '../camera';
import type { Theme } from '../palette';
import { GEOMETRY_DASHES } from '../palette';
import type { Pen } from '../pen';
import { drawArrow, drawMovingPoint, drawVelocity, haloText, strokeCurve } from '../shapes';

export interface CubicPicture {
  /** The chain's vertices: d, d + c, d + c + b, d + c + b + a = Q(1). */
  readonly tips: readonly Vec2[];
  /** The row of C each link is (d first: 3, 2, 1, 0), and the rows' names (a, b, c, d). */
  readonly rows: readonly number[];
  readonly names: readonly string[];
  /** The curve's samples, x0, y0, x1, y1, … */
  readonly samples: Float64Array;
  readonly t: number;
  /** Q(t) and Q'(t). */
  readonly q: Vec2;
  readonly velocity: Vec2;
  /** The chain weighted by T(t), d to Q(t); none when the sum is not shown. */
  readonly weighted: readonly Vec2[] | undefined;
}

export function drawCubicPicture(pen: Pen, cam: Camera, th: Theme, v: CubicPicture): void {
  const k = th.strokeScale;
  const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
  // d as a position vector from the origin: thin, it is where the chain starts.
  drawArrow(pen, scr([0, 0]), scr(v.tips[0]!), th.polygon, 1.25 * k, [4, 4]);
  drawFullLinks(pen, cam, th, v);
  strokeCurve(pen, cam, th, v.samples);
  // Q(t) = d + t·c + t²·b + t³·a, the same links scaled by T(t), tip to tail.
  if (v.weighted) {
    for (let link = 1; link < 4; link++) {
      const color = th.geometry[v.rows[link]!]!;
      drawArrow(pen, scr(v.weighted[link - 1]!), scr(v.weighted[link]!), color, 2.5 * k);
    }
  }
  drawVelocity(pen, cam, th, v.q, v.velocity, 2.5 * k);
  drawMovingPoint(pen, scr(v.q), `Q(${formatDecimal(v.t)})`, th, k, 6, 20);
}

/** The links c, b, a at full length (t = 1), faint, each named at its middle: they end at Q(1). */
function drawFullLinks(pen: Pen, cam: Camera, th: Theme, v: CubicPicture): void {
  const k = th.strokeScale;
  const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
  for (let link = 1; link < 4; link++) {
    const i = v.rows[link]!;
    const [from, to] = [v.tips[link - 1]!, v.tips[link]!];
    pen.save();
    pen.globalAlpha = 0.55;
    const dash = GEOMETRY_DASHES[i]!.map((x) => x * k);
    drawArrow(pen, scr(from), scr(to), th.geometry[i]!, 2 * k, dash);
    pen.restore();
    const mid = scr([(from[0] + to[0]) / 2, (from[1] + to[1]) / 2]);
    const font = `italic 600 ${th.fontSize + 2}px ${th.fontFamily}`;
    haloText(
      pen,
      v.names[i]!,
      mid[0] + 6 * k,
      mid[1] - 4 * k,
      th.geometry[i]!,
      th.background,
      font,
    );
  }
}
