/**
 * The lab's state: one curve (CurveFigureState) and the dimension it is shown in. In 3D the
 * geometry vector G has a third column, z, held beside the plane's x and y (`z`), so every 2D
 * part keeps reading its G as it always did, and a curve taken into the plane and back keeps
 * its heights. Switching basis converts all three columns (each column on its own, as the
 * lecture's G_to = M_to⁻¹ M_from G_from does), so the shape stays put in space.
 */
import type { BasisId, GeometryVector, GeometryVector3, Vec2 } from '../../../math';
import { convertGeometry } from '../../../math';
import type { CurveFigureState } from '../../parts/curveState';
import { DEFAULT_BEZIER, defaultCurveState } from '../../parts/curveState';
import type { StoreHistoryOptions } from '../../kit/undo';
import { basis } from '../../../math';

/** The z column of G, one height a row. */
export type Heights = readonly [number, number, number, number];

export type LabDimension = 2 | 3;

export interface LabState extends CurveFigureState {
  readonly dim: LabDimension;
  readonly z: Heights;
}

export const FLAT: Heights = [0, 0, 0, 0];

/** The opening curve in space: the plane's S-bend, climbing as it turns (Bezier heights). */
export const DEFAULT_BEZIER_Z: Heights = [0, 2, 4, 1];

/** G in three columns. */
export function joinGeometry(g: GeometryVector, z: Heights): GeometryVector3 {
  return g.map((p, i) => [p[0], p[1], z[i]!]) as unknown as GeometryVector3;
}

// The 3D parts cache their curve work by G's identity: the same (geometry, z) gives the same G.
const joined = new WeakMap<GeometryVector, { z: Heights; g3: GeometryVector3 }>();

/** The state's G with its z column, the same object while neither part changes. */
export function labGeometry3(s: Pick<LabState, 'geometry' | 'z'>): GeometryVector3 {
  const hit = joined.get(s.geometry);
  if (hit && hit.z === s.z) return hit.g3;
  const g3 = joinGeometry(s.geometry, s.z);
  joined.set(s.geometry, { z: s.z, g3 });
  return g3;
}

/** The state holding G = `g3`: its x, y columns as the plane's geometry, its z column beside. */
export function withGeometry3(s: LabState, g3: GeometryVector3): LabState {
  const geometry = g3.map((p) => [p[0], p[1]] as Vec2) as unknown as GeometryVector;
  const z = g3.map((p) => p[2]) as unknown as Heights;
  const next = { ...s, geometry, z };
  joined.set(geometry, { z, g3 });
  return next;
}

/** The default curve of a basis in a dimension (the Bezier S-bend, converted; lifted in 3D). */
export function defaultLabState(id: BasisId = 'bezier', dim: LabDimension = 2): LabState {
  const flat: LabState = { ...defaultCurveState(id), dim, z: FLAT };
  if (dim === 2) return flat;
  const g3 = convertGeometry('bezier', id, joinGeometry(DEFAULT_BEZIER, DEFAULT_BEZIER_Z));
  return withGeometry3(flat, g3);
}

/** Switches basis keeping the shape in space: all three columns of G converted. */
export function withLabBasis(s: LabState, id: BasisId): LabState {
  if (id === s.basis) return s;
  return withGeometry3({ ...s, basis: id }, convertGeometry(s.basis, id, labGeometry3(s)));
}

/** What undo tracks: the basis and G, all three columns (the dimension is how one looks). */
export const LAB_HISTORY: StoreHistoryOptions<
  LabState,
  Pick<LabState, 'basis' | 'geometry' | 'z'>
> = {
  pick: (s) => ({ basis: s.basis, geometry: s.geometry, z: s.z }),
  put: (s, v) => ({ ...s, basis: v.basis, geometry: v.geometry, z: v.z }),
  describe: (a, b) => (a.basis !== b.basis ? `switch to ${basis(b.basis).name}` : 'change'),
};
