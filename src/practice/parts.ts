/** Builders for an exercise's parts, so every kind labels and lays out its cells alike. */

import type { Rational, RationalMatrix } from '../math';
import type { ChoicePart, Gate, GridPart, Part } from './types';
import { matrixTex } from './tex';

export interface GridSpec {
  readonly id: string;
  readonly prompt: string;
  readonly lhsTex: string;
  readonly rowLabels?: readonly string[];
  readonly columnLabels?: readonly string[];
  readonly answers: RationalMatrix;
  /** The accessible label of cell (row, column), 0-based. */
  readonly label: (row: number, column: number) => string;
  readonly after?: Gate;
}

/** A grid of typed cells whose answers are `answers`. */
export function gridPart(spec: GridSpec): GridPart {
  const cells = spec.answers.map((row, i) =>
    row.map((answer, j) => ({ label: spec.label(i, j), answer })),
  );
  return {
    kind: 'grid',
    id: spec.id,
    prompt: spec.prompt,
    lhsTex: spec.lhsTex,
    rowLabels: spec.rowLabels ?? [],
    columnLabels: spec.columnLabels ?? [],
    cells,
    answerTex: `${spec.lhsTex} ${matrixTex(spec.answers)}`,
    ...(spec.after ? { after: spec.after } : {}),
  };
}

/** Labels "Q(t) x", "Q(t) y" for a 1×2 row named `name`. */
export const xyLabel =
  (name: string) =>
  (_row: number, column: number): string =>
    `${name} ${column === 0 ? 'x' : 'y'}`;

/** Labels "P12 x" for rows named by `names`. */
export const pointLabels =
  (names: readonly string[]) =>
  (row: number, column: number): string =>
    `${names[row] ?? `row ${row + 1}`} ${column === 0 ? 'x' : 'y'}`;

/** Labels "M row 2 column 3". */
export const matrixLabel =
  (name: string, firstColumn = 0) =>
  (row: number, column: number): string =>
    `${name} row ${row + 1} column ${column + firstColumn + 1}`;

/** A choice part as its kind builds it: everything but the tag. */
export type ChoiceSpec = Omit<ChoicePart, 'kind'>;

export function choicePart(spec: ChoiceSpec): ChoicePart {
  return { kind: 'choice', ...spec };
}

/** The answers of all parts side by side, for `data-matrix="answer"`. */
export function answerTexOf(parts: readonly Part[]): string {
  return parts.map((part) => part.answerTex).join(' \\qquad ');
}

/** A single-row matrix. */
export const row = (values: readonly Rational[]): RationalMatrix => [values];
