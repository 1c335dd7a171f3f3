import { describe, expect, it } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import * as math from '../../src/math';

const CONTRACT = [
  'vec2',
  'add',
  'sub',
  'scale',
  'lerp',
  'dot',
  'cross',
  'length',
  'distance',
  'multiply',
  'transpose',
  'identity',
  'Rational',
  'rationalMatrix',
  'multiplyExact',
  'identityExact',
  'toNumbers',
  'equalsExact',
  'invertExact',
  'constraint',
  'constraintRow',
  'constraintMatrix',
  'basisFromConstraints',
  'constraintName',
  'evaluatePolynomial',
  'derivativePolynomial',
  'multiplyPolynomial',
  'addPolynomial',
  'hermiteConstraints',
  'hermiteBasis',
  'hermiteFromBezier',
  'bezierBasis',
  'hermiteFromCatmullRom',
  'catmullRomBasis',
  'hermiteFromBSpline',
  'bsplineBasis',
  'BASIS_IDS',
  'isBasisId',
  'basis',
  'geometryMatrix',
  'geometryFromMatrix',
  'powers',
  'coefficients',
  'evaluate',
  'velocity',
  'acceleration',
  'sampleCurve',
  'blendingPolynomials',
  'blendingValues',
  'blendingDerivativeValues',
  'binomial',
  'bernstein',
  'bernsteinPolynomial',
  'deCasteljau',
  'elevateDegree',
  'bernsteinCurvePoint',
  'conversionMatrix',
  'convertGeometry',
  'CONTINUITY_LEVELS',
  'continuityAt',
  'enforceContinuity',
  'JOINT_TOLERANCE',
  'jointFrame',
  'solveTridiagonal',
  'naturalSpline',
  'formatDecimal',
  'formatRational',
];

describe('the math core public surface (src/math/index.ts)', () => {
  it('exports everything the views are written against', () => {
    const exported = new Set(Object.keys(math));
    expect(CONTRACT.filter((name) => !exported.has(name))).toEqual([]);
  });

  it('depends on no DOM and no KaTeX', () => {
    const dir = new URL('../../src/math/', import.meta.url);
    for (const file of readdirSync(dir)) {
      const source = readFileSync(new URL(file, dir), 'utf8');
      expect(source).not.toMatch(/from 'katex'|\bdocument\.|\bwindow\./);
      expect(source).not.toMatch(/: any\b|as any\b/);
    }
  });
});
