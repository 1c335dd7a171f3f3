import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { GeometryVector } from '../../src/math';
import {
  BASIS_IDS,
  basis,
  coefficients,
  evaluate,
  formatDecimal,
  geometryMatrix,
} from '../../src/math';
import { curveEquations, curvePanelTex, exactTex, geometryTex } from '../../src/tex/curveTex';
import { basisId, geometry, parameter } from '../math/support';

/** The Hermite arch of the lecture: P1 = (0, 0), P4 = (5, 0), R1 = (3, 9), R4 = (3, −9). */
const ARCH: GeometryVector = [
  [0, 0],
  [5, 0],
  [3, 9],
  [3, -9],
];

/** A bmatrix's cells, colours dropped. */
const cells = (tex: string): string[][] =>
  /\\begin\{bmatrix\}(.*)\\end\{bmatrix\}/
    .exec(tex)![1]!
    .split(' \\\\ ')
    .map((row) => row.split(' & ').map((c) => c.replace(/\\textcolor\{[^}]*\}\{(.*)\}/, '$1')));

describe('curveEquations: a matrix panel’s matrices, from the state', () => {
  it('writes T(t), M_h, G_h, C = M_h G_h and Q(t) = T(t) C with the lecture’s names', () => {
    const [T, M, G, C, Q] = curveEquations({ basis: 'hermite', geometry: ARCH, t: 0.25 }, ['#a']);
    expect(T).toEqual({
      symbol: '\\mathbf{T}(0.25)',
      tex: '\\begin{bmatrix}0.016 & 0.063 & 0.25 & 1\\end{bmatrix}',
    });
    expect(M!.symbol).toBe('\\mathbf{M}_h');
    // Its first column wears the first row of G's colour; the others have none given.
    expect(M!.tex).toBe(
      '\\begin{bmatrix}\\textcolor{#a}{2} & -2 & 1 & 1 \\\\ \\textcolor{#a}{-3} & 3 & -2 & -1 \\\\ \\textcolor{#a}{0} & 0 & 1 & 0 \\\\ \\textcolor{#a}{1} & 0 & 0 & 0\\end{bmatrix}',
    );
    expect(G).toEqual({
      symbol: '\\mathbf{G}_h',
      tex: '\\begin{bmatrix}\\textcolor{#a}{0} & \\textcolor{#a}{0} \\\\ 5 & 0 \\\\ 3 & 9 \\\\ 3 & -9\\end{bmatrix}',
    });
    // C = M_h G_h: a = 2·P1 − 2·P4 + R1 + R4 = (−4, 0), b = (6, −9), c = R1, d = P1.
    expect(C).toEqual({
      symbol: '\\mathbf{C}',
      relation: '\\mathbf{M}_h\\mathbf{G}_h',
      tex: '\\begin{bmatrix}-4 & 0 \\\\ 6 & -9 \\\\ 3 & 9 \\\\ 0 & 0\\end{bmatrix}',
    });
    // Q(1/4) = (−4/64 + 6/16 + 3/4, −9/16 + 9/4) = (1.0625, 1.6875).
    expect(Q).toEqual({
      symbol: '\\mathbf{Q}(0.25)',
      relation: '\\mathbf{T}(0.25)\\,\\mathbf{C}',
      tex: '\\begin{bmatrix}1.063 & 1.688\\end{bmatrix}',
    });
  });

  it('braces a two-letter basis subscript: M_{cr}, G_{cr}', () => {
    const [, M, G, C] = curveEquations({ basis: 'catmull-rom', geometry: ARCH, t: 0 }, []);
    expect([M!.symbol, G!.symbol, C!.relation]).toEqual([
      '\\mathbf{M}_{cr}',
      '\\mathbf{G}_{cr}',
      '\\mathbf{M}_{cr}\\mathbf{G}_{cr}',
    ]);
  });

  it('holds the numbers of C = M·G and Q(t), to the page’s three decimals, in every basis', () => {
    fc.assert(
      fc.property(basisId, geometry, parameter, (id, g, t) => {
        const c = coefficients(basis(id).matrix, geometryMatrix(g));
        const [, , , C, Q] = curveEquations({ basis: id, geometry: g, t }, []);
        expect(cells(C!.tex)).toEqual(c.map((row) => row.map(formatDecimal)));
        expect(cells(Q!.tex)).toEqual([evaluate(c, t).map(formatDecimal)]);
      }),
      { numRuns: 200 },
    );
  });
});

describe('the panel’s pieces', () => {
  it('colours an exact matrix by columns and G by rows', () => {
    expect(exactTex(basis('bezier').exact, ['#1', '#2', '#3', '#4'])).toContain(
      '\\textcolor{#1}{-1} & \\textcolor{#2}{3} & \\textcolor{#3}{-3} & \\textcolor{#4}{1}',
    );
    expect(
      geometryTex(
        [
          [1.23456, -0.5],
          [0, 0],
          [0, 0],
          [2, 2],
        ],
        ['#1'],
      ),
    ).toBe(
      '\\begin{bmatrix}\\textcolor{#1}{1.235} & \\textcolor{#1}{-0.5} \\\\ 0 & 0 \\\\ 0 & 0 \\\\ 2 & 2\\end{bmatrix}',
    );
  });

  it('labels the products with the basis’s subscript', () => {
    for (const id of BASIS_IDS) {
      const sub = basis(id).symbol;
      const tex = curvePanelTex(sub);
      expect(tex.q).toBe(
        `\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{M}_{${sub}}\\,\\mathbf{G}_{${sub}} =`,
      );
      expect(tex.c).toBe(`\\mathbf{C} = \\mathbf{M}_{${sub}}\\mathbf{G}_{${sub}} =`);
      expect([tex.m, tex.g]).toEqual([`\\mathbf{M}_{${sub}}`, `\\mathbf{G}_{${sub}}`]);
    }
  });
});
