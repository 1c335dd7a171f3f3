/**
 * The constraints scene's TeX: each constraint's row of A and where it comes from, A and
 * M = A⁻¹ in exact fractions, and the relation between rows that makes A singular.
 */
import type { Constraint } from '../math/constraint';
import { constraintRow } from '../math/constraint';
import { Rational } from '../math/rational';
import type { RationalMatrix } from '../math/rational';
import type { RowDependency } from '../math/rationalMatrix';
import { SLIDE_TANGENT_CLAIM, SLIDE_TANGENT_ROW } from '../math/slideErrata';
import type { Colors } from './curveTex';
import { exactCells } from './curveTex';
import type { TexEquation } from './latex';
import { bmatrix } from './matrixTex';
import { bold } from './names';
import { rationalTex } from './number';

/** Cells as a bracketed row, tighter than a bmatrix: `\left[\,a \; b\,\right]`, `gap` between. */
function bracketRowTex(cells: readonly string[], gap: string): string {
  return `\\left[\\,${cells.join(gap)}\\,\\right]`;
}

/** A row of A as [a  b  c  d], compact enough for a relation between three of them on one line. */
export function constraintRowTex(row: readonly Rational[]): string {
  return bracketRowTex(
    row.map((x) => rationalTex(x)),
    '\\;\\,',
  );
}

/**
 * A or M in exact fractions, its rows (A: row i is constraint i) or its columns (M: column j
 * weighs G_j) in the colours of G's rows.
 */
export function constraintMatrixTex(
  m: RationalMatrix,
  by: 'row' | 'column',
  colors: Colors,
): string {
  // Fractions in a matrix are set in text style: stretch the rows so they don't touch.
  const stretch = m.some((row) => row.some((x) => !x.isInteger()))
    ? '\\def\\arraystretch{1.6}'
    : '';
  const options = by === 'row' ? { rowColors: colors } : { columnColors: colors };
  return stretch + bmatrix(exactCells(m), options);
}

/** A, and M = A⁻¹ when there is one, for the TeX export. */
export function constraintEquations(
  a: RationalMatrix,
  inverse: RationalMatrix | undefined,
  colors: Colors,
): TexEquation[] {
  const aEquation = { symbol: bold('A'), tex: constraintMatrixTex(a, 'row', colors) };
  if (!inverse) return [aEquation];
  const m = {
    symbol: bold('M'),
    relation: `${bold('A')}^{-1}`,
    tex: constraintMatrixTex(inverse, 'column', colors),
  };
  return [aEquation, m];
}

/** A relation between rows, each row written by `name`: [6 2 0 0] = −[0 2 0 0] + 2[3 2 0 0]. */
export function relationTex(
  { row, combination }: RowDependency,
  name: (row: number) => string,
): string {
  const terms = combination.map(({ row: r, coefficient }, i) => {
    const negative = coefficient.sign() < 0;
    const magnitude = negative ? coefficient.neg() : coefficient;
    const factor = magnitude.equals(Rational.ONE) ? '' : `${rationalTex(magnitude)}\\,`;
    const sign = negative ? '-' : i === 0 ? '' : '+';
    return `${sign}${factor}${name(r)}`;
  });
  return `${name(row)} = ${terms.join(' ') || '0'}`;
}

/** A dependent row of A twice over: by the rows' numbers (row 4 = 2 row 3), then by their entries. */
export function dependencyTex(dep: RowDependency, a: RationalMatrix): string {
  const byName = relationTex(dep, (r) => `\\text{row ${r + 1}}`);
  const byRow = relationTex(dep, (r) => constraintRowTex(a[r] ?? []));
  return `\\begin{gathered}${byName}\\\\ ${byRow}\\end{gathered}`;
}

const PRIME_TEX = ['', "'", "''"] as const;
/** T(t), T'(t) and T''(t) in general. */
const GENERIC: readonly (readonly string[])[] = [
  ['t^3', 't^2', 't', '1'],
  ['3t^2', '2t', '1', '0'],
  ['6t', '2', '0', '0'],
];

/** A row as `[a  b  c  d]` for a derivation on one line. */
const compactRowTex = (cells: readonly string[]): string => bracketRowTex(cells, '\\;\\;');

/**
 * Where a constraint's row of A comes from: T^(k)(t) in general, then at its t; or, for the
 * slide's row (ERRATA 1), that it is not the T'(0) it claims to be.
 */
export function rowDerivationTex(c: Constraint | 'slide'): string {
  const row = c === 'slide' ? SLIDE_TANGENT_ROW : constraintRow(c);
  // Display-size fractions: t = 1/3 gives 1/27, too small to read in text style.
  const shown = compactRowTex(row.map((x) => rationalTex(x).replace('\\frac', '\\dfrac')));
  if (c === 'slide') {
    const claim = SLIDE_TANGENT_CLAIM;
    const right = compactRowTex(constraintRow(claim).map((x) => rationalTex(x)));
    const name = `\\mathbf{T}${PRIME_TEX[claim.derivative]}(${rationalTex(claim.t)})`;
    return `\\text{slide: } ${shown} \\;\\neq\\; ${name} = ${right}`;
  }
  const name = `\\mathbf{T}${PRIME_TEX[c.derivative]}`;
  const at = `\\xrightarrow{\\;t\\,=\\,${rationalTex(c.t, 'tfrac')}\\;}`;
  return `${name}(t) = ${compactRowTex(GENERIC[c.derivative]!)} ${at} ${shown}`;
}
