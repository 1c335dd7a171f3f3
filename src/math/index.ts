/** The math core's public surface: pure TypeScript, no DOM, Q(t) = T · M · G throughout. */

export * from './vector.js';
export * from './matrix.js';
export * from './rational.js';
export {
  rationalMatrix,
  multiplyExact,
  identityExact,
  toNumbers,
  equalsExact,
  invertExact,
} from './rationalMatrix.js';
export type { RowOperation, InversionStep, RowDependency, InversionResult } from './rationalMatrix.js';
export * from './constraint.js';
export * from './polynomial.js';
export * from './hermite.js';
export * from './bezier.js';
export * from './catmullRom.js';
export * from './bspline.js';
export * from './basisMatrix.js';
export * from './geometryVector.js';
export * from './curve.js';
export * from './blendingFunctions.js';
export * from './bernstein.js';
export * from './changeOfBasis.js';
export * from './jointFrame.js';
export * from './continuity.js';
export * from './continuityEnforcement.js';
export * from './naturalSpline.js';
export * from './format.js';
export * from './convexHull.js';
export * from './segmentChain.js';
