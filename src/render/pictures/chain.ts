/**
 * The continuity scene's joined path on the world plane: each segment in its own colour with
 * its control polygon (Bezier) or tangent arrows (Hermite), beads at equal steps of t so speed
 * can be seen standing still, a ring round the joint the report looks at, and the point Q(t)
 * with its velocity. Reads the curve buffers and allocates nothing per segment or sample.
 */
import type { GeometryVector, Vec2 } from '../../math';
import { formatDecimal } from '../../math';
import type { Camera } from '../camera';
import { screenX, screenY, worldToScreen } from '../camera';
import type { Theme } from '../palette';
import type { Pen } from '../pen';
import { drawArrow, drawMovingPoint, drawVelocity, haloText } from '../shapes';
import { circlePath } from '../marks';

/** Okabe–Ito pairs that alternate along the path, for light and dark backgrounds. */
const SEGMENT_COLORS_LIGHT = ['#0072B2', '#D55E00'] as const;
const SEGMENT_COLORS_DARK = ['#56B4E9', '#E69F00'] as const;
export const JOINT_COLOR = '#009E73';

export function segmentColor(k: number, th: Theme): string {
  return (th.dark ? SEGMENT_COLORS_DARK : SEGMENT_COLORS_LIGHT)[k % 2]!;
}

/** Beads every BEAD_STEP of t; drawn while the path has few enough segments to read them. */
export const BEAD_STEP = 0.1;
export const MAX_BEADED_SEGMENTS = 24;

/** The chain's curves as flat buffers (the continuity scene's ChainCurves). */
export interface ChainSamples {
  readonly count: number;
  /** Samples per segment; segment k's x, y pairs start at 2 · perSegment · k. */
  readonly perSegment: number;
  readonly samples: Float64Array;
  /** Q(u), Q'(u) or Q''(u) of segment k into out[0], out[1]. */
  at(k: number, u: number, order: 0 | 1 | 2, out: Float64Array | number[]): void;
}

export interface ChainPicture {
  readonly basis: 'bezier' | 'hermite';
  readonly segments: readonly GeometryVector[];
  /** The path parameter t ∈ [0, n], and the segment with its own u where it falls. */
  readonly t: number;
  readonly at: { readonly segment: number; readonly u: number };
  /** The shared point of the joint the report looks at, ringed; none to draw no ring. */
  readonly ring: Vec2 | undefined;
}

const POLYGON_DASH = [6, 5];
const point = new Float64Array(2);
const speedVector = new Float64Array(2);

export function drawChain(
  pen: Pen,
  cam: Camera,
  th: Theme,
  chain: ChainPicture,
  curves: ChainSamples,
): void {
  const n = Math.min(curves.count, chain.segments.length);
  // Control polygons (Bezier) or tangent arrows (Hermite), under the curve.
  if (chain.basis === 'bezier') drawControlPolygons(pen, cam, th, chain.segments, n);
  else drawTangentArrows(pen, cam, th, chain.segments, n);
  strokeSegments(pen, cam, th, curves, n);
  if (n <= MAX_BEADED_SEGMENTS) drawBeads(pen, cam, th, curves, n);
  if (chain.ring) drawJointRing(pen, cam, th, chain.ring);
  if (n > 0) drawPointAndVelocity(pen, cam, th, chain, curves);
}

/**
 * Segments of one colour share one path: a stroke per colour, not per segment. `trace` adds
 * segment k's lines to the path.
 */
function strokeByColour(pen: Pen, th: Theme, n: number, trace: (k: number) => void): void {
  for (let parity = 0; parity < 2; parity++) {
    pen.strokeStyle = segmentColor(parity, th);
    pen.beginPath();
    for (let seg = parity; seg < n; seg += 2) trace(seg);
    pen.stroke();
  }
}

/** The control polygons, dashed, a path per colour. */
function drawControlPolygons(
  pen: Pen,
  cam: Camera,
  th: Theme,
  segments: readonly GeometryVector[],
  n: number,
): void {
  pen.save();
  pen.lineWidth = 1.25 * th.strokeScale;
  pen.globalAlpha = 0.6;
  pen.setLineDash(POLYGON_DASH);
  strokeByColour(pen, th, n, (seg) => {
    const g = segments[seg]!;
    for (let r = 0; r < 4; r++) {
      const sx = screenX(cam, g[r as 0][0]);
      const sy = screenY(cam, g[r as 0][1]);
      if (r === 0) pen.moveTo(sx, sy);
      else pen.lineTo(sx, sy);
    }
  });
  pen.restore();
}

/** R1 leaves P1; R4 arrives at P4. Drawn at a third of their length, as in the lab. */
function drawTangentArrows(
  pen: Pen,
  cam: Camera,
  th: Theme,
  segments: readonly GeometryVector[],
  n: number,
): void {
  const k = th.strokeScale;
  for (let seg = 0; seg < n; seg++) {
    const [p1, p4, r1, r4] = segments[seg]!;
    const color = segmentColor(seg, th);
    const a = worldToScreen(cam, p1[0], p1[1]);
    const d = worldToScreen(cam, p4[0], p4[1]);
    const b = worldToScreen(cam, p1[0] + r1[0] / 3, p1[1] + r1[1] / 3);
    const c = worldToScreen(cam, p4[0] - r4[0] / 3, p4[1] - r4[1] / 3);
    drawArrow(pen, a, b, color, 2 * k);
    drawArrow(pen, c, d, color, 2 * k);
  }
}

/** The segments, a path per colour. */
function strokeSegments(pen: Pen, cam: Camera, th: Theme, curves: ChainSamples, n: number): void {
  const samples = curves.samples;
  const per = curves.perSegment;
  pen.save();
  pen.lineWidth = 3.25 * th.strokeScale;
  pen.lineJoin = 'round';
  pen.lineCap = 'round';
  strokeByColour(pen, th, n, (seg) => {
    const base = 2 * per * seg;
    for (let i = 0; i < per; i++) {
      const sx = screenX(cam, samples[base + 2 * i]!);
      const sy = screenY(cam, samples[base + 2 * i + 1]!);
      if (i === 0) pen.moveTo(sx, sy);
      else pen.lineTo(sx, sy);
    }
  });
  pen.restore();
}

/** Beads at equal steps of t: the distance between two is the speed times Δt. */
function drawBeads(pen: Pen, cam: Camera, th: Theme, curves: ChainSamples, n: number): void {
  pen.save();
  pen.fillStyle = th.curve;
  pen.strokeStyle = th.background;
  pen.lineWidth = 1.25;
  const steps = Math.round(1 / BEAD_STEP);
  const r = 2.6 * Math.sqrt(th.strokeScale);
  for (let seg = 0; seg < n; seg++) {
    for (let i = seg === 0 ? 0 : 1; i <= steps; i++) {
      curves.at(seg, i / steps, 0, point);
      circlePath(pen, screenX(cam, point[0]!), screenY(cam, point[1]!), r);
      pen.fill();
      pen.stroke();
    }
  }
  pen.restore();
}

/** The joint the report looks at: a dashed ring around the shared point. */
function drawJointRing(pen: Pen, cam: Camera, th: Theme, at: Vec2): void {
  const [x, y] = worldToScreen(cam, at[0], at[1]);
  pen.save();
  pen.strokeStyle = JOINT_COLOR;
  pen.lineWidth = 2 * th.strokeScale;
  pen.setLineDash([3, 3]);
  circlePath(pen, x, y, 15 * Math.sqrt(th.strokeScale));
  pen.stroke();
  pen.restore();
}

/** Q(t) and its velocity, at a third of its length (for Bezier, Q'(0)/3 reaches P2). */
function drawPointAndVelocity(
  pen: Pen,
  cam: Camera,
  th: Theme,
  chain: ChainPicture,
  curves: ChainSamples,
): void {
  const k = th.strokeScale;
  const { segment, u } = chain.at;
  curves.at(segment, u, 0, point);
  curves.at(segment, u, 1, speedVector);
  const q: Vec2 = [point[0]!, point[1]!];
  drawVelocity(pen, cam, th, q, [speedVector[0]!, speedVector[1]!], 2.25 * k);
  const at = worldToScreen(cam, q[0], q[1]);
  drawMovingPoint(pen, at, `Q(${formatDecimal(chain.t)})`, th, k, 6.5, 22);
}

/** Over a chain too dense to edit: where the handles went. */
export function drawZoomHint(pen: Pen, th: Theme, maxSegments: number): void {
  haloText(
    pen,
    `Zoom in to move points: they show when at most ${maxSegments} segments are in view.`,
    36,
    th.fontSize * 2 + 16,
    th.label,
    th.background,
    `600 ${th.fontSize + 1}px ${th.fontFamily}`,
  );
}
