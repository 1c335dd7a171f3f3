import { describe, expect, it } from 'vitest';
import { bezierBasis, hermiteBasis, hermiteFromBezier, Rational } from '../../src/math';
import { exactCells } from '../../src/tex/curveTex';
import { latexSnippet, toLatex, uniqueEquations } from '../../src/tex/latex';
import { bold } from '../../src/tex/names';
import type { TexEquation } from '../../src/tex/latex';
import { bmatrix } from '../../src/tex/matrixTex';

describe('toLatex: KaTeX colours in xcolor spelling, or none', () => {
  it('writes a hex colour as xcolor’s HTML model, upper case, six digits', () => {
    expect(toLatex('\\textcolor{#0072b2}{2}', 'color')).toBe('\\textcolor[HTML]{0072B2}{2}');
    expect(toLatex('\\textcolor{#f00}{x}', 'color')).toBe('\\textcolor[HTML]{FF0000}{x}');
    // A named colour is xcolor's own name.
    expect(toLatex('\\textcolor{red}{x}', 'color')).toBe('\\textcolor{red}{x}');
  });
  it('keeps bodies with braces, fractions and nested colours whole', () => {
    expect(toLatex('\\textcolor{#0072B2}{-\\frac{1}{2}} & 3', 'color')).toBe(
      '\\textcolor[HTML]{0072B2}{-\\frac{1}{2}} & 3',
    );
    expect(toLatex('\\textcolor{#0072B2}{a \\textcolor{#B84F00}{b}}', 'color')).toBe(
      '\\textcolor[HTML]{0072B2}{a \\textcolor[HTML]{B84F00}{b}}',
    );
    expect(toLatex('\\textcolor{#0072B2}{a \\textcolor{#B84F00}{b}}', 'plain')).toBe('a b');
  });
  it('plain: the colour goes, and braces stay only where the meaning needs them', () => {
    expect(toLatex('\\begin{bmatrix}\\textcolor{#0072B2}{-3} & 1\\end{bmatrix}', 'plain')).toBe(
      '\\begin{bmatrix}-3 & 1\\end{bmatrix}',
    );
    // A subscript or a prime after the group binds to the whole group, as before.
    expect(toLatex('\\textcolor{#0072B2}{B_{1}}_{2}', 'plain')).toBe('{B_{1}}_{2}');
    expect(toLatex("\\textcolor{#0072B2}{Q}'", 'plain')).toBe("{Q}'");
    // A control word must not run into the letter after it.
    expect(toLatex('\\textcolor{#0072B2}{\\alpha}b', 'plain')).toBe('{\\alpha}b');
    // The switch \color{…} goes, or becomes xcolor's.
    expect(toLatex('{\\color{#0072B2} x}', 'plain')).toBe('{ x}');
    expect(toLatex('{\\color{#0072B2} x}', 'color')).toBe('{\\color[HTML]{0072B2} x}');
  });
  it('leaves TeX without colour alone, and an unclosed group as it was', () => {
    const tex = '\\def\\arraystretch{1.6}\\begin{bmatrix}\\tfrac{1}{2} & 0\\end{bmatrix}';
    expect(toLatex(tex, 'color')).toBe(tex);
    expect(toLatex('\\textcolor{#0072B2}{1', 'color')).toBe('\\textcolor{#0072B2}{1');
    // \textcolorful is not \textcolor.
    expect(toLatex('\\textcolorful{#0072B2}{1}', 'plain')).toBe('\\textcolorful{#0072B2}{1}');
  });
});

const mh = bmatrix(exactCells(hermiteBasis()), { columnColors: ['#0072B2'] });
const mhb = bmatrix(exactCells(hermiteFromBezier()));

describe('uniqueEquations: each matrix once', () => {
  it('merges one name with one value, whatever its colours, keeping each relation once', () => {
    const list: TexEquation[] = [
      { symbol: bold('M', 'hb'), tex: mhb },
      { symbol: bold('M', 'h'), tex: mh },
      {
        symbol: bold('M', 'hb'),
        tex: bmatrix(exactCells(hermiteFromBezier()), { rowColors: ['#f00'] }),
      },
      { symbol: bold('M', 'b'), tex: bmatrix(exactCells(bezierBasis())) },
      { symbol: bold('M', 'b'), relation: 'X', tex: bmatrix(exactCells(bezierBasis())) },
      { symbol: bold('M', 'b'), relation: 'X', tex: bmatrix(exactCells(bezierBasis())) },
    ];
    const unique = uniqueEquations(list);
    expect(unique.map((same) => same[0]!.symbol)).toEqual([
      '\\mathbf{M}_{hb}',
      '\\mathbf{M}_h',
      '\\mathbf{M}_b',
    ]);
    expect(unique[2]!.map((e) => e.relation)).toEqual([undefined, 'X']);
  });
  it('keeps one name with two values as two lines: they are not the same matrix', () => {
    const one = { symbol: bold('Q'), tex: bmatrix([['1', '2']]) };
    const two = { symbol: bold('Q'), tex: bmatrix([['1', '2.001']]) };
    expect(uniqueEquations([one, two])).toHaveLength(2);
  });
});

describe('latexSnippet', () => {
  const equations: TexEquation[] = [
    { symbol: bold('M', 'h'), tex: mh },
    { symbol: bold('C'), relation: `${bold('M', 'h')}${bold('G', 'h')}`, tex: bmatrix([['1']]) },
    { symbol: bold('Q'), relation: 'A', tex: bmatrix([['2']]) },
    { symbol: bold('Q'), relation: 'B', tex: bmatrix([['2']]) },
  ];
  it('is one align*, a line per matrix, lined up at "=", with what it needs said first', () => {
    const text = latexSnippet(equations, { colors: 'color', comments: ['Curves Lab — test'] });
    expect(text.split('\n')).toEqual([
      '% Curves Lab — test',
      '% Needs \\usepackage{amsmath} and \\usepackage{xcolor} in the preamble.',
      '\\begin{align*}',
      `  \\mathbf{M}_h &= ${toLatex(mh, 'color')} \\\\[3pt]`,
      '  \\mathbf{C} &= \\mathbf{M}_h\\mathbf{G}_h = \\begin{bmatrix}1\\end{bmatrix} \\\\[3pt]',
      '  \\mathbf{Q} &= A \\\\[3pt]',
      '  &= B \\\\[3pt]',
      '  &= \\begin{bmatrix}2\\end{bmatrix}',
      '\\end{align*}',
      '',
    ]);
    expect(text).toContain('\\textcolor[HTML]{0072B2}{2}');
  });
  it('plain: no colour anywhere, and amsmath alone', () => {
    const text = latexSnippet(equations, { colors: 'plain' });
    expect(text).not.toContain('textcolor');
    expect(text).toContain('% Needs \\usepackage{amsmath} in the preamble.');
    expect(text).toContain('\\mathbf{M}_h &= \\begin{bmatrix}2 & -2 & 1 & 1 \\\\');
  });
  it('keeps a comment on its comment line', () => {
    const text = latexSnippet([{ symbol: 'x', tex: '1' }], {
      colors: 'plain',
      comments: ['two\nlines, 50% off'],
    });
    expect(text.split('\n')[0]).toBe('% two lines, 50% off');
  });
  it('writes a fraction as the basis matrices have it', () => {
    const half = bmatrix([[`\\frac{${Rational.of(1, 2).num}}{${Rational.of(1, 2).den}}`]]);
    expect(latexSnippet([{ symbol: 'x', tex: half }], { colors: 'plain' })).toContain(
      'x &= \\begin{bmatrix}\\frac{1}{2}\\end{bmatrix}',
    );
  });
});
