/** Switching a curve's basis without changing its shape: G_to = M_to^-1 · M_from · G_from. */

import { Rational } from './rational.js';
import type { RationalMatrix } from './rational.js';
import { invertExact, multiplyExact, toNumbers } from './rationalMatrix.js';
import { basis } from './basisMatrix.js';
import type { BasisId } from './basisMatrix.js';
import { freezeMatrix, multiply } from './matrix.js';
import type { Matrix } from './matrix.js';
import {
  geometryFromMatrix,
  geometryFromMatrix3,
  geometryMatrix,
  geometryMatrix3,
  isSpaceGeometry,
} from './geometryVector.js';
import type { GeometryVector, GeometryVector3 } from './geometryVector.js';

const exactMemo = new Map<string, RationalMatrix>();
const numberMemo = new Map<string, Matrix>();

/** M_to^-1 · M_from, exactly: T·M_from·G_from = T·M_to·G_to for every t. */
export function conversionMatrix(from: BasisId, to: BasisId): RationalMatrix {
  const key = `${from}>${to}`;
  let found = exactMemo.get(key);
  if (found === undefined) {
    const inverse = invertExact(basis(to).exact);
    if (inverse.kind !== 'inverse') throw new Error(`the ${to} basis matrix must be invertible`);
    found = freezeMatrix(multiplyExact(inverse.inverse, basis(from).exact));
    exactMemo.set(key, found);
  }
  return found;
}

/** The coordinates of G's rows: 3 when every row has x, y and z, else the plane's 2. */
function columnsOf(g: GeometryVector | GeometryVector3): 2 | 3 {
  return isSpaceGeometry(g) ? 3 : 2;
}

/**
 * G_to = M_to^-1 · M_from · G_from: the same curve described in the other basis's terms.
 * Worked out exactly (each coordinate is a dyadic fraction, the conversion a rational matrix)
 * and rounded once at the end, so integers that convert to integers stay integers and a round
 * trip through any bases comes back as close as one rounding allows. A plane G (x, y) gives a
 * plane G; a space G (x, y, z in every row) gives a space G, each column converted alike.
 */
export function convertGeometry(from: BasisId, to: BasisId, g: GeometryVector): GeometryVector;
export function convertGeometry(from: BasisId, to: BasisId, g: GeometryVector3): GeometryVector3;
export function convertGeometry(
  from: BasisId,
  to: BasisId,
  g: GeometryVector | GeometryVector3,
): GeometryVector | GeometryVector3 {
  const m = conversionMatrix(from, to);
  const columns = columnsOf(g);
  const exact = g.map((row) =>
    Array.from({ length: columns }, (_, c) => Rational.fromNumber(row[c as 0] ?? 0)),
  );
  const out = m.map((weights) =>
    Array.from(
      { length: columns },
      (_, c) =>
        weights
          .reduce((sum, w, j) => sum.add(w.mul(exact[j]?.[c] ?? Rational.ZERO)), Rational.ZERO)
          .toNumber() || 0,
    ),
  );
  return columns === 3 ? geometryFromMatrix3(out) : geometryFromMatrix(out);
}

/** The same conversion in floats, for hot paths that need no exactness (continuity's frame). */
export function convertGeometryFast(from: BasisId, to: BasisId, g: GeometryVector): GeometryVector;
export function convertGeometryFast(
  from: BasisId,
  to: BasisId,
  g: GeometryVector3,
): GeometryVector3;
export function convertGeometryFast(
  from: BasisId,
  to: BasisId,
  g: GeometryVector | GeometryVector3,
): GeometryVector | GeometryVector3 {
  const key = `${from}>${to}`;
  let m = numberMemo.get(key);
  if (m === undefined) {
    m = freezeMatrix(toNumbers(conversionMatrix(from, to)));
    numberMemo.set(key, m);
  }
  if (isSpaceGeometry(g)) return geometryFromMatrix3(multiply(m, geometryMatrix3(g)));
  return geometryFromMatrix(multiply(m, geometryMatrix(g)));
}
