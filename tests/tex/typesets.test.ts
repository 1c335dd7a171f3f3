/** Every TeX the builders make typesets in KaTeX, with the options the page uses, and no error. */
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import type { RationalMatrix } from '../../src/math';
import {
  BASIS_IDS,
  Rational,
  bernsteinPolynomial,
  constraint,
  constraintMatrix,
  convertGeometry,
  hermiteConstraints,
  invertExact,
} from '../../src/math';
import { bernsteinFormulas, bernsteinName } from '../../src/tex/bernsteinFormulas';
import { bezierBasisEquations, conversionEquations, tangentTex } from '../../src/tex/bezierTex';
import { blendingFunctionTex, blendingLegendTex } from '../../src/tex/blendingTex';
import { explicitCircleTex } from '../../src/tex/circleTex';
import { constraintEquations, dependencyTex, rowDerivationTex } from '../../src/tex/constraintTex';
import { coordinateTex, cubicEquations } from '../../src/tex/cubicTex';
import {
  COEFFICIENT_ROWS_TEX,
  POINT_ROW_TEX,
  curveEquations,
  curvePanelTex,
} from '../../src/tex/curveTex';
import type { TexEquation } from '../../src/tex/latex';
import { labelColumnTex } from '../../src/tex/names';
import { weightedSumTex } from '../../src/tex/sumTex';
import { KATEX_OPTIONS } from '../../src/ui/kit/katexView';

const GB = convertGeometry('hermite', 'bezier', [
  [0, 0],
  [5, 0],
  [3, 9],
  [3, -9],
]);
const GH = convertGeometry('bezier', 'hermite', GB);
const COLORS = ['#0072B2', '#D55E00', '#009E73', '#CC79A7'];

const texOf = (equations: readonly TexEquation[]): string[] =>
  equations.flatMap((e) => [e.symbol, e.relation ?? '', e.tex]).filter(Boolean);

function constraintTexts(): string[] {
  const sets = [
    hermiteConstraints,
    [
      constraint(0, 0),
      constraint(0, Rational.of(1, 3)),
      constraint(0, Rational.of(2, 3)),
      constraint(0, 1),
    ],
    [constraint(0, 0), constraint(0, 1), constraint(1, 0), constraint(1, 0)],
  ];
  return sets.flatMap((cs) => {
    const a: RationalMatrix = constraintMatrix(cs);
    const r = invertExact(a);
    const inverse = r.kind === 'inverse' ? r.inverse : undefined;
    const deps = r.kind === 'singular' ? r.dependent.map((d) => dependencyTex(d, a)) : [];
    return [
      ...texOf(constraintEquations(a, inverse, COLORS)),
      ...deps,
      ...cs.map(rowDerivationTex),
    ];
  });
}

function everyTex(): string[] {
  const c = [
    [2, 0],
    [-3, 1],
    [6, 0.5],
    [2, -1],
  ];
  const bern = bernsteinFormulas({ n: 4, i: 1, t: 0.3, max: Rational.of(27, 64) }, () => '#333');
  return [
    ...BASIS_IDS.flatMap((id) => [
      ...texOf(curveEquations({ basis: id, geometry: GB, t: 0.3 }, COLORS)),
      ...Object.values(curvePanelTex(id === 'hermite' ? 'h' : 'cr')),
      ...[0, 1, 2, 3].map((j) => blendingLegendTex(id, j, COLORS[j])),
    ]),
    COEFFICIENT_ROWS_TEX,
    POINT_ROW_TEX,
    labelColumnTex(['P1', 'P4', 'R1', 'R4'], COLORS),
    ...texOf(Object.values(cubicEquations({ c, t: 0.3 }, COLORS))),
    coordinateTex(c, 0),
    ...texOf(Object.values(bezierBasisEquations({ hermite: COLORS, bezier: COLORS }))),
    ...texOf(conversionEquations(GB, GH, { hermite: COLORS, bezier: COLORS })),
    tangentTex('R1', GB[0], GB[1], GH[2], COLORS[1]),
    ...Object.values(weightedSumTex({ basis: 'hermite', geometry: GH, t: 0.3 }, COLORS)),
    ...constraintTexts(),
    rowDerivationTex('slide'),
    ...Object.values(bern),
    bernsteinName(4, 1),
    blendingFunctionTex(0, bernsteinPolynomial(3, 0), COLORS[0]),
    explicitCircleTex('#111', '#222'),
  ];
}

describe('every TeX the builders make typesets in KaTeX', () => {
  it('throws no error and shows no error box', () => {
    const all = everyTex();
    expect(all.length).toBeGreaterThan(80);
    for (const tex of all) {
      const html = katex.renderToString(tex, { ...KATEX_OPTIONS, throwOnError: true });
      expect(html, tex).not.toContain('katex-error');
    }
  });
});
