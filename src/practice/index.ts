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
export { SETS, SET_IDS, isSetId, practiceSet, MIXED_SIZE } from './sets';
export type { SetId, SetInfo, SetItem, PracticeSet } from './sets';
export {
  PROGRESS_STORAGE_KEY,
  PROGRESS_VERSION,
  MAX_RECENT,
  emptyProgress,
  exerciseKey,
  exerciseState,
  recordCheck,
  recordSolutionShown,
  parseProgress,
  serializeProgress,
} from './progress';
export type { Progress, KindProgress, ExerciseState, RecentExercise } from './progress';
export {
  DEFAULT_LOCATION,
  DEFAULT_SEED,
  readPracticeLocation,
  practiceParams,
  exerciseAt,
  exerciseIdAt,
  nextLocation,
  previousLocation,
  parseSeed,
} from './location';
export type { PracticeLocation, ParamSource } from './location';
export { MAX_SEED, isSeed } from './random';
export { FRIENDLY, T_VALUES, isFriendly } from './exact';
