import { describe, expect, it } from 'vitest';
import { bezierBasis, hermiteBasis, Rational } from '../../src/math';
import { decimalCells, exactCells, powersCells } from '../../src/tex/curveTex';
import { bmatrix, colorTex } from '../../src/tex/matrixTex';
import { decimalTex, rationalTex } from '../../src/tex/number';
import { bernsteinTex, polynomialTex } from '../../src/tex/polynomialTex';

describe('bmatrix', () => {
  it('writes rows with & and \\\\, row-major as the lecture does', () => {
    expect(
      bmatrix([
        ['1', '2'],
        ['3', '4'],
      ]),
    ).toBe('\\begin{bmatrix}1 & 2 \\\\ 3 & 4\\end{bmatrix}');
  });
  it('colours rows, or columns where no row colour is given', () => {
    expect(bmatrix([['1', '2']], { rowColors: ['#f00'] })).toBe(
      '\\begin{bmatrix}\\textcolor{#f00}{1} & \\textcolor{#f00}{2}\\end{bmatrix}',
    );
    expect(bmatrix([['1', '2']], { columnColors: [undefined, '#0f0'] })).toBe(
      '\\begin{bmatrix}1 & \\textcolor{#0f0}{2}\\end{bmatrix}',
    );
    expect(colorTex('x', undefined)).toBe('x');
  });
});

describe('numbers as TeX', () => {
  it('writes exact fractions with the sign in front', () => {
    expect(rationalTex(Rational.of(3))).toBe('3');
    expect(rationalTex(Rational.of(-3, 2))).toBe('-\\frac{3}{2}');
    expect(rationalTex(Rational.of(1, 6), 'tfrac')).toBe('\\tfrac{1}{6}');
  });
  it('rounds geometry numbers to at most 3 places', () => {
    expect(decimalTex(4 / 3)).toBe('1.333');
    expect(decimalTex(-0)).toBe('0');
    expect(decimalTex(2.5)).toBe('2.5');
  });
  it('builds the cells of T, M and G', () => {
    expect(powersCells(0.5)).toEqual([['0.125', '0.25', '0.5', '1']]);
    expect(exactCells(hermiteBasis())).toEqual([
      ['2', '-2', '1', '1'],
      ['-3', '3', '-2', '-1'],
      ['0', '0', '1', '0'],
      ['1', '0', '0', '0'],
    ]);
    expect(decimalCells([[1 / 3, -2]])).toEqual([['0.333', '-2']]);
  });
});

describe('polynomials as TeX', () => {
  const col = (m: ReturnType<typeof hermiteBasis>, j: number) => m.map((row) => row[j]!);
  it('writes the Hermite blending functions as the ERRATA lists them', () => {
    const m = hermiteBasis();
    expect([0, 1, 2, 3].map((j) => polynomialTex(col(m, j)))).toEqual([
      '2t^{3} - 3t^{2} + 1',
      '-2t^{3} + 3t^{2}',
      't^{3} - 2t^{2} + t',
      't^{3} - t^{2}',
    ]);
  });
  it('writes fractions and zero', () => {
    expect(
      polynomialTex([Rational.of(-1, 6), Rational.ZERO, Rational.of(1, 2), Rational.of(2, 3)]),
    ).toBe(
      '-\\tfrac{1}{6}t^{3} + \\tfrac{1}{2}t - \\tfrac{2}{3}'.replace(
        '- \\tfrac{2}{3}',
        '+ \\tfrac{2}{3}',
      ),
    );
    expect(polynomialTex([Rational.ZERO, Rational.ZERO])).toBe('0');
    expect(polynomialTex([Rational.of(-1), Rational.of(5)], 'u')).toBe('-u + 5');
  });
  it('writes Bernstein polynomials factored', () => {
    expect([0, 1, 2, 3].map((i) => bernsteinTex(3, i))).toEqual([
      '(1-t)^{3}',
      '3t(1-t)^{2}',
      '3t^{2}(1-t)',
      't^{3}',
    ]);
    expect(bernsteinTex(0, 0)).toBe('1');
    expect(bernsteinTex(4, 2)).toBe('6t^{2}(1-t)^{2}');
    void bezierBasis;
  });
});
