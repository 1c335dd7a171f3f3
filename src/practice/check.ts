/**
 * Checking a student's answers: each typed cell exactly (entry.ts), each choice as a set,
 * a drag by its score. Pure and total: any response, however incomplete or odd, gets a
 * verdict, never an exception; the text typed is only read, never changed.
 */

import type { GeometryVector } from '../math';
import type { CellVerdict } from './entry';
import { checkEntry } from './entry';
import type { ChoicePart, Exercise, GridPart, MatchPart, Part } from './types';
import type { MatchScore } from './kinds/matching';
import { scoreMatch } from './kinds/matching';

/** What the student has given for a part. */
export type PartResponse =
  | { readonly kind: 'grid'; readonly cells: readonly (readonly string[])[] }
  | { readonly kind: 'choice'; readonly chosen: readonly string[] }
  | { readonly kind: 'match'; readonly geometry: GeometryVector };

/** Responses by part id; a part with none is unanswered. */
export type ExerciseResponse = Readonly<Record<string, PartResponse | undefined>>;

/**
 * right: every cell right (or the right choices, or a passing curve); wrong: something
 * entered is wrong; incomplete: nothing wrong, but something is empty or malformed.
 */
export type PartStatus = 'right' | 'wrong' | 'incomplete';

export type PartVerdict =
  | {
      readonly kind: 'grid';
      readonly part: string;
      readonly status: PartStatus;
      readonly cells: readonly (readonly CellVerdict[])[];
    }
  | {
      readonly kind: 'choice';
      readonly part: string;
      readonly status: PartStatus;
      readonly message?: string;
    }
  | {
      readonly kind: 'match';
      readonly part: string;
      readonly status: PartStatus;
      readonly score?: MatchScore;
    };

export interface ExerciseVerdict {
  /** One per part, in order; a gated part that is not yet open is left out (see `open`). */
  readonly parts: readonly PartVerdict[];
  /** The ids of the parts the student can see and answer now. */
  readonly open: readonly string[];
  /** Every part right, the gated ones included. */
  readonly solved: boolean;
  /** Something entered is wrong (a miss, for progress). */
  readonly anyWrong: boolean;
  /** Anything entered at all (a typed cell, a choice, a moved curve). */
  readonly anyEntered: boolean;
  /** Some cell could not be read: show its message, count nothing. */
  readonly anyMalformed: boolean;
}

function statusOf(verdicts: readonly CellVerdict[]): PartStatus {
  if (verdicts.some((v) => v.status === 'wrong')) return 'wrong';
  return verdicts.every((v) => v.status === 'right') ? 'right' : 'incomplete';
}

/** A grid's cells checked one by one; a missing row or cell counts as empty. */
export function checkGrid(
  part: GridPart,
  cells: readonly (readonly string[])[] | undefined,
): PartVerdict {
  const verdicts = part.cells.map((row, i) =>
    row.map((cell, j) => checkEntry(cell.answer, cells?.[i]?.[j] ?? '')),
  );
  return { kind: 'grid', part: part.id, status: statusOf(verdicts.flat()), cells: verdicts };
}

/** A choice: right when exactly the right options are chosen. */
export function checkChoice(part: ChoicePart, chosen: readonly string[] | undefined): PartVerdict {
  const known = new Set(part.options.map((o) => o.id));
  const picked = [...new Set(chosen ?? [])].filter((id) => known.has(id));
  if (picked.length === 0) return { kind: 'choice', part: part.id, status: 'incomplete' };
  const exclusive = part.options.filter((o) => o.exclusive && picked.includes(o.id));
  if (exclusive.length > 0 && picked.length > 1) {
    return {
      kind: 'choice',
      part: part.id,
      status: 'incomplete',
      message: `“${exclusive[0]?.label ?? ''}” goes alone: choose it, or the ones that hold.`,
    };
  }
  if (!part.multiple && picked.length > 1) {
    return { kind: 'choice', part: part.id, status: 'incomplete', message: 'Choose one answer.' };
  }
  const right =
    picked.length === part.answer.length && part.answer.every((id) => picked.includes(id));
  return { kind: 'choice', part: part.id, status: right ? 'right' : 'wrong' };
}

/** A curve matched by dragging: right once it passes; never "wrong" (it is a search, not a guess). */
export function checkMatch(part: MatchPart, geometry: GeometryVector | undefined): PartVerdict {
  if (geometry === undefined) return { kind: 'match', part: part.id, status: 'incomplete' };
  const score = scoreMatch(part, geometry);
  return { kind: 'match', part: part.id, status: score.passed ? 'right' : 'incomplete', score };
}

/** One part against its response (a response of another kind counts as none). */
export function checkPart(part: Part, response: PartResponse | undefined): PartVerdict {
  if (part.kind === 'grid')
    return checkGrid(part, response?.kind === 'grid' ? response.cells : undefined);
  if (part.kind === 'choice')
    return checkChoice(part, response?.kind === 'choice' ? response.chosen : undefined);
  return checkMatch(part, response?.kind === 'match' ? response.geometry : undefined);
}

function entered(response: PartResponse | undefined): boolean {
  if (response === undefined) return false;
  if (response.kind === 'grid')
    return response.cells.some((row) => row.some((text) => text.trim() !== ''));
  if (response.kind === 'choice') return response.chosen.length > 0;
  return true;
}

/** Every open part checked; a gated part opens once its gate's part is right with its option. */
export function checkExercise(exercise: Exercise, response: ExerciseResponse): ExerciseVerdict {
  const verdicts = new Map<string, PartVerdict>();
  const open: string[] = [];
  for (const part of exercise.parts) {
    const gate = part.after;
    if (gate) {
      const gateVerdict = verdicts.get(gate.part);
      const gateResponse = response[gate.part];
      const chosen = gateResponse?.kind === 'choice' ? gateResponse.chosen : [];
      if (gateVerdict?.status !== 'right' || !chosen.includes(gate.option)) continue;
    }
    open.push(part.id);
    verdicts.set(part.id, checkPart(part, response[part.id]));
  }
  const parts = [...verdicts.values()];
  const cells = parts.flatMap((v) => (v.kind === 'grid' ? v.cells.flat() : []));
  return {
    parts,
    open,
    solved: open.length === exercise.parts.length && parts.every((v) => v.status === 'right'),
    anyWrong: parts.some((v) => v.status === 'wrong'),
    anyEntered: open.some((id) => entered(response[id])),
    anyMalformed:
      cells.some((c) => c.status === 'malformed') ||
      parts.some((v) => v.kind === 'choice' && v.message !== undefined),
  };
}

/** The parts open before anything is answered (what the scene shows first). */
export function initiallyOpen(exercise: Exercise): readonly string[] {
  return exercise.parts.filter((part) => part.after === undefined).map((part) => part.id);
}
