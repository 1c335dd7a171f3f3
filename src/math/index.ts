/** The math core's public surface: pure TypeScript, no DOM, Q(t) = T · M · G throughout. */

export * from './vector';
export * from './vector3';
export * from './matrix';
export * from './rational';
export {
  rationalMatrix,
  multiplyExact,
  identityExact,
  toNumbers,
  equalsExact,
  invertExact,
} from './rationalMatrix';
export type { RowOperation, InversionStep, RowDependency, InversionResult } from './rationalMatrix';
export * from './constraint';
export * from './polynomial';
export * from './hermite';
export * from './bezier';
export * from './catmullRom';
export * from './bspline';
export * from './basisMatrix';
export * from './geometryVector';
export * from './curve';
export * from './blendingFunctions';
export * from './bernstein';
export * from './changeOfBasis';
export * from './jointFrame';
export * from './continuity';
export * from './continuityEnforcement';
export * from './naturalSpline';
export * from './format';
export * from './convexHull';
export * from './segmentChain';
export * from './parametricCurve';
export * from './frenet';
export * from './arcLength';
export * from './spacePath';
