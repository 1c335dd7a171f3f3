/**
 * The two rides of the movement-paths scene, as pure functions of the path and the ride's time
 * φ in [0, 1] (one loop takes RIDE_SECONDS):
 * - constant dt: the global parameter u = φ·n steps evenly, so the dart goes fast where the
 *   control points are far apart and slowly where they bunch;
 * - constant speed: the arc length s = φ·L steps evenly (the arc-length parametrisation, u(s)
 *   from the path's tables).
 * The speed each dart shows is measured from where it actually is: the arc length of its u at
 * times φ ± h, divided by the time between them — for constant speed that checks the
 * reparametrisation, it is not assumed.
 */
import type { RideMode, RideSample, SpacePath, Vec3 } from '../../../math';
import { pathLengthAt, pathLocal, pathParameterAt, rideAt, uprightFrame } from '../../../math';
import type { GlyphPose } from '../../../render/space';

/** Seconds for one loop, in both rides. */
export const RIDE_SECONDS = 12;

export const RIDE_MODES: readonly RideMode[] = ['constant-dt', 'constant-speed'];

export const RIDE_NAMES: Readonly<Record<RideMode, string>> = {
  'constant-dt': 'constant dt',
  'constant-speed': 'constant speed',
};

/** The global parameter u where a ride is at time φ. */
export function rideParameter(path: SpacePath, mode: RideMode, phi: number): number {
  const p = Math.min(1, Math.max(0, phi));
  const n = path.segments.length;
  return mode === 'constant-dt' ? p * n : pathParameterAt(path, p * path.length);
}

/** How far along the path (arc length) a ride is at time φ. */
export function rideDistance(path: SpacePath, mode: RideMode, phi: number): number {
  return pathLengthAt(path, rideParameter(path, mode, phi));
}

/** The time step of the measured speed (a fraction of the loop: about a millisecond). */
const H = 1e-4;

/** The dart's speed in world units per second at time φ: its distance's rate of change. */
export function measuredSpeed(path: SpacePath, mode: RideMode, phi: number): number {
  const a = Math.max(0, phi - H);
  const b = Math.min(1, phi + H);
  const ds = rideDistance(path, mode, b) - rideDistance(path, mode, a);
  return ds / ((b - a) * RIDE_SECONDS);
}

/** One dart: where it is, how it is turned, and its measured speed. */
export interface Glyph {
  readonly mode: RideMode;
  readonly sample: RideSample;
  /** Undefined where the path stops (no direction to point in). */
  readonly pose: GlyphPose | undefined;
  readonly speed: number;
}

export function glyphAt(path: SpacePath, mode: RideMode, phi: number): Glyph {
  const sample = rideAt(path, mode, phi);
  const t = sample.frame.tangent;
  // Upright, not Frenet: the normal is undefined on straight parts and flips at an inflection.
  const pose = uprightFrame(t.defined ? t.value : sample.velocity);
  return { mode, sample, pose, speed: measuredSpeed(path, mode, phi) };
}

/** The constant-dt dart's speed n·|Q'(u)|/T at `count` evenly spaced times over the loop. */
export function speedProfile(path: SpacePath, count = 241): Float64Array {
  const n = path.segments.length;
  const out = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    // The segment's own |Q'|, not a whole jet: a drag draws a new profile every frame.
    const { segment, t } = pathLocal(path, (n * i) / (count - 1));
    out[i] = (n * path.curves[segment]!.speed(t)) / RIDE_SECONDS;
  }
  return out;
}

/**
 * Where a ride is at `count` equal steps of time over the loop (the beads), for the picture: at
 * constant speed each bead's t is read from the segment's arc-length table, linearly between
 * its samples (32 a segment) instead of by bisection to the last bit — 100 times cheaper, a drag
 * redraws them every frame, and within a thousandth of the loop's length (tests/ui/paths.test.ts).
 */
export function equalSteps(path: SpacePath, mode: RideMode, count: number): Vec3[] {
  const n = path.segments.length;
  return Array.from({ length: count }, (_, i) => {
    const phi = i / count;
    let k: number;
    let t: number;
    if (mode === 'constant-dt') {
      k = Math.min(n - 1, Math.floor(phi * n));
      t = phi * n - k;
    } else {
      const s = phi * path.length;
      k = 0;
      while (k < n - 1 && path.offsets[k + 1]! <= s) k++;
      t = tableParameter(path.tables[k]!, s - path.offsets[k]!);
    }
    return path.curves[k]!.jet(t).point;
  });
}

/** t at arc length s, linearly between the table's samples. */
function tableParameter(table: SpacePath['tables'][number], s: number): number {
  const { lengths, parameters } = table;
  let j = 0;
  while (j < lengths.length - 2 && lengths[j + 1]! <= s) j++;
  const span = lengths[j + 1]! - lengths[j]!;
  const f = span > 0 ? Math.min(1, Math.max(0, (s - lengths[j]!) / span)) : 0;
  return parameters[j]! + f * (parameters[j + 1]! - parameters[j]!);
}
