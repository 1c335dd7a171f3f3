/** The cubic scene's TeX: Q(t) = T·C and Q'(t) = T'·C in the power basis, and x(t), y(t). */
import type { Matrix } from '../math/matrix';
import { evaluate, velocity } from '../math/curve';
import { formatDecimal } from '../math/format';
import type { Colors } from './curveTex';
import { decimalCells, powersCells } from './curveTex';
import type { TexEquation } from './latex';
import { bmatrix } from './matrixTex';
import { bold } from './names';

/** One column of C as a polynomial in t with decimals: "2t^3 - 3t^2 + 6t + 2". */
export function decimalPolynomialTex(c: Matrix, column: number): string {
  const terms: string[] = [];
  ['t^3', 't^2', 't', ''].forEach((power, i) => {
    const x = c[i]?.[column] ?? 0;
    const text = formatDecimal(Math.abs(x));
    if (text === '0') return;
    const body = power && text === '1' ? power : `${text}${power}`;
    const negative = x < 0;
    terms.push(
      terms.length === 0 ? (negative ? `-${body}` : body) : `${negative ? '-' : '+'} ${body}`,
    );
  });
  return terms.length ? terms.join(' ') : '0';
}

/** x(t) or y(t) written out: "x(t) = 2t^3 - 3t^2 + 6t + 2". */
export function coordinateTex(c: Matrix, column: 0 | 1): string {
  return `${'xy'[column]}(t) = ${decimalPolynomialTex(c, column)}`;
}

/** The coefficient matrix C (rows a, b, c, d) at a t. */
export interface CubicAt {
  readonly c: Matrix;
  readonly t: number;
}

/**
 * The five live matrices: T(t), C (its rows in `rowColors`), Q(t) = T·C, T'(t) and
 * Q'(t) = T'·C — what the scene typesets and the TeX export holds.
 */
export function cubicEquations(
  s: CubicAt,
  rowColors: Colors,
): Record<'T' | 'dT' | 'C' | 'Q' | 'dQ', TexEquation> {
  const t = s.t;
  const at = `(${formatDecimal(t)})`;
  return {
    T: { symbol: `${bold('T')}${at}`, tex: bmatrix(powersCells(t)) },
    C: { symbol: bold('C'), tex: bmatrix(decimalCells(s.c), { rowColors }) },
    Q: {
      symbol: `${bold('Q')}${at}`,
      relation: `${bold('T')}${at}\\,${bold('C')}`,
      tex: bmatrix(decimalCells([evaluate(s.c, t)])),
    },
    dT: {
      symbol: `${bold('T')}'${at}`,
      tex: bmatrix([[3 * t * t, 2 * t, 1, 0].map(formatDecimal)]),
    },
    dQ: {
      symbol: `${bold('Q')}'${at}`,
      relation: `${bold('T')}'${at}\\,${bold('C')}`,
      tex: bmatrix(decimalCells([velocity(s.c, t)])),
    },
  };
}
