/** The practice scene's core: exercises from seeds, exact checking, worked solutions, progress. No DOM. */

export * from './types';
export { generateExercise, nextSeed, givensKey, kindInfo, KINDS } from './generate';
export type { KindInfo } from './generate';
export {
  readEntry,
  checkEntry,
  isTerminating,
  roundTo,
  MIN_DECIMALS,
  MAX_ENTRY_LENGTH,
} from './entry';
export type { Entry, CellVerdict } from './entry';
export {
  checkExercise,
  checkPart,
  checkGrid,
  checkChoice,
  checkMatch,
  initiallyOpen,
} from './check';
export type {
  PartResponse,
  ExerciseResponse,
  PartStatus,
  PartVerdict,
  ExerciseVerdict,
} from './check';
export {
  scoreMatch,
  matchHint,
  matchThreshold,
  sampleMatchCurve,
  MATCH_SAMPLES,
  MATCH_TOLERANCE,
} from './kinds/matching';
export type { MatchScore } from './kinds/matching';
export { MAX_SEED, isSeed } from './random';
export { FRIENDLY, T_VALUES, isFriendly } from './exact';
