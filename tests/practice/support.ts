/** Shared helpers for the practice specs: right responses, the checker's exactness, the bounds. */

import { expect } from 'vitest';
import { Rational } from '../../src/math';
import type { Exercise, ExerciseResponse, GridPart, KindId } from '../../src/practice';
import {
  FRIENDLY,
  checkEntry,
  checkExercise,
  checkGrid,
  generateExercise,
} from '../../src/practice';
import { equivalentForms, nearMisses } from './forms';

/** The grid's answers typed as reduced fractions. */
export function typedAnswers(part: GridPart): string[][] {
  return part.cells.map((row) => row.map((cell) => cell.answer.toString()));
}

/** The right response to every part (choices by their answer). */
export function rightResponse(exercise: Exercise): ExerciseResponse {
  const response: Record<string, ExerciseResponse[string]> = {};
  for (const part of exercise.parts) {
    if (part.kind === 'grid') response[part.id] = { kind: 'grid', cells: typedAnswers(part) };
    else if (part.kind === 'choice')
      response[part.id] = { kind: 'choice', chosen: [...part.answer] };
    else response[part.id] = { kind: 'match', geometry: part.target };
  }
  return response;
}

/**
 * Checks the checker on one exercise: the right response solves it; in every cell every
 * equivalent form of the answer is right and every near miss wrong; and a single wrong cell
 * in an otherwise right grid makes the part wrong and flags that cell alone.
 */
export function expectCheckerExact(exercise: Exercise): void {
  expect(checkExercise(exercise, rightResponse(exercise)).solved).toBe(true);
  for (const part of exercise.parts) {
    if (part.kind !== 'grid') continue;
    const right = typedAnswers(part);
    part.cells.forEach((row, i) =>
      row.forEach((cell, j) => {
        for (const form of equivalentForms(cell.answer)) {
          if (checkEntry(cell.answer, form).status !== 'right')
            throw new Error(`${cell.label}: “${form}” for ${cell.answer} was not accepted`);
        }
        const misses = nearMisses(cell.answer);
        for (const miss of misses) {
          if (checkEntry(cell.answer, miss).status !== 'wrong')
            throw new Error(`${cell.label}: “${miss}” for ${cell.answer} was not rejected`);
        }
        const perturbed = right.map((r, a) =>
          r.map((x, b) => (a === i && b === j ? misses[0]! : x)),
        );
        const verdict = checkGrid(part, perturbed);
        const flagged =
          verdict.kind === 'grid' ? verdict.cells.flat().filter((c) => c.status !== 'right') : [];
        const here = verdict.kind === 'grid' ? verdict.cells[i]?.[j]?.status : undefined;
        if (verdict.status !== 'wrong' || here !== 'wrong' || flagged.length !== 1)
          throw new Error(`${cell.label}: one wrong cell was not flagged alone`);
      }),
    );
  }
}

/** r is within the hand-friendly bound. */
export function expectFriendly(r: Rational, what: string): void {
  const num = r.num < 0n ? -r.num : r.num;
  // Written apart from isFriendly: the bound as the README states it.
  let den = r.den;
  while (den % 2n === 0n) den /= 2n;
  while (den % 3n === 0n) den /= 3n;
  while (den % 5n === 0n) den /= 5n;
  if (num > 200n || r.den > 216n || den !== 1n || FRIENDLY.maxNumerator !== 200n)
    throw new Error(`${what}: ${r} is not hand-friendly`);
}

/** Every rational in the exercise's data and every answer cell within the bound. */
export function expectAllFriendly(exercise: Exercise): void {
  const visit = (value: unknown, path: string): void => {
    if (value instanceof Rational) expectFriendly(value, path);
    else if (Array.isArray(value)) value.forEach((v, i) => visit(v, `${path}[${i}]`));
    else if (typeof value === 'object' && value !== null)
      Object.entries(value).forEach(([k, v]) => visit(v, `${path}.${k}`));
  };
  visit(exercise.data, `${exercise.kind}:${exercise.seed} data`);
  for (const part of exercise.parts) {
    if (part.kind === 'grid')
      part.cells.flat().forEach((cell) => expectFriendly(cell.answer, cell.label));
  }
}

/** The exercise of kind for seed, and its first grid part of id. */
export function grid(exercise: Exercise, id: string): GridPart {
  const part = exercise.parts.find((p) => p.id === id);
  if (part?.kind !== 'grid') throw new Error(`no grid ${id}`);
  return part;
}

/** The answers of a grid as strings. */
export const answersOf = (exercise: Exercise, id: string): string[][] =>
  typedAnswers(grid(exercise, id));

export const exercise = (kind: KindId, seed: number): Exercise => generateExercise(kind, seed);
