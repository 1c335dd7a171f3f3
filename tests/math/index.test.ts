import { describe, expect, it } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import * as math from '../../src/math';

/**
 * The library's surface (curves-lab/math), every value it exports: the math and nothing of the
 * app. A name added to src/math/index.ts is added here on purpose — if it is math. App concerns
 * (the lecture's errata, URL parsing, the continuity test's tuning constants, memo helpers) stay
 * out of the index; the app and tests import those from their modules.
 */
const SURFACE = [
  'BASIS_IDS',
  'CONTINUITY_LEVELS',
  'Rational',
  'acceleration',
  'add',
  'addPolynomial',
  'basis',
  'basisFromConstraints',
  'bernstein',
  'bernsteinCurvePoint',
  'bernsteinPolynomial',
  'bezierBasis',
  'binomial',
  'blendingDerivativeValues',
  'blendingPolynomials',
  'blendingSecondDerivativeValues',
  'blendingValues',
  'bsplineBasis',
  'catmullRomBasis',
  'coefficients',
  'columnCount',
  'constraint',
  'constraintMatrix',
  'constraintName',
  'constraintRow',
  'continuityAt',
  'conversionMatrix',
  'convertGeometry',
  'convertGeometryFast',
  'convexHull',
  'cross',
  'curve',
  'deCasteljau',
  'derivativePolynomial',
  'distance',
  'dot',
  'elevateDegree',
  'enforceAlongChain',
  'enforceContinuity',
  'enforceContinuityBackward',
  'enforcedEndRows',
  'enforcedRows',
  'entry',
  'equalsExact',
  'equalsPolynomial',
  'evaluate',
  'evaluateInto',
  'evaluatePolynomial',
  'formatDecimal',
  'formatPolynomial',
  'formatPoint',
  'formatPrecise',
  'formatRational',
  'formatShowingSign',
  'geometryFromMatrix',
  'geometryMatrix',
  'hermiteBasis',
  'hermiteConstraints',
  'hermiteFromBSpline',
  'hermiteFromBezier',
  'hermiteFromCatmullRom',
  'identity',
  'identityExact',
  'impliedLevels',
  'invertExact',
  'isBasisId',
  'jointFrame',
  'jointTolerances',
  'jointValues',
  'length',
  'lerp',
  'multiply',
  'multiplyExact',
  'multiplyPolynomial',
  'naturalSpline',
  'packCoefficients',
  'powers',
  'rationalMatrix',
  'reverseSegment',
  'reversedRow',
  'sampleBlending',
  'sampleCurve',
  'scale',
  'scalePolynomial',
  'solveTridiagonal',
  'sub',
  'toNumbers',
  'transpose',
  'vec2',
  'velocity',
  'weightedSum',
  // Space curves (issue 18).
  'vec3',
  'add3',
  'sub3',
  'scale3',
  'lerp3',
  'dot3',
  'cross3',
  'length3',
  'distance3',
  'unit3',
  'geometryMatrix3',
  'geometryFromMatrix3',
  'liftGeometry',
  'dropZ',
  'isSpaceGeometry',
  'thirdDerivative',
  'splitBezier',
  'defineCurve2',
  'defineCurve3',
  'cubicCurve2',
  'cubicCurve3',
  'segmentCurve2',
  'segmentCurve3',
  'definedOr',
  'frenetFromJet2',
  'frenetFromJet3',
  'frenetFrame2',
  'frenetFrame3',
  'curvature2',
  'curvature3',
  'torsion3',
  'uprightFrame',
  'arcLength',
  'arcLengthTable',
  'lengthAt',
  'parameterAt',
  'spacePath',
  'pathLocal',
  'pathJet',
  'pathLengthAt',
  'pathParameterAt',
  'pathSampleAt',
  'pathSampleAtLength',
  'rideAt',
];

/** Once in the index, now the app's or a module's own (issue 16, item 5). */
const NOT_MATH = [
  'slideHermiteConstraintMatrix',
  'parseConstraint',
  'JOINT_TOLERANCE',
  'DIRECTIONLESS_SPEED',
  'MAX_G2_ACCELERATION_GROWTH',
  'effectiveTolerance',
  'isMoving',
  'judgeJoint',
  'scaledSide',
  'normalisedRows',
  'translationPattern',
  'freezeMatrix',
  // Space curves' tolerances, the sentences for an undefined frame, the paths scene's default.
  'FRENET_TOLERANCE',
  'UNDEFINED_WHY',
  'ARC_LENGTH_TOLERANCE',
  'ARC_LENGTH_TABLE_INTERVALS',
  'defaultFlightPath',
];

describe('the math core public surface (src/math/index.ts)', () => {
  it('exports the math, exactly these names (weightedSum among them)', () => {
    expect(Object.keys(math).sort()).toEqual([...SURFACE].sort());
  });

  it('exports none of the app concerns it once mixed in', () => {
    expect(NOT_MATH.filter((name) => name in math)).toEqual([]);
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
