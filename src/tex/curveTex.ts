/**
 * The cells of each live factor of Q(t) = T · M · G, as TeX. Pure functions of
 * math values, so Node tests can check exactly what the page will typeset.
 */
import type { Matrix } from '../math/matrix';
import type { RationalMatrix } from '../math/rational';
import { powers } from '../math/curve';
import { decimalTex, rationalTex } from './number';

export type Cells = readonly (readonly string[])[];

/** T(t) = [t^3 t^2 t 1] with the numbers of the current t. */
export function powersCells(t: number): Cells {
  return [powers(t).map(decimalTex)];
}

/** An exact matrix (a basis or constraint matrix) as fractions. */
export function exactCells(m: RationalMatrix): Cells {
  return m.map((row) => row.map((r) => rationalTex(r)));
}

/** A matrix of geometry-derived numbers (G, C = M·G, Q(t)) as rounded decimals. */
export function decimalCells(m: Matrix): Cells {
  return m.map((row) => row.map(decimalTex));
}
