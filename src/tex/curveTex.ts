/**
 * The cells of each live factor of Q(t) = T · M · G, as TeX, and the equations a curve's
 * matrix panel shows. Pure functions of math values, so Node tests can check exactly what the
 * page will typeset and what the TeX export holds.
 */
import type { Matrix } from '../math/matrix';
import type { RationalMatrix } from '../math/rational';
import type { BasisId } from '../math/basisMatrix';
import { basis } from '../math/basisMatrix';
import type { GeometryVector, GeometryVector3 } from '../math/geometryVector';
import { coefficients, evaluate, powers } from '../math/curve';
import { formatDecimal } from '../math/format';
import type { TexEquation } from './latex';
import { bmatrix } from './matrixTex';
import { bold } from './names';
import { decimalTex, rationalTex } from './number';

export type Cells = readonly (readonly string[])[];

/** Colours by row or column index (CSS hex); a missing one leaves its entries uncoloured. */
export type Colors = readonly (string | undefined)[];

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

/** An exact basis matrix, each column in the colour of the row of G it weighs. */
export function exactTex(m: RationalMatrix, columnColors?: Colors): string {
  return bmatrix(exactCells(m), { columnColors });
}

/** G as a matrix (fresh arrays): 4×2 in the plane, 4×3 in space. */
export function geometryColumns(g: GeometryVector | GeometryVector3): Matrix {
  return g.map((row) => [...row]);
}

/** G as a matrix of decimals, each row in its colour. */
export function geometryTex(g: GeometryVector | GeometryVector3, rowColors?: Colors): string {
  return bmatrix(decimalCells(geometryColumns(g)), { rowColors });
}

/** One curve at one t: what a matrix panel shows. */
export interface CurveAt {
  readonly basis: BasisId;
  readonly geometry: GeometryVector;
  readonly t: number;
}

/** The same in space: G is 4×3. */
export interface CurveAt3 extends Omit<CurveAt, 'geometry'> {
  readonly geometry: GeometryVector3;
}

/**
 * A curve's matrices: T(t), M, G, C = M·G and Q(t) = T·C, the rows of G and the columns of M
 * in `colors` (the print colours for the TeX export).
 */
export function curveEquations(s: CurveAt | CurveAt3, colors: Colors): TexEquation[] {
  const b = basis(s.basis);
  const c = coefficients(b.matrix, geometryColumns(s.geometry));
  const t = formatDecimal(s.t);
  const [m, g] = [bold('M', b.symbol), bold('G', b.symbol)];
  return [
    { symbol: `${bold('T')}(${t})`, tex: bmatrix(powersCells(s.t)) },
    { symbol: m, tex: exactTex(b.exact, colors) },
    { symbol: g, tex: geometryTex(s.geometry, colors) },
    { symbol: bold('C'), relation: `${m}${g}`, tex: bmatrix(decimalCells(c)) },
    {
      symbol: `${bold('Q')}(${t})`,
      relation: `${bold('T')}(${t})\\,${bold('C')}`,
      tex: bmatrix(decimalCells([evaluate(c, s.t)])),
    },
  ];
}

/** The caption under C: what its rows are. */
export const COEFFICIENT_ROWS_TEX = '\\text{rows } a, b, c, d';
/** The caption under Q(t): its two coordinates. */
export const POINT_ROW_TEX = '[\\,x \\;\\; y\\,]';
/** The caption under Q(t) in space: its three coordinates. */
export const POINT_ROW_3_TEX = '[\\,x \\;\\; y \\;\\; z\\,]';

/** The matrix panel's left-hand sides and captions for the basis whose subscript is `sub`. */
export function curvePanelTex(sub: string): Record<'q' | 'c' | 'qc' | 'm' | 'g', string> {
  return {
    q: `\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{M}_{${sub}}\\,\\mathbf{G}_{${sub}} =`,
    c: `\\mathbf{C} = \\mathbf{M}_{${sub}}\\mathbf{G}_{${sub}} =`,
    qc: `\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{C} =`,
    m: `\\mathbf{M}_{${sub}}`,
    g: `\\mathbf{G}_{${sub}}`,
  };
}
