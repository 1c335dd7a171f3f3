/** Blending functions as their plots' legends write them: `P1: 2t^3 - 3t^2 + 1`, `B_1(t) = …`. */
import type { BasisId } from '../math/basisMatrix';
import { basis } from '../math/basisMatrix';
import { blendingPolynomials } from '../math/blendingFunctions';
import type { Polynomial } from '../math/polynomial';
import { colorTex } from './matrixTex';
import { bernsteinTex, polynomialTex } from './polynomialTex';

/** The weight of G's row j in basis `id`, named by the row: Bernstein's factored, others expanded. */
export function blendingLegendTex(id: BasisId, j: number, color?: string): string {
  const b = basis(id);
  const label = b.labels[j as 0].replace(/^([PR])(\d)$/, '$1_{$2}');
  // Bernstein polynomials read best factored, as the lecture names them.
  const poly =
    id === 'bezier' ? bernsteinTex(3, j) : polynomialTex(blendingPolynomials(b.exact)[j as 0]);
  return `${colorTex(`\\mathbf{${label}}`, color)}\\colon\\; ${poly}`;
}

/** The j-th blending function of a basis of one's own: `B_{j+1}(t) = p(t)`. */
export function blendingFunctionTex(j: number, p: Polynomial, color?: string): string {
  return `${colorTex(`B_{${j + 1}}`, color)}(t) = ${polynomialTex(p)}`;
}
