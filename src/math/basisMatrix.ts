/** The registry of bases every view uses: one frame Q(t) = T · M · G for all of them. */

import type { RationalMatrix } from './rational.js';
import { identityExact, toNumbers } from './rationalMatrix.js';
import { freezeMatrix } from './matrix.js';
import type { Matrix } from './matrix.js';
import { hermiteBasis } from './hermite.js';
import { bezierBasis, hermiteFromBezier } from './bezier.js';
import { catmullRomBasis, hermiteFromCatmullRom } from './catmullRom.js';
import { bsplineBasis, hermiteFromBSpline } from './bspline.js';

/** The bases the app knows, in the order a picker lists them (also the URL's `basis=` values). */
export type BasisId = 'hermite' | 'bezier' | 'catmull-rom' | 'bspline';

export const BASIS_IDS: readonly BasisId[] = Object.freeze([
  'hermite',
  'bezier',
  'catmull-rom',
  'bspline',
]);

/** s names a basis (for parsing URL state). */
export function isBasisId(s: string): s is BasisId {
  return (BASIS_IDS as readonly string[]).includes(s);
}

/** Whether a geometry row is a point on the plane or a tangent vector (drawn as an arrow). */
export type GeometryRole = 'point' | 'tangent';

/** A basis: its matrix M and what the rows of its geometry vector G mean. */
export interface Basis {
  readonly id: BasisId;
  readonly name: string;
  /** Subscript in TeX: M_h, G_b … */
  readonly symbol: string;
  /** The rows of G in order, e.g. Hermite P1, P4, R1, R4. */
  readonly labels: readonly [string, string, string, string];
  readonly roles: readonly [GeometryRole, GeometryRole, GeometryRole, GeometryRole];
  /** M, exactly. */
  readonly exact: RationalMatrix;
  /** M as numbers, for the hot path. */
  readonly matrix: Matrix;
  /** G_h = toHermite · G (the identity for Hermite). */
  readonly toHermite: RationalMatrix;
}

const POINTS = ['P1', 'P2', 'P3', 'P4'] as const;
const ALL_POINTS = ['point', 'point', 'point', 'point'] as const;

interface Definition {
  readonly name: string;
  readonly symbol: string;
  readonly labels: Basis['labels'];
  readonly roles: Basis['roles'];
  readonly exact: () => RationalMatrix;
  readonly toHermite: () => RationalMatrix;
}

const DEFINITIONS: Readonly<Record<BasisId, Definition>> = {
  hermite: {
    name: 'Hermite',
    symbol: 'h',
    labels: ['P1', 'P4', 'R1', 'R4'],
    roles: ['point', 'point', 'tangent', 'tangent'],
    exact: hermiteBasis,
    toHermite: () => identityExact(4),
  },
  bezier: {
    name: 'Bezier',
    symbol: 'b',
    labels: POINTS,
    roles: ALL_POINTS,
    exact: bezierBasis,
    toHermite: hermiteFromBezier,
  },
  'catmull-rom': {
    name: 'Catmull-Rom',
    symbol: 'cr',
    labels: POINTS,
    roles: ALL_POINTS,
    exact: catmullRomBasis,
    toHermite: hermiteFromCatmullRom,
  },
  bspline: {
    name: 'Uniform B-spline',
    symbol: 'bs',
    labels: POINTS,
    roles: ALL_POINTS,
    exact: bsplineBasis,
    toHermite: hermiteFromBSpline,
  },
};

const memo = new Map<BasisId, Basis>();

/** The basis named id, built once and frozen (every caller shares it safely). */
export function basis(id: BasisId): Basis {
  let found = memo.get(id);
  if (found === undefined) {
    // A caller without the types (plain JavaScript, a URL) learns the names, not "undefined".
    if (!isBasisId(id))
      throw new RangeError(`no basis "${String(id)}": the bases are ${BASIS_IDS.join(', ')}`);
    const definition = DEFINITIONS[id];
    const exact = freezeMatrix(definition.exact());
    found = Object.freeze({
      id,
      name: definition.name,
      symbol: definition.symbol,
      labels: Object.freeze([...definition.labels]) as Basis['labels'],
      roles: Object.freeze([...definition.roles]) as Basis['roles'],
      exact,
      matrix: freezeMatrix(toNumbers(exact)),
      toHermite: freezeMatrix(definition.toHermite()),
    });
    memo.set(id, found);
  }
  return found;
}
