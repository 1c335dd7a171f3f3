/**
 * The state of the continuity scene: n ≥ 2 cubic segments in one basis, joined end to start,
 * the continuity level held at every joint, the parameter t ∈ [0, n] of the whole path
 * (segment k runs over k ≤ t ≤ k + 1) and the joint the report looks at. The level is an
 * invariant of the state: every function here returns a chain where it holds.
 */
import type { ContinuityLevel, GeometryVector, Segment, Vec2 } from '../../../math';
import {
  CONTINUITY_LEVELS,
  add,
  convertGeometry,
  enforceContinuity,
  impliedLevels,
  scale,
  sub,
} from '../../../math';
import { enforceAlongChain } from '../../../math/segmentChain';
import { handlesOf, moveHandle } from '../../parts/curveState';
import { MAX_MAGNITUDE } from '../../kit/numberInput';

/** What the student can hold at the joints: nothing, or one of the math core's levels. */
export type LevelChoice = 'none' | ContinuityLevel;
export const LEVEL_CHOICES: readonly LevelChoice[] = ['none', ...CONTINUITY_LEVELS];

/** The lecture's two bases for a joined path. */
export type ChainBasis = 'bezier' | 'hermite';
export const CHAIN_BASES: readonly ChainBasis[] = ['bezier', 'hermite'];

export interface ChainState {
  readonly basis: ChainBasis;
  readonly level: LevelChoice;
  /** G of each segment, in the basis's row order. */
  readonly segments: readonly GeometryVector[];
  /** 0 ≤ t ≤ n: segment k is traced as t runs from k to k + 1. */
  readonly t: number;
  readonly playing: boolean;
  /** The joint the badges and the table report on: 0 is where segment 1 meets segment 2. */
  readonly joint: number;
}

export const MIN_SEGMENTS = 2;
/** "Add segment" stops here; a URL (or the bench) may ask for more. */
export const MAX_ADDED_SEGMENTS = 8;
export const MAX_SEGMENTS = 1000;

/**
 * Two Bezier segments meeting at P4 = P5 with a corner: C0 holds, and the velocities
 * 3(P4 − P3) = (3, −6) and 3(P6 − P5) = (9, 4.5) are 90° apart and differ in length (1 : 1.5),
 * so G1 (P6 = (6.5, −1)) and C1 (P6 = (6, 0)) look different, and every view has a jump.
 */
export const DEFAULT_SEGMENTS: readonly GeometryVector[] = [
  [
    [0, 0],
    [1, 3],
    [4, 4],
    [5, 2],
  ],
  [
    [5, 2],
    [8, 3.5],
    [9, 0],
    [11, 1],
  ],
];

export const DEFAULT_LEVEL: LevelChoice = 'C0';
export const DEFAULT_T = 0.5;

export function defaultSegments(basis: ChainBasis): GeometryVector[] {
  return DEFAULT_SEGMENTS.map((g) =>
    basis === 'bezier' ? g : convertGeometry('bezier', basis, g),
  );
}

export function defaultChainState(basis: ChainBasis = 'bezier'): ChainState {
  return {
    basis,
    level: DEFAULT_LEVEL,
    segments: holdEverywhere(DEFAULT_LEVEL, basis, defaultSegments(basis)),
    t: DEFAULT_T,
    playing: false,
    joint: 0,
  };
}

export const segmentOf = (basis: ChainBasis, geometry: GeometryVector): Segment => ({
  basis,
  geometry,
});

/** The chain with `level` made to hold at every joint, segment 1 as the reference. */
export function holdEverywhere(
  level: LevelChoice,
  basis: ChainBasis,
  segments: readonly GeometryVector[],
): GeometryVector[] {
  if (level === 'none') return segments.slice();
  return enforceAlongChain(level, basis, segments, 0, 0, { heldBefore: false });
}

/**
 * Every coordinate finite and within ±MAX_MAGNITUDE. A C2 joint hands a change on to the next
 * segment about 2 + √3 ≈ 3.7 times larger (the dominant root of λ² + 4λ + 1 for Bezier rows),
 * so a long C2 chain can run off any map: such a change is refused rather than drawn.
 */
export function withinBounds(segments: readonly GeometryVector[]): boolean {
  for (const g of segments) {
    for (const row of g) {
      if (!(Math.abs(row[0]) <= MAX_MAGNITUDE && Math.abs(row[1]) <= MAX_MAGNITUDE)) return false;
    }
  }
  return true;
}

/** The state holding `level`, or undefined when holding it would throw points off the map. */
export function tryLevel(state: ChainState, level: LevelChoice): ChainState | undefined {
  if (level === state.level) return state;
  const segments = holdEverywhere(level, state.basis, state.segments);
  return withinBounds(segments) ? { ...state, level, segments } : undefined;
}

export function withLevel(state: ChainState, level: LevelChoice): ChainState {
  return tryLevel(state, level) ?? state;
}

/** The strongest of `level` and the levels it implies that the chain can hold, weakest last. */
export function levelFallbacks(level: LevelChoice): LevelChoice[] {
  if (level === 'none') return ['none'];
  const stronger: LevelChoice[] = [...impliedLevels(level)].reverse();
  return [...stronger, 'none'];
}

/** Same curves, other basis: G_to = M_to^-1 · M_from · G_from for every segment. */
export function withBasis(state: ChainState, basis: ChainBasis): ChainState {
  if (basis === state.basis) return state;
  const converted = state.segments.map((g) => convertGeometry(state.basis, basis, g));
  const segments = holdEverywhere(state.level, basis, converted);
  return withinBounds(segments) ? { ...state, basis, segments } : state;
}

/**
 * A C2 continuation of a Bezier segment that ends a C2 chain. Such a chain is a uniform cubic
 * B-spline, and the last segment's points give its last three de Boor points e1, e2, e3
 * (P2 = (2e1 + e2)/3, P3 = (e1 + 2e2)/3, P4 = (e1 + 4e2 + e3)/6); the next de Boor point is
 * taken on the line e2 → e3, so the new segment carries on instead of amplifying the last.
 */
function bsplineContinuation(last: GeometryVector): GeometryVector {
  const [, p2, p3, p4] = last;
  const e1 = sub(scale(p2, 2), p3);
  const e2 = sub(scale(p3, 2), p2);
  const e3 = sub(sub(scale(p4, 6), e1), scale(e2, 4));
  const e4 = sub(scale(e3, 2), e2);
  return [
    p4,
    scale(add(scale(e2, 2), e3), 1 / 3),
    scale(add(e2, scale(e3, 2)), 1 / 3),
    scale(add(add(e2, scale(e3, 4)), e4), 1 / 6),
  ];
}

/** A new last segment: the last one's shape again, starting where it ends (C2: carried on). */
export function withSegmentAdded(state: ChainState): ChainState {
  const n = state.segments.length;
  if (n >= MAX_ADDED_SEGMENTS) return state;
  const last = state.segments[n - 1]!;
  let next: GeometryVector;
  if (state.level === 'C2') {
    const bezier = bsplineContinuation(
      state.basis === 'bezier' ? last : convertGeometry(state.basis, 'bezier', last),
    );
    next = state.basis === 'bezier' ? bezier : convertGeometry('bezier', state.basis, bezier);
  } else {
    const shift = sub(last[END_ROW[state.basis] as 0], last[0]);
    next = last.map((row, r) =>
      state.basis === 'hermite' && r >= 2 ? row : add(row, shift),
    ) as unknown as GeometryVector;
  }
  const segments = holdEverywhere(state.level, state.basis, state.segments.concat([next]));
  return withinBounds(segments) ? { ...state, segments } : state;
}

export function withSegmentRemoved(state: ChainState): ChainState {
  const n = state.segments.length;
  if (n <= MIN_SEGMENTS) return state;
  return {
    ...state,
    segments: state.segments.slice(0, n - 1),
    t: Math.min(state.t, n - 1),
    joint: Math.min(state.joint, n - 3),
  };
}

/** The row holding the point where a segment ends: Bezier P4, Hermite P4 (row 1). */
export const END_ROW: Readonly<Record<ChainBasis, number>> = { bezier: 3, hermite: 1 };

/** Rows that travel with a joint when it is dragged: the joint point and its neighbour handle. */
const NEAR_END: Readonly<Record<ChainBasis, readonly number[]>> = {
  bezier: [2, 3], // P3, P4
  hermite: [1], // P4 (R4 is a vector: its handle follows P4 by itself)
};
const NEAR_START: Readonly<Record<ChainBasis, readonly number[]>> = {
  bezier: [0, 1], // P1, P2
  hermite: [0], // P1
};

/** Handles in the order they lie along the path (also the Tab order): Hermite P1, R1, R4, P4. */
const ROW_ORDER: Readonly<Record<ChainBasis, readonly number[]>> = {
  bezier: [0, 1, 2, 3],
  hermite: [0, 2, 3, 1],
};

/** Which half of its segment a row shapes most: the start (0) or the end (1). */
const ROW_SIDE: Readonly<Record<ChainBasis, readonly (0 | 1)[]>> = {
  bezier: [0, 0, 1, 1],
  hermite: [0, 1, 0, 1],
};

/** One draggable handle: a row of one segment, or (`joint` ≥ 0) the point two segments share. */
export interface HandleRef {
  readonly segment: number;
  readonly row: number;
  /** The joint this handle is, when the level joins the points (P4 = P5); otherwise -1. */
  readonly joint: number;
}

/**
 * The handles of the chain. When a level holds, P4 and P5 are one point and get one handle
 * (the joint's), so its label reads "P4=P5" instead of two labels drawn on top of each other.
 */
export function handleRefs(n: number, basis: ChainBasis, joined: boolean): HandleRef[] {
  const refs: HandleRef[] = [];
  for (let segment = 0; segment < n; segment++) {
    for (const row of ROW_ORDER[basis]) {
      if (joined && segment > 0 && row === 0) continue;
      const joint = joined && segment < n - 1 && row === END_ROW[basis] ? segment : -1;
      refs.push({ segment, row, joint });
    }
  }
  return refs;
}

/** The index of the first handle of `segment` in handleRefs' order. */
export function firstHandleOf(segment: number, joined: boolean): number {
  return joined && segment > 0 ? 4 + 3 * (segment - 1) : 4 * segment;
}

/**
 * The lecture's names, numbered along the whole path so every point has one name: segment k
 * (0-based) has Bezier points P(4k+1) … P(4k+4), Hermite P(4k+1), P(4k+4), R(4k+1), R(4k+4).
 */
export function rowLabel(basis: ChainBasis, segment: number, row: number): string {
  const base = 4 * segment;
  if (basis === 'bezier') return `P${base + row + 1}`;
  return `${row < 2 ? 'P' : 'R'}${base + (row % 2 === 0 ? 1 : 4)}`;
}

export function handleLabel(basis: ChainBasis, ref: HandleRef): string {
  if (ref.joint < 0) return rowLabel(basis, ref.segment, ref.row);
  return `${rowLabel(basis, ref.segment, END_ROW[basis])}=${rowLabel(basis, ref.segment + 1, 0)}`;
}

/** Where a handle sits: the point itself, or for a Hermite tangent P1 + R1/3 and P4 − R4/3. */
export function handlePosition(basis: ChainBasis, g: GeometryVector, row: number): Vec2 {
  if (basis === 'bezier') return g[row as 0];
  return handlesOf('hermite', g)[row]?.position ?? g[row as 0];
}

/** The joint a handle belongs to most: the one at its own end of its segment. */
export function jointNear(ref: HandleRef, basis: ChainBasis, n: number): number {
  if (ref.joint >= 0) return ref.joint;
  const side = ROW_SIDE[basis][ref.row] ?? 0;
  return Math.max(0, Math.min(n - 2, ref.segment + side - 1));
}

function translateRows(g: GeometryVector, rows: readonly number[], d: Vec2): GeometryVector {
  const next = g.slice() as Vec2[];
  for (const r of rows) next[r] = add(g[r as 0], d);
  return next as unknown as GeometryVector;
}

/**
 * The chain after handle `ref` is dragged to `to`. The segment you drag is the reference:
 * it takes the new point exactly and its neighbours adapt, the next ones forwards and the
 * previous ones backwards, each moving as few rows as the level allows. Dragging a joint
 * carries its neighbour handles along (as drawing programs do), so the joint keeps its shape.
 */
export function dragHandle(state: ChainState, ref: HandleRef, to: Vec2): ChainState {
  const { basis, level } = state;
  const n = state.segments.length;
  const segments = state.segments.slice();
  const first = ref.segment;
  let last = ref.segment;
  if (ref.joint >= 0 && level !== 'none') {
    const j = ref.joint;
    const a = segments[j]!;
    const d = sub(to, a[END_ROW[basis] as 0]);
    const moved = translateRows(a, NEAR_END[basis], d);
    segments[j] = moved;
    // The translation keeps C0, C1 and C2 as they were; G2 may need b's rows set again.
    const b = translateRows(segments[j + 1]!, NEAR_START[basis], d);
    segments[j + 1] = enforceContinuity(
      level,
      segmentOf(basis, moved),
      segmentOf(basis, b),
    ).geometry;
    last = j + 1;
  } else {
    segments[ref.segment] = moveHandle(basis, segments[ref.segment]!, ref.row, to);
  }
  const held =
    level === 'none'
      ? segments
      : enforceAlongChain(level, basis, segments, first, last, { heldBefore: true });
  // A move that would throw a later segment off the map is not taken (see withinBounds).
  if (!withinBounds(held)) return state;
  return { ...state, segments: held, joint: jointNear(ref, basis, n) };
}

/** The segment and its own parameter u ∈ [0, 1] at path parameter t (t = n is the end). */
export function locate(t: number, n: number): { segment: number; u: number } {
  const clamped = Math.min(n, Math.max(0, t));
  const segment = Math.min(n - 1, Math.floor(clamped));
  return { segment, u: clamped - segment };
}
