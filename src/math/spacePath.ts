/**
 * A movement path: cubic segments joined end to start in space, as one curve with a global
 * parameter u in [0, n] for n segments (segment k, 0-based, traces u in [k, k + 1] with its own
 * t = u - k; u = n is the end of the last segment, a joint u = k the start of segment k). With
 * one arc-length table per segment, the path answers "where after s world units?" as well as
 * "where at u?", so a glyph can ride it at constant dt (u uniform in time, the speed |Q'| going
 * up and down) or at constant speed (s uniform in time).
 *
 * Lengths are to ARC_LENGTH_TOLERANCE of each segment's length (arcLength.ts); frames and their
 * undefined points as in frenet.ts (at a joint that is only C1, the curvature and the normal
 * jump: the frame there is the next segment's).
 */

import type { BasisId } from './basisMatrix.js';
import type { GeometryVector3 } from './geometryVector.js';
import type { Jet3, ParametricCurve3 } from './parametricCurve.js';
import { segmentCurve3 } from './parametricCurve.js';
import type { ArcLengthTable } from './arcLength.js';
import { ARC_LENGTH_TABLE_INTERVALS, arcLengthTable, lengthAt, parameterAt } from './arcLength.js';
import type { FrenetFrame3 } from './frenet.js';
import { frenetFromJet3 } from './frenet.js';
import type { Vec3 } from './vector3.js';

/** One segment of a space path, in its own basis. */
export interface Segment3 {
  readonly basis: BasisId;
  readonly geometry: GeometryVector3;
}

export interface SpacePath {
  readonly segments: readonly Segment3[];
  /** Segment k as a curve over its own t in [0, 1]. */
  readonly curves: readonly ParametricCurve3[];
  readonly tables: readonly ArcLengthTable[];
  /** offsets[k] = arc length from the path's start to the start of segment k; offsets[n] = length. */
  readonly offsets: Float64Array;
  /** The whole path's arc length. */
  readonly length: number;
}

/** The path through the segments, in order (at least one). */
export function spacePath(
  segments: readonly Segment3[],
  intervals = ARC_LENGTH_TABLE_INTERVALS,
): SpacePath {
  if (segments.length === 0) throw new RangeError('a path needs at least one segment');
  const curves = segments.map((s) => segmentCurve3(s.basis, s.geometry));
  const tables = curves.map((c) => arcLengthTable(c, intervals));
  const offsets = new Float64Array(segments.length + 1);
  tables.forEach((table, k) => (offsets[k + 1] = offsets[k]! + table.length));
  return { segments, curves, tables, offsets, length: offsets[segments.length]! };
}

/** The segment and its own t for a global u (clamped to [0, n]; NaN reads as 0). */
export function pathLocal(path: SpacePath, u: number): { segment: number; t: number } {
  const n = path.segments.length;
  if (!(u > 0)) return { segment: 0, t: 0 };
  if (u >= n) return { segment: n - 1, t: 1 };
  const segment = Math.floor(u);
  return { segment, t: u - segment };
}

/** Q, Q', Q'', Q''' at global u, derivatives with respect to u (= each segment's own t). */
export function pathJet(path: SpacePath, u: number): Jet3 {
  const { segment, t } = pathLocal(path, u);
  return path.curves[segment]!.jet(t);
}

/** s(u): the arc length from the path's start to global u. */
export function pathLengthAt(path: SpacePath, u: number): number {
  const { segment, t } = pathLocal(path, u);
  if (segment === path.segments.length - 1 && t === 1) return path.length;
  return path.offsets[segment]! + lengthAt(path.tables[segment]!, t);
}

/** u(s): the global parameter at arc length s (clamped to [0, length]); monotone in s. */
export function pathParameterAt(path: SpacePath, s: number): number {
  const n = path.segments.length;
  if (!(s > 0)) return 0;
  if (s >= path.length) return n;
  let k = 0;
  while (k < n - 1 && path.offsets[k + 1]! <= s) k++;
  return k + parameterAt(path.tables[k]!, s - path.offsets[k]!);
}

/** Where the path is at one u: the point, how fast u moves it, and the Frenet frame there. */
export interface PathSample {
  /** Global parameter. */
  readonly u: number;
  /** Arc length from the start. */
  readonly s: number;
  readonly segment: number;
  /** The segment's own t. */
  readonly t: number;
  readonly point: Vec3;
  /** Q'(u). */
  readonly velocity: Vec3;
  readonly frame: FrenetFrame3;
}

function sample(path: SpacePath, u: number, s: number): PathSample {
  const { segment, t } = pathLocal(path, u);
  const curve = path.curves[segment]!;
  const jet = curve.jet(t);
  const frame = frenetFromJet3(jet, curve.scale);
  return { u, s, segment, t, point: jet.point, velocity: jet.velocity, frame };
}

/** The path at global u. */
export function pathSampleAt(path: SpacePath, u: number): PathSample {
  const n = path.segments.length;
  const clamped = u > 0 ? Math.min(u, n) : 0;
  return sample(path, clamped, pathLengthAt(path, clamped));
}

/** The path s world units from its start (position, tangent, frame at arc length s). */
export function pathSampleAtLength(path: SpacePath, s: number): PathSample {
  const clamped = s > 0 ? Math.min(s, path.length) : 0;
  return sample(path, pathParameterAt(path, clamped), clamped);
}

/** How a ride spends its time: u uniform (constant dt) or s uniform (constant speed). */
export type RideMode = 'constant-dt' | 'constant-speed';

export interface RideSample extends PathSample {
  /**
   * ds/dφ, world units per whole ride, at this moment (φ the fraction of the ride's time):
   * divide by the ride's duration for the speed in world units per second. Constant speed:
   * the path's length; constant dt: n·|Q'(u)|.
   */
  readonly rate: number;
}

/** The glyph after a fraction φ in [0, 1] of the ride's time (clamped), in either mode. */
export function rideAt(path: SpacePath, mode: RideMode, fraction: number): RideSample {
  const phi = fraction > 0 ? Math.min(fraction, 1) : 0;
  const n = path.segments.length;
  if (mode === 'constant-speed') {
    return { ...pathSampleAtLength(path, phi * path.length), rate: path.length };
  }
  const at = pathSampleAt(path, phi * n);
  return { ...at, rate: n * at.frame.speed };
}

/**
 * Control points of the default flight: four Bezier segments looping over the ground
 * (z from 1 to 4, so above the grid z = 0), joined C1 at every joint, the last to the first
 * too, so a ride loops without a jolt. Joint J_k with handle d_k: segment k is
 * [J_k, J_k + d_k, J_(k+1) - d_(k+1), J_(k+1)]; the handles differ in length (a long
 * straight run, a tight climbing turn), so constant dt and constant speed differ visibly.
 * Small integers: every joint condition holds exactly.
 */
const FLIGHT_JOINTS: readonly (readonly [Vec3, Vec3])[] = [
  [
    [-4, -2, 1],
    [4, -1, 0],
  ],
  [
    [4, -2, 2],
    [2, 2, 1],
  ],
  [
    [3, 4, 4],
    [-3, 1, 0],
  ],
  [
    [-3, 3, 2],
    [-1, -2, -1],
  ],
];

/** The default movement path (Bezier segments; see FLIGHT_JOINTS): fresh arrays each call. */
export function defaultFlightPath(): Segment3[] {
  const n = FLIGHT_JOINTS.length;
  return FLIGHT_JOINTS.map(([j, d], k) => {
    const [nextJ, nextD] = FLIGHT_JOINTS[(k + 1) % n]!;
    const at = (p: Vec3, q: Vec3, sign: number): Vec3 => [
      p[0] + sign * q[0],
      p[1] + sign * q[1],
      p[2] + sign * q[2],
    ];
    const geometry: GeometryVector3 = [[...j], at(j, d, 1), at(nextJ, nextD, -1), [...nextJ]];
    return { basis: 'bezier', geometry };
  });
}
