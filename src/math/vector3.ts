/**
 * 3D points and vectors as labelled tuples; every function returns a new tuple.
 *
 * Convention: the lecture's x, y, z, right-handed (x × y = z). The 3D view stands z up, with
 * the ground grid on z = 0 (render/camera3d.ts); the math itself prefers no direction.
 * The names carry a 3 so they sit beside the plane's add, sub, dot … (vector.ts) in one index.
 */

/** A point or vector [x, y, z] in world units. */
export type Vec3 = readonly [x: number, y: number, z: number];

/** The vector [x, y, z]. */
export function vec3(x: number, y: number, z: number): Vec3 {
  return [x, y, z];
}

/** a + b. */
export function add3(a: Vec3, b: Vec3): Vec3 {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

/** a - b. */
export function sub3(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

/** s·v. */
export function scale3(v: Vec3, s: number): Vec3 {
  return [v[0] * s, v[1] * s, v[2] * s];
}

/** (1 - t)·a + t·b: one step of de Casteljau's construction; exact at both ends. */
export function lerp3(a: Vec3, b: Vec3, t: number): Vec3 {
  const s = 1 - t;
  return [s * a[0] + t * b[0], s * a[1] + t * b[1], s * a[2] + t * b[2]];
}

/** a · b. */
export function dot3(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/** a × b (right-handed: [1,0,0] × [0,1,0] = [0,0,1]). */
export function cross3(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** |v| (no overflow for large coordinates). */
export function length3(v: Vec3): number {
  return Math.hypot(v[0], v[1], v[2]);
}

/** |a - b|. */
export function distance3(a: Vec3, b: Vec3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** v / |v|, or undefined for the zero vector (a direction it does not have). */
export function unit3(v: Vec3): Vec3 | undefined {
  // Divided by its largest coordinate first, so tiny (subnormal) and huge vectors keep
  // their direction: |v| itself would be rounded to a few bits, or overflow.
  const m = Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));
  if (!(m > 0) || !Number.isFinite(m)) return undefined;
  const w: Vec3 = [v[0] / m, v[1] / m, v[2] / m];
  const n = length3(w);
  return [w[0] / n, w[1] / n, w[2] / n];
}
