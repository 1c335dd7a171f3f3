/**
 * The math core's public surface, and the library `curves-lab/math` (README, "The math core as a
 * library"): pure TypeScript, no DOM, no dependencies, Q(t) = T · M · G throughout. Only the
 * math is here: the lecture's errata, URL parsing and the continuity test's tuning constants
 * belong to the app or stay inside their modules. Every relative import names its file (.js),
 * so the compiled modules load in Node and in a browser as they are.
 */

export * from './vector.js';
export * from './vector3.js';
export { columnCount, entry, multiply, transpose, identity } from './matrix.js';
export type { Matrix } from './matrix.js';
export * from './rational.js';
export {
  rationalMatrix,
  multiplyExact,
  identityExact,
  toNumbers,
  equalsExact,
  invertExact,
} from './rationalMatrix.js';
export type {
  RowOperation,
  InversionStep,
  RowDependency,
  InversionResult,
} from './rationalMatrix.js';
export {
  constraint,
  constraintRow,
  constraintMatrix,
  basisFromConstraints,
  constraintName,
} from './constraint.js';
export type { Constraint, DerivativeOrder } from './constraint.js';
export * from './polynomial.js';
export { hermiteConstraints, hermiteBasis } from './hermite.js';
export * from './bezier.js';
export * from './catmullRom.js';
export * from './bspline.js';
export * from './basisMatrix.js';
export * from './geometryVector.js';
export * from './curve.js';
export * from './blendingFunctions.js';
export * from './weightedSum.js';
export * from './bernstein.js';
export * from './changeOfBasis.js';
export { jointFrame } from './jointFrame.js';
export type { JointFrame, Segment } from './jointFrame.js';
export {
  CONTINUITY_LEVELS,
  impliedLevels,
  continuityAt,
  jointTolerances,
  jointValues,
} from './continuity.js';
export type { ContinuityLevel, JointReport, JointValues } from './continuity.js';
export { enforceContinuity, enforcedRows } from './continuityEnforcement.js';
export * from './segmentChain.js';
export * from './naturalSpline.js';
export * from './format.js';
export * from './convexHull.js';
export * from './parametricCurve.js';
export {
  definedOr,
  frenetFromJet2,
  frenetFromJet3,
  frenetFrame2,
  frenetFrame3,
  curvature2,
  curvature3,
  torsion3,
  uprightFrame,
} from './frenet.js';
export type { Defined, FrenetFrame2, FrenetFrame3, UndefinedReason } from './frenet.js';
export { arcLength, arcLengthTable, lengthAt, parameterAt } from './arcLength.js';
export type { ArcLengthTable } from './arcLength.js';
export {
  spacePath,
  pathLocal,
  pathJet,
  pathLengthAt,
  pathParameterAt,
  pathSampleAt,
  pathSampleAtLength,
  rideAt,
} from './spacePath.js';
export type { PathSample, RideMode, RideSample, Segment3, SpacePath } from './spacePath.js';
