/**
 * The state of one curve figure (the lab, and the hermite and bezier scenes):
 * a basis, its geometry vector G in that basis's row order, and the parameter t.
 * Everything else a view shows (C = M·G, samples, handles) is derived from it.
 */
import type { BasisId, GeometryVector, Matrix, Vec2 } from '../../math';
import {
  add,
  basis,
  coefficients,
  convertGeometry,
  geometryMatrix,
  sampleCurve,
  scale,
  sub,
} from '../../math';
import type { StoreHistoryOptions } from '../kit/undo';

export interface CurveFigureState {
  readonly basis: BasisId;
  readonly geometry: GeometryVector;
  readonly t: number;
  readonly playing: boolean;
  readonly showVelocity: boolean;
  readonly showHull: boolean;
}

/** The lab's opening curve, given in Bezier terms: an S-bend with integer points. */
export const DEFAULT_BEZIER: GeometryVector = [
  [0, 0],
  [1, 3],
  [5, 4],
  [6, 1],
];

export const DEFAULT_T = 0.3;

/** The default geometry for a basis: the same curve, converted. */
export function defaultGeometry(id: BasisId): GeometryVector {
  return id === 'bezier' ? DEFAULT_BEZIER : convertGeometry('bezier', id, DEFAULT_BEZIER);
}

export function defaultCurveState(id: BasisId = 'bezier'): CurveFigureState {
  return {
    basis: id,
    geometry: defaultGeometry(id),
    t: DEFAULT_T,
    playing: false,
    showVelocity: true,
    showHull: false,
  };
}

/** Switches basis keeping the shape: G_to = M_to^-1 · M_from · G_from. */
export function withBasis(state: CurveFigureState, id: BasisId): CurveFigureState {
  if (id === state.basis) return state;
  return { ...state, basis: id, geometry: convertGeometry(state.basis, id, state.geometry) };
}

/**
 * What undo tracks of a curve: its basis and G (t, play and the toggles are how one looks), in
 * any state that holds a curve (the Bezier scene's adds its own display options).
 */
export function curveHistory<S extends CurveFigureState>(): StoreHistoryOptions<
  S,
  Pick<CurveFigureState, 'basis' | 'geometry'>
> {
  return {
    pick: (s) => ({ basis: s.basis, geometry: s.geometry }),
    put: (s, v) => ({ ...s, basis: v.basis, geometry: v.geometry }),
    describe: (a, b) => (a.basis !== b.basis ? `switch to ${basis(b.basis).name}` : 'change'),
  };
}

export const CURVE_HISTORY = curveHistory<CurveFigureState>();

/** Replaces one row of G. */
export function withRow(state: CurveFigureState, row: number, value: Vec2): CurveFigureState {
  const g = state.geometry.slice() as Vec2[];
  g[row] = value;
  return { ...state, geometry: g as unknown as GeometryVector };
}

export const CURVE_SAMPLES = 201;

export interface CurveDerived {
  readonly c: Matrix;
  /** x0,y0,x1,y1,… at t = i/(n-1). */
  readonly samples: Float64Array;
}

// C and the samples change only with the basis or the geometry, not with t:
// cache them by identity (G is immutable) so a t-only update does no curve work.
const derivedCache = new WeakMap<GeometryVector, Map<BasisId, CurveDerived>>();

export function derive(state: CurveFigureState): CurveDerived {
  let byBasis = derivedCache.get(state.geometry);
  const hit = byBasis?.get(state.basis);
  if (hit) return hit;
  const c = coefficients(basis(state.basis).matrix, geometryMatrix(state.geometry));
  const samples = sampleCurve(c, new Float64Array(CURVE_SAMPLES * 2));
  const value = { c, samples };
  if (!byBasis) derivedCache.set(state.geometry, (byBasis = new Map()));
  byBasis.set(state.basis, value);
  return value;
}

/** A draggable handle: where it is drawn, and for a tangent the endpoint it belongs to. */
export interface HandleAt<V> {
  readonly row: number;
  readonly label: string;
  readonly role: 'point' | 'tangent';
  /** Where the handle sits (world). */
  readonly position: V;
  /** For a tangent: the endpoint it belongs to. */
  readonly anchor?: V;
}

/** A handle in the plane. */
export type Handle = HandleAt<Vec2>;

/** The vector operations the handles need: the plane's (vector.ts) or space's (vector3.ts). */
export interface HandleVectors<V> {
  add(a: V, b: V): V;
  sub(a: V, b: V): V;
  scale(v: V, s: number): V;
}

const PLANE: HandleVectors<Vec2> = { add, sub, scale };

/**
 * Tangent handles sit at a third of the tangent, where Bezier puts its control
 * points: P1 + R1/3 is P2 and P4 − R4/3 is P3 (R1 = 3(P2 − P1), R4 = 3(P4 − P3)).
 * In the plane or in space alike: `v` does the vector sums.
 */
export function handlesIn<V>(
  v: HandleVectors<V>,
  id: BasisId,
  g: readonly [V, V, V, V],
): HandleAt<V>[] {
  const b = basis(id);
  if (id === 'hermite') {
    const [p1, p4, r1, r4] = g;
    return [
      { row: 0, label: b.labels[0], role: 'point', position: p1 },
      { row: 1, label: b.labels[1], role: 'point', position: p4 },
      {
        row: 2,
        label: b.labels[2],
        role: 'tangent',
        position: v.add(p1, v.scale(r1, 1 / 3)),
        anchor: p1,
      },
      {
        row: 3,
        label: b.labels[3],
        role: 'tangent',
        position: v.sub(p4, v.scale(r4, 1 / 3)),
        anchor: p4,
      },
    ];
  }
  return g.map((p, row) => ({
    row,
    label: b.labels[row] ?? `P${row + 1}`,
    role: 'point' as const,
    position: p,
  }));
}

/** The geometry after handle `row` is dragged to world point `to`, in the plane or in space. */
export function moveHandleIn<V>(
  v: HandleVectors<V>,
  id: BasisId,
  g: readonly [V, V, V, V],
  row: number,
  to: V,
): readonly [V, V, V, V] {
  const next = g.slice();
  if (id === 'hermite' && row === 2) next[2] = v.scale(v.sub(to, g[0]), 3);
  else if (id === 'hermite' && row === 3) next[3] = v.scale(v.sub(g[1], to), 3);
  else next[row] = to;
  return next as unknown as readonly [V, V, V, V];
}

/** The handles of G in the plane. */
export const handlesOf = (id: BasisId, g: GeometryVector): Handle[] => handlesIn(PLANE, id, g);

/** The plane's geometry after handle `row` is dragged to world point `to`. */
export const moveHandle = (id: BasisId, g: GeometryVector, row: number, to: Vec2): GeometryVector =>
  moveHandleIn(PLANE, id, g, row, to);

/** The number a live message reads for a handle: the point, or the tangent vector itself. */
export function handleValue(g: GeometryVector, row: number): Vec2 {
  return g[row as 0 | 1 | 2 | 3] ?? [0, 0];
}
