/**
 * The movement-paths scene's state: a closed path of Bezier segments in space, kept C1 by its
 * very form, the ride's time, and what is shown; and its URL form.
 *
 * The path is a loop of n joints J_k, each with a handle d_k. Segment k is the Bezier segment
 * [J_k, J_k + d_k, J_(k+1) − d_(k+1), J_(k+1)] (the last one back to J_0). Numbering the control
 * points along the loop as the lecture does — P1 … P4 for the first segment, P4 … P7 for the
 * next — every joint P4 has its two handles mirrored through it: P5 − P4 = P4 − P3, i.e.
 * P5 = 2·P4 − P3, so Q'(1) of one segment, 3(P4 − P3), equals Q'(0) of the next, 3(P5 − P4): C1.
 * Dragging a joint carries its two handles along; dragging a handle turns and stretches its
 * mirror with it. No move can break C1, so no check is needed afterwards.
 *
 * URL: `path=x,y,z,dx,dy,dz;…` (each joint and its handle d = P_out − J, 2 to 8 joints),
 * `at=` the ride's time from 0 to 1, `frame=1` the Frenet frame, `steps=0` no equal-step beads,
 * `views=1` the top, front and side views. Parsing never throws.
 */
import type { ArcLengthTable, ParametricCurve3, Segment3, SpacePath, Vec3 } from '../../../math';
import { add3, arcLengthTable, segmentCurve3, sub3 } from '../../../math';
import { defaultFlightPath } from '../../../math/spacePath';
import { MAX_MAGNITUDE } from '../../kit/numberInput';
import type { StoreHistoryOptions } from '../../kit/undo';
import type { Parsed } from '../../kit/urlState';
import { quote, readFlag, readUrlNumber, urlText } from '../../kit/urlState';

export interface PathJoint {
  readonly point: Vec3;
  /** d = P_out − J: a third of the path's velocity at the joint (Q'(0) = 3d). */
  readonly handle: Vec3;
}

export interface PathsState {
  readonly joints: readonly PathJoint[];
  /** The ride's time, a fraction of one loop in [0, 1]. */
  readonly at: number;
  readonly playing: boolean;
  readonly showFrame: boolean;
  readonly showSteps: boolean;
  readonly threeViews: boolean;
}

export const MIN_JOINTS = 2;
export const MAX_JOINTS = 8;

/** The default flight (math/spacePath.ts) as joints and handles. */
export function defaultJoints(): PathJoint[] {
  return defaultFlightPath().map((s) => ({
    point: s.geometry[0],
    handle: sub3(s.geometry[1], s.geometry[0]),
  }));
}

const DEFAULT_JOINTS = defaultJoints();

export function defaultPathsState(): PathsState {
  return {
    joints: DEFAULT_JOINTS,
    at: 0.15,
    playing: false,
    showFrame: false,
    showSteps: true,
    threeViews: false,
  };
}

/** The Bezier segments of the loop (segment k from joint k to joint k + 1). */
export function segmentsOf(joints: readonly PathJoint[]): Segment3[] {
  const n = joints.length;
  return joints.map((j, k) => {
    const next = joints[(k + 1) % n]!;
    return {
      basis: 'bezier' as const,
      geometry: [j.point, add3(j.point, j.handle), sub3(next.point, next.handle), next.point],
    };
  });
}

/**
 * One segment's curve and arc-length table, kept by its control points: a drag moves one joint
 * or one handle, which changes the two segments beside it, so the others' tables (the costly
 * part of a path: each integrated to ARC_LENGTH_TOLERANCE) are reused.
 */
const segmentParts = new Map<string, { curve: ParametricCurve3; table: ArcLengthTable }>();
const SEGMENT_CACHE = 64;

function partsOf(segment: Segment3): { curve: ParametricCurve3; table: ArcLengthTable } {
  const key = segment.geometry.map((p) => p.join(',')).join(';');
  let parts = segmentParts.get(key);
  if (!parts) {
    const curve = segmentCurve3(segment.basis, segment.geometry);
    parts = { curve, table: arcLengthTable(curve) };
    // The newest are kept; a long drag's old segments go.
    if (segmentParts.size >= SEGMENT_CACHE) segmentParts.delete(segmentParts.keys().next().value!);
    segmentParts.set(key, parts);
  }
  return parts;
}

// The path depends on the joints only: built once per joints array.
const paths = new WeakMap<readonly PathJoint[], SpacePath>();

/**
 * The path of the joints: what math/spacePath.ts spacePath builds (its curves, tables, offsets
 * and length), from the segments' kept parts.
 */
export function pathOf(joints: readonly PathJoint[]): SpacePath {
  let path = paths.get(joints);
  if (path) return path;
  const segments = segmentsOf(joints);
  const parts = segments.map(partsOf);
  const offsets = new Float64Array(segments.length + 1);
  parts.forEach((p, k) => (offsets[k + 1] = offsets[k]! + p.table.length));
  path = {
    segments,
    curves: parts.map((p) => p.curve),
    tables: parts.map((p) => p.table),
    offsets,
    length: offsets[segments.length]!,
  };
  paths.set(joints, path);
  return path;
}

/** What handle i is: a joint, or the handle after (out) or before (in) a joint. */
export interface PathHandleRole {
  readonly joint: number;
  readonly role: 'joint' | 'out' | 'in';
}

/**
 * The handles in the loop's order P1, P2, P3, P4, …, P(3n): i = 3k is joint k, i = 3k + 1 its
 * out handle J_k + d_k, i = 3k + 2 the in handle J_(k+1) − d_(k+1) of the next joint.
 */
export function handleRole(i: number, n: number): PathHandleRole {
  const k = Math.floor(i / 3);
  const r = i % 3;
  if (r === 0) return { joint: k, role: 'joint' };
  if (r === 1) return { joint: k, role: 'out' };
  return { joint: (k + 1) % n, role: 'in' };
}

/** Where handle i is. */
export function handlePosition(joints: readonly PathJoint[], i: number): Vec3 {
  const { joint, role } = handleRole(i, joints.length);
  const j = joints[joint]!;
  if (role === 'joint') return j.point;
  return role === 'out' ? add3(j.point, j.handle) : sub3(j.point, j.handle);
}

/** The lecture's name of handle i: P1, P2, …. */
export const handleLabel = (i: number): string => `P${i + 1}`;

/** The joints after handle i is moved to `to`: C1 kept by the mirror rule (see the top). */
export function moveHandle(joints: readonly PathJoint[], i: number, to: Vec3): PathJoint[] {
  const { joint, role } = handleRole(i, joints.length);
  return joints.map((j, k) => {
    if (k !== joint) return j;
    if (role === 'joint') return { ...j, point: to };
    return { ...j, handle: role === 'out' ? sub3(to, j.point) : sub3(j.point, to) };
  });
}

/** What undo tracks: the path (the ride's time, play and the toggles are how one looks at it). */
export const PATHS_HISTORY: StoreHistoryOptions<PathsState, readonly PathJoint[]> = {
  pick: (s) => s.joints,
  put: (s, joints) => ({ ...s, joints }),
  describe: () => 'change the path',
};

export function pathsParams(s: PathsState): Record<string, string> {
  return {
    path: s.joints.map((j) => [...j.point, ...j.handle].map(urlText).join(',')).join(';'),
    at: urlText(s.at),
    frame: s.showFrame ? '1' : '0',
    steps: s.showSteps ? '1' : '0',
    views: s.threeViews ? '1' : '0',
  };
}

function parseJoints(raw: string): { ok: true; value: PathJoint[] } | { ok: false; why: string } {
  if (raw.length > MAX_JOINTS * 160) return { ok: false, why: 'it is far too long.' };
  const rows = raw.split(';');
  if (rows.length < MIN_JOINTS || rows.length > MAX_JOINTS)
    return {
      ok: false,
      why: `the path needs ${MIN_JOINTS} to ${MAX_JOINTS} joints separated by “;”, and this has ${rows.length}.`,
    };
  const joints: PathJoint[] = [];
  for (const [i, row] of rows.entries()) {
    const nums = row.split(',').map(readUrlNumber);
    if (nums.length !== 6 || !nums.every(Number.isFinite))
      return { ok: false, why: `joint ${i + 1} is not six numbers x,y,z,dx,dy,dz.` };
    const v = nums.map((x) => x || 0);
    if (v.some((x) => Math.abs(x) > MAX_MAGNITUDE))
      return {
        ok: false,
        why: `joint ${i + 1} lies beyond ±${MAX_MAGNITUDE.toLocaleString('en')}.`,
      };
    // The handle's tip must stay within the map too (P_out = J + d, P_in = J − d).
    if ([0, 1, 2].some((c) => Math.abs(v[c]!) + Math.abs(v[c + 3]!) > MAX_MAGNITUDE))
      return {
        ok: false,
        why: `a handle of joint ${i + 1} reaches beyond ±${MAX_MAGNITUDE.toLocaleString('en')}.`,
      };
    joints.push({ point: [v[0]!, v[1]!, v[2]!], handle: [v[3]!, v[4]!, v[5]!] });
  }
  // A ride needs somewhere to go.
  if (!(pathOf(joints).length > 0)) return { ok: false, why: 'the path has no length to ride.' };
  return { ok: true, value: joints };
}

/** The state a URL asks for, with defaults for whatever it lacks or garbles. */
export function parsePathsParams(params: URLSearchParams): Parsed<PathsState> {
  const messages: string[] = [];
  const base = defaultPathsState();
  let joints = base.joints;
  const pathRaw = params.get('path');
  if (pathRaw !== null) {
    const parsed = parseJoints(pathRaw);
    if (parsed.ok) joints = parsed.value;
    else messages.push(`The path path=${quote(pathRaw)} was ignored: ${parsed.why}`);
  }
  let at = base.at;
  const atRaw = params.get('at');
  if (atRaw !== null) {
    const v = readUrlNumber(atRaw);
    if (Number.isFinite(v) && v >= 0 && v <= 1) at = v || 0;
    else
      messages.push(`at=${quote(atRaw)} was ignored: it is the ride’s time, a number from 0 to 1.`);
  }
  const showFrame = readFlag(params, 'frame', 'show the Frenet frame', messages) ?? base.showFrame;
  const showSteps = readFlag(params, 'steps', 'show the equal steps', messages) ?? base.showSteps;
  const threeViews =
    readFlag(params, 'views', 'show the top, front and side views', messages) ?? base.threeViews;
  return {
    value: { joints, at, playing: false, showFrame, showSteps, threeViews },
    messages,
  };
}
