/**
 * The state of the constraints scene: the four slots, the geometry vector G in their
 * order, the curve they last determined (so switching constraints keeps the shape, and
 * a singular detour doesn't lose it), and the Gauss-Jordan step being shown.
 */
import type { GeometryVector, InversionResult, Matrix, RationalMatrix, Vec2 } from '../../../math';
import {
  evaluate,
  geometryFromMatrix,
  geometryMatrix,
  multiply,
  sampleCurve,
  toNumbers,
} from '../../../math';
import type { Slots } from './constraintSet';
import { HERMITE_SLOTS, invertSlots, slotDerivative, slotT, slotsMatrix } from './constraintSet';

export interface ConstraintsState {
  readonly slots: Slots;
  readonly geometry: GeometryVector;
  /** C = M·G of the last set that determined a cubic. */
  readonly curve: Matrix;
  /** The Gauss-Jordan step shown: 0 is [A | I] before any operation. */
  readonly step: number;
}

/**
 * The opening curve, as the Hermite set describes it: P1 = (2, 4), P4 = (7, 1) and both
 * tangents (6, 0) — a step down that leaves and arrives level. P1 sits away from the origin
 * on purpose: the slide's row [0 0 1 1] adds Q(0) to the tangent, which is invisible at 0.
 */
export const DEFAULT_GEOMETRY: GeometryVector = [
  [2, 4],
  [7, 1],
  [6, 0],
  [6, 0],
];

/** Binary noise off (4.185185185185185 stays, 2.9999999999999996 becomes 3). */
const clean = (x: number): number => Number(x.toPrecision(12)) || 0;

function cleanGeometry(m: Matrix): GeometryVector {
  const g = geometryFromMatrix(m);
  return g.map(([x, y]) => [clean(x), clean(y)] as Vec2) as unknown as GeometryVector;
}

export function defaultState(): ConstraintsState {
  const r = invertSlots(HERMITE_SLOTS);
  const m = r.kind === 'inverse' ? toNumbers(r.inverse) : [];
  return {
    slots: HERMITE_SLOTS,
    geometry: DEFAULT_GEOMETRY,
    curve: multiply(m, geometryMatrix(DEFAULT_GEOMETRY)),
    step: 0,
  };
}

/** New slots; G becomes A_new·C, the geometry that describes the same curve (G = A·M·G). */
export function withSlots(s: ConstraintsState, slots: Slots): ConstraintsState {
  const r = invertSlots(slots);
  const geometry =
    r.kind === 'inverse'
      ? cleanGeometry(multiply(toNumbers(slotsMatrix(slots)), s.curve))
      : s.geometry;
  return { ...s, slots, geometry, step: 0 };
}

/** New geometry; the curve follows when the slots determine one. */
export function withGeometry(s: ConstraintsState, geometry: GeometryVector): ConstraintsState {
  const d = derive({ ...s, geometry });
  return { ...s, geometry, curve: d.c ?? s.curve };
}

export const CURVE_SAMPLES = 201;

export interface Derived {
  readonly a: RationalMatrix;
  readonly result: InversionResult;
  /** M as floats, for drawing; undefined when A is singular. */
  readonly m?: Matrix;
  /** C = M·G. */
  readonly c?: Matrix;
  readonly samples?: Float64Array;
}

// Derived values change with the slots or G only (never with the step): cache by identity.
const cache = new WeakMap<GeometryVector, { slots: Slots; value: Derived }>();

export function derive(s: ConstraintsState): Derived {
  const hit = cache.get(s.geometry);
  if (hit && hit.slots === s.slots) return hit.value;
  const a = slotsMatrix(s.slots);
  const result = invertSlots(s.slots);
  let value: Derived = { a, result };
  if (result.kind === 'inverse') {
    const m = toNumbers(result.inverse);
    const c = multiply(m, geometryMatrix(s.geometry));
    value = { a, result, m, c, samples: sampleCurve(c, new Float64Array(CURVE_SAMPLES * 2)) };
  }
  cache.set(s.geometry, { slots: s.slots, value });
  return value;
}

/** Derivative rows are drawn at a fraction of their length, as the lab draws tangents. */
export const ARROW_SCALE: Readonly<Record<1 | 2, number>> = { 1: 1 / 3, 2: 1 / 6 };

export interface FigureHandle {
  readonly row: number;
  readonly kind: 'point' | 'vector';
  /** Where the handle sits: the point itself, or the tip of the scaled vector. */
  readonly position: Vec2;
  /** For a vector: Q(t) of its constraint, where the arrow starts. */
  readonly anchor?: Vec2;
  readonly scale?: number;
}

/** The four geometry rows as handles: value rows are points, derivative rows arrows from Q(t). */
export function figureHandles(s: ConstraintsState): FigureHandle[] {
  const d = derive(s);
  const c = d.c;
  if (!c) return [];
  return s.slots.map((slot, row) => {
    const g = s.geometry[row as 0];
    const k = slotDerivative(slot);
    if (k === 0) return { row, kind: 'point', position: g };
    const anchor = evaluate(c, slotT(slot).toNumber()) as unknown as Vec2;
    const scale = ARROW_SCALE[k];
    return {
      row,
      kind: 'vector',
      position: [anchor[0] + g[0] * scale, anchor[1] + g[1] * scale],
      anchor,
      scale,
    };
  });
}

/**
 * G after handle `row` moves to `to`. A vector's arrow starts at Q(t), which itself
 * depends on G_row with the weight w = B_row(t): tip = (Q(t) − w·G_row) + (w + scale)·G_row,
 * so solve for G_row and the tip lands under the pointer. When w + scale is near 0 that
 * would fling the vector, so it falls back to the anchor the drag started from.
 */
export function moveFigureHandle(
  s: ConstraintsState,
  row: number,
  to: Vec2,
  startAnchor?: Vec2,
): GeometryVector {
  const d = derive(s);
  const slot = s.slots[row as 0];
  const next = s.geometry.slice() as Vec2[];
  const k = slotDerivative(slot);
  if (k === 0 || !d.m || !d.c) {
    next[row] = to;
    return next as unknown as GeometryVector;
  }
  const t = slotT(slot).toNumber();
  const scale = ARROW_SCALE[k];
  const powers = [t * t * t, t * t, t, 1];
  const w = powers.reduce((sum, p, i) => sum + p * (d.m?.[i]?.[row] ?? 0), 0);
  const g = s.geometry[row as 0];
  const q = evaluate(d.c, t);
  const rest: Vec2 = [(q[0] ?? 0) - w * g[0], (q[1] ?? 0) - w * g[1]];
  if (Math.abs(w + scale) > 0.05) {
    next[row] = [clean((to[0] - rest[0]) / (w + scale)), clean((to[1] - rest[1]) / (w + scale))];
  } else {
    const anchor = startAnchor ?? [q[0] ?? 0, q[1] ?? 0];
    next[row] = [clean((to[0] - anchor[0]) / scale), clean((to[1] - anchor[1]) / scale)];
  }
  return next as unknown as GeometryVector;
}
