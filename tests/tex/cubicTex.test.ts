import { describe, expect, it } from 'vitest';
import { coordinateTex, cubicEquations, decimalPolynomialTex } from '../../src/tex/cubicTex';

/** Rows a, b, c, d; columns x, y. */
const C = [
  [2, 0],
  [-3, 1],
  [6, 0.5],
  [2, -1],
];

describe('decimalPolynomialTex: a column of C as a cubic in t', () => {
  it('writes the terms highest power first, signs pulled out, zeros and ones left out', () => {
    expect(decimalPolynomialTex(C, 0)).toBe('2t^3 - 3t^2 + 6t + 2');
    expect(decimalPolynomialTex(C, 1)).toBe('t^2 + 0.5t - 1');
    expect(decimalPolynomialTex([[-1], [0], [-1], [0]], 0)).toBe('-t^3 - t');
    expect(decimalPolynomialTex([[0.0001], [0], [0], [0]], 0)).toBe('0');
  });

  it('names the coordinate', () => {
    expect(coordinateTex(C, 0)).toBe('x(t) = 2t^3 - 3t^2 + 6t + 2');
    expect(coordinateTex(C, 1)).toBe('y(t) = t^2 + 0.5t - 1');
  });
});

describe('cubicEquations: Q(t) = T·C and Q′(t) = T′·C, from the state', () => {
  it('holds T(t), C, Q(t), T′(t) and Q′(t) with their numbers at t', () => {
    const eq = cubicEquations({ c: C, t: 0.5 }, ['#a']);
    expect(eq.T).toEqual({
      symbol: '\\mathbf{T}(0.5)',
      tex: '\\begin{bmatrix}0.125 & 0.25 & 0.5 & 1\\end{bmatrix}',
    });
    expect(eq.C).toEqual({
      symbol: '\\mathbf{C}',
      tex: '\\begin{bmatrix}\\textcolor{#a}{2} & \\textcolor{#a}{0} \\\\ -3 & 1 \\\\ 6 & 0.5 \\\\ 2 & -1\\end{bmatrix}',
    });
    // Q(1/2) = a/8 + b/4 + c/2 + d = (1/4 − 3/4 + 3 + 2, 1/4 + 1/4 − 1) = (4.5, −0.5).
    expect(eq.Q).toEqual({
      symbol: '\\mathbf{Q}(0.5)',
      relation: '\\mathbf{T}(0.5)\\,\\mathbf{C}',
      tex: '\\begin{bmatrix}4.5 & -0.5\\end{bmatrix}',
    });
    // T′(1/2) = [3/4 1 1 0]; Q′(1/2) = 3a/4 + b + c = (1.5 − 3 + 6, 1 + 0.5).
    expect(eq.dT).toEqual({
      symbol: "\\mathbf{T}'(0.5)",
      tex: '\\begin{bmatrix}0.75 & 1 & 1 & 0\\end{bmatrix}',
    });
    expect(eq.dQ).toEqual({
      symbol: "\\mathbf{Q}'(0.5)",
      relation: "\\mathbf{T}'(0.5)\\,\\mathbf{C}",
      tex: '\\begin{bmatrix}4.5 & 1.5\\end{bmatrix}',
    });
  });
});
