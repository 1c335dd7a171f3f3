import { describe, expect, it } from 'vitest';
import type { GeometryVector } from '../../src/math';
import { convertGeometry } from '../../src/math';
import { sumEquation, weightedSumTex } from '../../src/tex/sumTex';

/** The blending scene's opening curve: the lab's S-bend moved by (1, 1). */
const GB: GeometryVector = [
  [1, 1],
  [2, 4],
  [6, 5],
  [7, 2],
];
const GH = convertGeometry('bezier', 'hermite', GB);

describe('weightedSumTex: Q(t) as the weighted sum of G’s rows', () => {
  it('writes the Hermite sum at t = 0.3 with B_h(0.3) = [0.784 0.216 0.147 −0.063]', () => {
    const tex = weightedSumTex({ basis: 'hermite', geometry: GH, t: 0.3 }, []);
    expect(tex.sum).toBe(
      '0.784\\,\\mathbf{P}_{1} + 0.216\\,\\mathbf{P}_{4} + 0.147\\,\\mathbf{R}_{1} - 0.063\\,\\mathbf{R}_{4}',
    );
    expect(tex.terms).toBe(`\\mathbf{Q}(0.3) = ${tex.sum} =`);
    expect(tex.point).toBe('\\begin{bmatrix}2.548 & 3.106\\end{bmatrix}');
    expect(tex.property).toBe(
      'B_1 + B_2 = 0.784 + 0.216 = 1\\text{ for the points;}\\quad B_4 = -0.063 \\le 0\\text{ for } \\mathbf{R}_4',
    );
  });

  it('writes the Bezier sum of the same curve, reaching the same Q(t), each term in its colour', () => {
    const tex = weightedSumTex({ basis: 'bezier', geometry: GB, t: 0.3 }, ['#1', '#2']);
    expect(tex.sum).toBe(
      '\\textcolor{#1}{0.343\\,\\mathbf{P}_{1}} + \\textcolor{#2}{0.441\\,\\mathbf{P}_{2}} + 0.189\\,\\mathbf{P}_{3} + 0.027\\,\\mathbf{P}_{4}',
    );
    expect(tex.vectors).toBe(
      '= \\textcolor{#1}{(0.343,\\,0.343)} + \\textcolor{#2}{(0.882,\\,1.764)} + (1.134,\\,0.945) + (0.189,\\,0.054)',
    );
    expect(tex.point).toBe('\\begin{bmatrix}2.548 & 3.106\\end{bmatrix}');
    expect(tex.property).toBe(
      'B_1 + B_2 + B_3 + B_4 = 1\\text{ and every } B_i \\ge 0\\text{: a convex combination}',
    );
  });

  it('gives the TeX export Q(t) with the sum it equals', () => {
    const s = { basis: 'hermite' as const, geometry: GH, t: 0.3 };
    expect(sumEquation(s, [])).toEqual({
      symbol: '\\mathbf{Q}(0.3)',
      relation: weightedSumTex(s, []).sum,
      tex: '\\begin{bmatrix}2.548 & 3.106\\end{bmatrix}',
    });
  });
});
