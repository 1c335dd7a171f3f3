import { describe, expect, it } from 'vitest';
import type { RationalMatrix } from '../../src/math';
import {
  Rational,
  constraint,
  constraintMatrix,
  hermiteConstraints,
  invertExact,
} from '../../src/math';
import {
  constraintEquations,
  constraintRowTex,
  dependencyTex,
  rowDerivationTex,
} from '../../src/tex/constraintTex';

const third = Rational.of(1, 3);
const inverseOf = (a: RationalMatrix): RationalMatrix | undefined => {
  const r = invertExact(a);
  return r.kind === 'inverse' ? r.inverse : undefined;
};

describe('constraintEquations: A and M = A⁻¹ for the TeX export', () => {
  it('writes the Hermite A and its inverse M_h, A’s rows and M’s columns coloured', () => {
    const a = constraintMatrix(hermiteConstraints);
    const [A, M] = constraintEquations(a, inverseOf(a), ['#1']);
    expect(A).toEqual({
      symbol: '\\mathbf{A}',
      tex: '\\begin{bmatrix}\\textcolor{#1}{0} & \\textcolor{#1}{0} & \\textcolor{#1}{0} & \\textcolor{#1}{1} \\\\ 1 & 1 & 1 & 1 \\\\ 0 & 0 & 1 & 0 \\\\ 3 & 2 & 1 & 0\\end{bmatrix}',
    });
    expect(M).toEqual({
      symbol: '\\mathbf{M}',
      relation: '\\mathbf{A}^{-1}',
      tex: '\\begin{bmatrix}\\textcolor{#1}{2} & -2 & 1 & 1 \\\\ \\textcolor{#1}{-3} & 3 & -2 & -1 \\\\ \\textcolor{#1}{0} & 0 & 1 & 0 \\\\ \\textcolor{#1}{1} & 0 & 0 & 0\\end{bmatrix}',
    });
  });

  it('stretches the rows of a matrix with fractions, and has no M for a singular A', () => {
    const a = constraintMatrix([
      constraint(0, 0),
      constraint(0, third),
      constraint(0, 1),
      constraint(1, 0),
    ]);
    const [A] = constraintEquations(a, inverseOf(a), []);
    expect(A!.tex).toBe(
      '\\def\\arraystretch{1.6}\\begin{bmatrix}0 & 0 & 0 & 1 \\\\ \\frac{1}{27} & \\frac{1}{9} & \\frac{1}{3} & 1 \\\\ 1 & 1 & 1 & 1 \\\\ 0 & 0 & 1 & 0\\end{bmatrix}',
    );
    const twice = constraintMatrix([
      constraint(0, 0),
      constraint(0, 1),
      constraint(1, 0),
      constraint(1, 0),
    ]);
    expect(constraintEquations(twice, inverseOf(twice), []).map((e) => e.symbol)).toEqual([
      '\\mathbf{A}',
    ]);
  });
});

describe('dependencyTex: why A is singular', () => {
  it("names the repeated row twice over: Q'(0) twice is row 4 = row 3", () => {
    const a = constraintMatrix([
      constraint(0, 0),
      constraint(0, 1),
      constraint(1, 0),
      constraint(1, 0),
    ]);
    const r = invertExact(a);
    expect(r.kind).toBe('singular');
    if (r.kind !== 'singular') return;
    expect(dependencyTex(r.dependent[0]!, a)).toBe(
      '\\begin{gathered}\\text{row 4} = \\text{row 3}\\\\ \\left[\\,0\\;\\,0\\;\\,1\\;\\,0\\,\\right] = \\left[\\,0\\;\\,0\\;\\,1\\;\\,0\\,\\right]\\end{gathered}',
    );
  });

  it('writes a coefficient in front of a row, a minus as a sign: three Q′′(t)', () => {
    const a = constraintMatrix([
      constraint(0, 0),
      constraint(2, 0),
      constraint(2, Rational.of(1, 2)),
      constraint(2, 1),
    ]);
    const r = invertExact(a);
    if (r.kind !== 'singular') throw new Error('three second derivatives are dependent');
    // T''(t) = [6t 2 0 0] is linear in t: T''(1) = −T''(0) + 2·T''(1/2).
    expect(dependencyTex(r.dependent[0]!, a)).toBe(
      '\\begin{gathered}\\text{row 4} = -\\text{row 2} +2\\,\\text{row 3}\\\\ \\left[\\,6\\;\\,2\\;\\,0\\;\\,0\\,\\right] = -\\left[\\,0\\;\\,2\\;\\,0\\;\\,0\\,\\right] +2\\,\\left[\\,3\\;\\,2\\;\\,0\\;\\,0\\,\\right]\\end{gathered}',
    );
  });

  it('writes a row compactly in fractions', () => {
    expect(constraintRowTex(constraintMatrix([constraint(0, third)])[0]!)).toBe(
      '\\left[\\,\\frac{1}{27}\\;\\,\\frac{1}{9}\\;\\,\\frac{1}{3}\\;\\,1\\,\\right]',
    );
  });
});

describe('rowDerivationTex: where a constraint’s row of A comes from', () => {
  it('differentiates T(t) and puts in t, fractions at display size', () => {
    expect(rowDerivationTex(constraint(0, third))).toBe(
      '\\mathbf{T}(t) = \\left[\\,t^3\\;\\;t^2\\;\\;t\\;\\;1\\,\\right] \\xrightarrow{\\;t\\,=\\,\\tfrac{1}{3}\\;} \\left[\\,\\dfrac{1}{27}\\;\\;\\dfrac{1}{9}\\;\\;\\dfrac{1}{3}\\;\\;1\\,\\right]',
    );
    expect(rowDerivationTex(constraint(2, 1))).toBe(
      "\\mathbf{T}''(t) = \\left[\\,6t\\;\\;2\\;\\;0\\;\\;0\\,\\right] \\xrightarrow{\\;t\\,=\\,1\\;} \\left[\\,6\\;\\;2\\;\\;0\\;\\;0\\,\\right]",
    );
  });

  it("sets the slide's row [0 0 1 1] against the T'(0) it claims to be (ERRATA 1)", () => {
    expect(rowDerivationTex('slide')).toBe(
      "\\text{slide: } \\left[\\,0\\;\\;0\\;\\;1\\;\\;1\\,\\right] \\;\\neq\\; \\mathbf{T}'(0) = \\left[\\,0\\;\\;0\\;\\;1\\;\\;0\\,\\right]",
    );
  });
});
