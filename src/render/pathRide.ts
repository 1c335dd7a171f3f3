/**
 * A movement path in the 3D view: the loop of segments, the arms from each joint to its two
 * handles, beads where each ride is at equal steps of time, and on request the Frenet frame
 * T, N, B at a point with its osculating circle (radius 1/κ, in the plane of T and N).
 */
import type { Vec3 } from '../math/vector3';
import { pixelsPerUnit } from './camera3d';
import type { Pen } from './pen';
import { haloText } from './shapes';
import type { SpaceFrame } from './space';
import { drawArrow3, segmentTo, strokeCircle3, strokePolyline3 } from './space';

export interface Beads {
  readonly points: readonly Vec3[];
  readonly color: string;
  /** Rings rather than discs: the two rides' beads tell apart without their colour. */
  readonly hollow: boolean;
}

export interface FrenetPicture {
  readonly point: Vec3;
  /** The vectors that exist here (unit length), each with its colour and name. */
  readonly arrows: readonly {
    readonly direction: Vec3;
    readonly color: string;
    readonly label: string;
  }[];
  /** The osculating circle, where the curvature is defined and not 0. */
  readonly circle?: {
    readonly centre: Vec3;
    readonly radius: number;
    /** From the centre to the point, and along the tangent: the circle's plane. */
    readonly u: Vec3;
    readonly v: Vec3;
    readonly color: string;
  };
}

export interface PathPicture {
  /** The whole loop sampled: x0, y0, z0, x1, …. */
  readonly samples: Float64Array;
  /** Each joint to its handle: the lines P3–P4–P5 of the lecture's C1 joint. */
  readonly arms: readonly (readonly [Vec3, Vec3])[];
  readonly beads: readonly Beads[];
  readonly frenet?: FrenetPicture;
}

/** The path, its arms, its shadow on the ground (3D view), and the beads. */
export function drawPath(pen: Pen, frame: SpaceFrame, picture: PathPicture): void {
  const th = frame.theme;
  const k = th.strokeScale;
  const count = picture.samples.length / 3;
  pen.save();
  pen.lineJoin = 'round';
  pen.lineCap = 'round';
  if (frame.kind === 'orbit') {
    pen.strokeStyle = th.polygon;
    pen.globalAlpha = 0.55;
    pen.lineWidth = 2 * k;
    strokePolyline3(pen, frame, picture.samples, count, true);
    pen.globalAlpha = 1;
  }
  pen.strokeStyle = th.polygon;
  pen.lineWidth = 1.25 * k;
  pen.beginPath();
  for (const [a, b] of picture.arms) segmentTo(pen, frame, a, b);
  pen.stroke();
  pen.strokeStyle = th.curve;
  pen.lineWidth = 3 * k;
  strokePolyline3(pen, frame, picture.samples, count);
  pen.restore();
  for (const beads of picture.beads) drawBeads(pen, frame, beads);
}

/** The beads' world and screen points, reused: every view draws 48 beads every frame of a drag. */
let beadWorld = new Float64Array(0);
let beadScreen = new Float64Array(0);

function drawBeads(pen: Pen, frame: SpaceFrame, beads: Beads): void {
  const th = frame.theme;
  const k = th.strokeScale;
  const r = (beads.hollow ? 3.6 : 2.8) * Math.sqrt(k);
  const n = beads.points.length;
  if (beadWorld.length < 3 * n)
    [beadWorld, beadScreen] = [new Float64Array(3 * n), new Float64Array(4 * n)];
  beads.points.forEach((p, i) => beadWorld.set(p, 3 * i));
  const at = frame.projectMany(beadWorld, n, beadScreen);
  pen.save();
  pen.beginPath();
  for (let i = 0; i < n; i++) {
    if (at[4 * i + 3] !== 1) continue;
    const x = at[4 * i]!;
    const y = at[4 * i + 1]!;
    pen.moveTo(x + r, y);
    pen.arc(x, y, r, 0, Math.PI * 2);
  }
  if (beads.hollow) {
    pen.strokeStyle = beads.color;
    pen.lineWidth = 1.5 * k;
    pen.stroke();
  } else {
    pen.fillStyle = beads.color;
    pen.fill();
  }
  pen.restore();
}

/** T, N, B as arrows `length` px long at the point's depth, named at their tips, and the circle. */
export function drawFrenet(pen: Pen, frame: SpaceFrame, f: FrenetPicture, length = 58): void {
  const th = frame.theme;
  const k = th.strokeScale;
  const at = frame.project(f.point);
  if (!at.visible) return;
  if (f.circle) {
    pen.save();
    pen.strokeStyle = f.circle.color;
    pen.lineWidth = 1.5 * k;
    pen.setLineDash([5 * k, 4 * k]);
    strokeCircle3(pen, frame, f.circle.centre, f.circle.radius, f.circle.u, f.circle.v);
    pen.restore();
  }
  const l = (length * k) / Math.max(1e-9, pixelsPerUnit(frame.camera, at.depth));
  const font = `700 ${th.fontSize + 1}px ${th.fontFamily}`;
  for (const a of f.arrows) {
    const tip: Vec3 = [
      f.point[0] + l * a.direction[0],
      f.point[1] + l * a.direction[1],
      f.point[2] + l * a.direction[2],
    ];
    drawArrow3(pen, frame, f.point, tip, a.color, 2.25 * k);
    const end = frame.project([
      f.point[0] + 1.18 * l * a.direction[0],
      f.point[1] + 1.18 * l * a.direction[1],
      f.point[2] + 1.18 * l * a.direction[2],
    ]);
    if (!end.visible) continue;
    const w = frame.measure(a.label, font);
    haloText(pen, a.label, end.x - w / 2, end.y + th.fontSize / 2, a.color, th.background, font);
  }
}
