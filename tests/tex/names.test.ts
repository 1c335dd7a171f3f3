import { describe, expect, it } from 'vitest';
import { bold, labelColumnTex, labelTex, nameColumnTex } from '../../src/tex/names';

describe('bold: the lecture’s names', () => {
  it('braces a subscript of two letters, not one', () => {
    expect(bold('M', 'hb')).toBe('\\mathbf{M}_{hb}');
    expect(bold('G', 'h')).toBe('\\mathbf{G}_h');
    expect(bold('C')).toBe('\\mathbf{C}');
  });
});

describe('labelTex and the column of names beside G', () => {
  it('names a row of G by its label, the letter bold, the number a subscript', () => {
    expect(labelTex('P1')).toBe('\\mathbf{P}_{1}');
    expect(labelTex('R4')).toBe('\\mathbf{R}_{4}');
    expect(labelTex('G3')).toBe('\\mathbf{G}_{3}');
  });

  it('stacks names in a matrix, each in its row’s colour where it has one', () => {
    expect(nameColumnTex(['a', 'b'], ['#f00'])).toBe(
      '\\begin{matrix}\\textcolor{#f00}{a}\\\\b\\end{matrix}',
    );
    expect(labelColumnTex(['P1', 'R1'], ['#f00', '#0f0'])).toBe(
      '\\begin{matrix}\\textcolor{#f00}{\\mathbf{P}_{1}}\\\\\\textcolor{#0f0}{\\mathbf{R}_{1}}\\end{matrix}',
    );
  });
});
