import { describe, expect, it } from 'vitest';
import type { GeometryVector } from '../../src/math';
import { bezierBasis, convertGeometry } from '../../src/math';
import { bezierBasisEquations, conversionEquations, tangentTex } from '../../src/tex/bezierTex';
import { exactTex } from '../../src/tex/curveTex';

const ARCH_B: GeometryVector = [
  [0, 0],
  [1, 3],
  [4, 3],
  [5, 0],
];
const NONE = { hermite: [], bezier: [] };

describe('bezierBasisEquations: M_b = M_h · M_hb, exact', () => {
  it('computes M_b as ERRATA verifies it, each factor under its name', () => {
    const eq = bezierBasisEquations(NONE);
    expect(eq.mb.symbol).toBe('\\mathbf{M}_b');
    expect(eq.mb.relation).toBe('\\mathbf{M}_h\\mathbf{M}_{hb}');
    // [[-1,3,-3,1],[3,-6,3,0],[-3,3,0,0],[1,0,0,0]]
    expect(eq.mb.tex).toBe(
      '\\begin{bmatrix}-1 & 3 & -3 & 1 \\\\ 3 & -6 & 3 & 0 \\\\ -3 & 3 & 0 & 0 \\\\ 1 & 0 & 0 & 0\\end{bmatrix}',
    );
    expect(eq.mb.tex).toBe(exactTex(bezierBasis()));
    expect(eq.mh.symbol).toBe('\\mathbf{M}_h');
    expect(eq.mhb.tex).toBe(
      '\\begin{bmatrix}1 & 0 & 0 & 0 \\\\ 0 & 0 & 0 & 1 \\\\ -3 & 3 & 0 & 0 \\\\ 0 & 0 & -3 & 3\\end{bmatrix}',
    );
  });

  it('colours M_h’s columns as G_h’s rows and the others’ as G_b’s', () => {
    const eq = bezierBasisEquations({ hermite: ['#h'], bezier: ['#b'] });
    expect(eq.mh.tex.startsWith('\\begin{bmatrix}\\textcolor{#h}{2} & -2')).toBe(true);
    expect(eq.mhb.tex.startsWith('\\begin{bmatrix}\\textcolor{#b}{1} & 0')).toBe(true);
  });
});

describe('conversionEquations and tangentTex: the Hermite geometry the points imply', () => {
  const gh = convertGeometry('bezier', 'hermite', ARCH_B);

  it('writes G_h = M_hb G_b with G_h’s numbers: R1 = 3(P2 − P1) = (3, 9), R4 = (3, −9)', () => {
    const [Gh, Mhb, Gb] = conversionEquations(ARCH_B, gh, NONE);
    expect(Gh).toEqual({
      symbol: '\\mathbf{G}_h',
      relation: '\\mathbf{M}_{hb}\\mathbf{G}_b',
      tex: '\\begin{bmatrix}0 & 0 \\\\ 5 & 0 \\\\ 3 & 9 \\\\ 3 & -9\\end{bmatrix}',
    });
    expect(Mhb!.symbol).toBe('\\mathbf{M}_{hb}');
    expect(Gb).toEqual({
      symbol: '\\mathbf{G}_b',
      tex: '\\begin{bmatrix}0 & 0 \\\\ 1 & 3 \\\\ 4 & 3 \\\\ 5 & 0\\end{bmatrix}',
    });
  });

  it('spells each tangent out with the points’ numbers (R4, the slide’s “R2”)', () => {
    expect(tangentTex('R1', ARCH_B[0], ARCH_B[1], gh[2], '#c')).toBe(
      '\\textcolor{#c}{\\mathbf{R}_{1}} = 3(\\mathbf{P}_2 - \\mathbf{P}_1) = 3\\,\\bigl((1,\\,3) - (0,\\,0)\\bigr) = \\textcolor{#c}{(3,\\,9)}',
    );
    expect(tangentTex('R4', ARCH_B[2], ARCH_B[3], gh[3])).toBe(
      '\\mathbf{R}_{4} = 3(\\mathbf{P}_4 - \\mathbf{P}_3) = 3\\,\\bigl((5,\\,0) - (4,\\,3)\\bigr) = (3,\\,-9)',
    );
  });
});
