/**
 * One curve in space: a basis, its geometry vector G as four rows of x, y, z (GeometryVector3)
 * and the parameter t — the state the lab's 3D mode will keep. Everything the 3D view shows
 * (C = M·G as 4×3, the samples, the handles) is derived from it, as curveState.ts does in the plane.
 */
import type { BasisId, GeometryVector3, Matrix, Vec3 } from '../../math';
import {
  add3,
  basis,
  coefficients,
  evaluate,
  evaluateInto,
  geometryMatrix3,
  packCoefficients,
  scale3,
  sub3,
  velocity,
} from '../../math';
import type { HandleAt, HandleVectors } from './curveState';
import { handlesIn, moveHandleIn } from './curveState';

/** What a 3D curve view reads of a state; a scene's state may hold more. */
export interface SpaceCurveState {
  readonly basis: BasisId;
  readonly geometry: GeometryVector3;
  readonly t: number;
  /** Draw Q'(t) as an arrow (default false). */
  readonly showVelocity?: boolean;
}

/** A draggable handle in space. */
export type SpaceCurveHandle = HandleAt<Vec3>;

const SPACE: HandleVectors<Vec3> = { add: add3, sub: sub3, scale: scale3 };

/** The handles of G, as in the plane (curveState.ts handlesIn). */
export const spaceHandlesOf = (id: BasisId, g: GeometryVector3): SpaceCurveHandle[] =>
  handlesIn(SPACE, id, g);

/** G after handle `row` is moved to `to`. */
export const moveSpaceHandle = (
  id: BasisId,
  g: GeometryVector3,
  row: number,
  to: Vec3,
): GeometryVector3 => moveHandleIn(SPACE, id, g, row, to);

export const SPACE_CURVE_SAMPLES = 201;

export interface SpaceCurveDerived {
  /** C = M·G, 4×3. */
  readonly c: Matrix;
  /** x0, y0, z0, x1, … at t = i/(n − 1). */
  readonly samples: Float64Array;
}

// C and the samples change with the basis and G only: cached by G's identity (it is immutable),
// so a change of t alone costs no curve work.
const cache = new WeakMap<GeometryVector3, Map<BasisId, SpaceCurveDerived>>();

export function deriveSpaceCurve(
  s: Pick<SpaceCurveState, 'basis' | 'geometry'>,
): SpaceCurveDerived {
  let byBasis = cache.get(s.geometry);
  const hit = byBasis?.get(s.basis);
  if (hit) return hit;
  const c = coefficients(basis(s.basis).matrix, geometryMatrix3(s.geometry));
  const packed = packCoefficients(c);
  const samples = new Float64Array(3 * SPACE_CURVE_SAMPLES);
  for (let i = 0; i < SPACE_CURVE_SAMPLES; i++)
    evaluateInto(samples, 3 * i, packed, i / (SPACE_CURVE_SAMPLES - 1));
  const value = { c, samples };
  if (!byBasis) cache.set(s.geometry, (byBasis = new Map()));
  byBasis.set(s.basis, value);
  return value;
}

/** Q(t) and Q'(t) of the state. */
export function spaceCurveAt(s: SpaceCurveState): { point: Vec3; velocity: Vec3 } {
  const { c } = deriveSpaceCurve(s);
  const [x = 0, y = 0, z = 0] = evaluate(c, s.t);
  const [vx = 0, vy = 0, vz = 0] = velocity(c, s.t);
  return { point: [x, y, z], velocity: [vx, vy, vz] };
}
