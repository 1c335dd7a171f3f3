import { describe, expect, it } from 'vitest';
import { Rational, bernsteinPolynomial } from '../../src/math';
import { bernsteinFormulas, bernsteinName } from '../../src/tex/bernsteinFormulas';
import { blendingFunctionTex, blendingLegendTex } from '../../src/tex/blendingTex';
import { explicitCircleTex } from '../../src/tex/circleTex';
import { pointTex } from '../../src/tex/number';

describe('bernsteinFormulas: the chosen B_{i,n} and its mirror', () => {
  it('writes B_{1,3}: definition, expansion, symmetry at t = 0.25, peak 4/9 at t = 1/3', () => {
    const f = bernsteinFormulas({ n: 3, i: 1, t: 0.25, max: Rational.of(4, 9) }, (k) => `c${k}`);
    expect(bernsteinName(3, 1)).toBe('B_{1,3}');
    expect(f.definition).toBe(
      '\\textcolor{c1}{B_{1,3}}(t) = \\binom{3}{1}\\, t^{1}(1-t)^{2} = 3t(1-t)^{2}',
    );
    expect(f.expanded).toBe('\\phantom{\\textcolor{c1}{B_{1,3}}(t)} = 3t^{3} - 6t^{2} + 3t');
    expect(f.symmetry).toBe('\\textcolor{c1}{B_{1,3}}(t) = \\textcolor{c2}{B_{2,3}}(1-t)');
    // 3 · 0.25 · 0.75² = 0.421875
    expect(f.symmetryAt).toBe(
      '\\textcolor{c1}{B_{1,3}}(0.25) = 0.422 = \\textcolor{c2}{B_{2,3}}(0.75)',
    );
    expect(f.maximum).toBe(
      '\\max_{t} \\textcolor{c1}{B_{1,3}}(t) = \\textcolor{c1}{B_{1,3}}(\\tfrac{1}{3}) = \\frac{4}{9} \\approx 0.444',
    );
  });

  it('leaves out the decimal of a whole peak and the fraction of a long one', () => {
    const whole = bernsteinFormulas({ n: 2, i: 0, t: 0, max: Rational.ONE }, () => '#0');
    expect(whole.maximum.endsWith('(\\tfrac{0}{2}) = 1')).toBe(true);
    const long = Rational.of(1234567890123n, 9876543210987n);
    const f = bernsteinFormulas({ n: 12, i: 5, t: 0, max: long }, () => '#0');
    expect(
      f.maximum.endsWith(`(\\tfrac{5}{12}) \\approx ${(1234567890123 / 9876543210987).toFixed(3)}`),
    ).toBe(true);
  });
});

describe('blending functions in their legends', () => {
  it('names a weight by its row of G: Hermite expanded, Bernstein factored', () => {
    expect(blendingLegendTex('hermite', 0, '#h')).toBe(
      '\\textcolor{#h}{\\mathbf{P_{1}}}\\colon\\; 2t^{3} - 3t^{2} + 1',
    );
    expect(blendingLegendTex('hermite', 3)).toBe('\\mathbf{R_{4}}\\colon\\; t^{3} - t^{2}');
    expect(blendingLegendTex('bezier', 1)).toBe('\\mathbf{P_{2}}\\colon\\; 3t(1-t)^{2}');
  });

  it('writes a basis of one’s own as B_j(t) = its polynomial', () => {
    expect(blendingFunctionTex(2, bernsteinPolynomial(3, 2), '#x')).toBe(
      '\\textcolor{#x}{B_{3}}(t) = -3t^{3} + 3t^{2}',
    );
  });
});

describe('small formulas', () => {
  it('writes a point with a thin space after its comma', () => {
    expect(pointTex([2, -0.5])).toBe('(2,\\,-0.5)');
  });

  it('writes the circle’s two explicit halves in their colours', () => {
    expect(explicitCircleTex('#u', '#l')).toBe(
      'y = \\textcolor{#u}{+\\sqrt{4 - x^2}} \\;\\text{or}\\; y = \\textcolor{#l}{-\\sqrt{4 - x^2}}',
    );
  });
});
