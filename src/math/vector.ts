/** 2D points and vectors (P1..P4, R1, R4) as labelled tuples; every function returns a new tuple. */

/** A point or vector [x, y] in world units, y pointing up. */
export type Vec2 = readonly [x: number, y: number];

/** The vector [x, y]. */
export function vec2(x: number, y: number): Vec2 {
  return [x, y];
}

/** a + b. */
export function add(a: Vec2, b: Vec2): Vec2 {
  return [a[0] + b[0], a[1] + b[1]];
}

/** a - b (e.g. P2 - P1, the direction of the Bezier tangent R1). */
export function sub(a: Vec2, b: Vec2): Vec2 {
  return [a[0] - b[0], a[1] - b[1]];
}

/** s·v. */
export function scale(v: Vec2, s: number): Vec2 {
  return [v[0] * s, v[1] * s];
}

/** (1 - t)·a + t·b: one step of de Casteljau's construction; exact at both ends. */
export function lerp(a: Vec2, b: Vec2, t: number): Vec2 {
  const s = 1 - t;
  return [s * a[0] + t * b[0], s * a[1] + t * b[1]];
}

/** a · b. */
export function dot(a: Vec2, b: Vec2): number {
  return a[0] * b[0] + a[1] * b[1];
}

/** z component of a × b: positive when b turns counter-clockwise from a. */
export function cross(a: Vec2, b: Vec2): number {
  return a[0] * b[1] - a[1] * b[0];
}

/** |v|. */
export function length(v: Vec2): number {
  return Math.hypot(v[0], v[1]);
}

/** |a - b|. */
export function distance(a: Vec2, b: Vec2): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1]);
}
