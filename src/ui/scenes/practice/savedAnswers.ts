/**
 * What a student has typed, chosen or dragged in one exercise, as the tab keeps it
 * (SceneContext.answers: sessionStorage in the app, nothing in the embed), so a reload or a
 * step away and back finds every entry as it was left — and whether it had been checked and
 * its solution opened. Stored text is input like a URL: whatever does not fit the exercise's
 * parts is dropped, and reading never throws.
 */
import type { Exercise, KindId, PartResponse } from '../../../practice';
import { MAX_ENTRY_LENGTH } from '../../../practice';
import type { GeometryVector, Vec2 } from '../../../math';
import type { AnswerMemory } from '../../kit/scene';

export interface SavedAnswers {
  /** Typed cells by grid part id, rows × columns, as typed. */
  readonly cells: Readonly<Record<string, readonly (readonly string[])[]>>;
  /** Chosen option ids by choice part id. */
  readonly chosen: Readonly<Record<string, readonly string[]>>;
  /** The matching part's handles where the student left them. */
  readonly geometry?: GeometryVector;
  /** Check had been pressed (the marks are shown again, counting nothing). */
  readonly checked: boolean;
  /** The worked solution was open. */
  readonly solution: boolean;
}

export const NO_ANSWERS: SavedAnswers = Object.freeze({
  cells: {},
  chosen: {},
  checked: false,
  solution: false,
});

/** The memory's key for one exercise: the same exercise alone or in a set shares it. */
export const answersKey = (kind: KindId, seed: number): string => `practice:${kind}:${seed}`;

/** Nothing typed, chosen or moved, and nothing opened: no need to keep an entry. */
export function isEmpty(saved: SavedAnswers): boolean {
  return (
    !saved.checked &&
    !saved.solution &&
    saved.geometry === undefined &&
    Object.values(saved.cells).every((rows) => rows.every((row) => row.every((c) => c === ''))) &&
    Object.values(saved.chosen).every((ids) => ids.length === 0)
  );
}

export function serializeAnswers(saved: SavedAnswers): string {
  return isEmpty(saved) ? '' : JSON.stringify({ v: 1, ...saved });
}

const isRecord = (v: unknown): v is Record<string, unknown> =>
  typeof v === 'object' && v !== null && !Array.isArray(v);

/** A grid's cells as stored, cut to the part's shape; undefined if it is not text in rows. */
function readCells(value: unknown, rows: number, columns: number): string[][] | undefined {
  if (!Array.isArray(value)) return undefined;
  const out: string[][] = [];
  for (let i = 0; i < rows; i++) {
    const row: unknown = value[i];
    const cells: string[] = [];
    for (let j = 0; j < columns; j++) {
      const cell: unknown = Array.isArray(row) ? row[j] : undefined;
      // Longer than any answer can be: the checker refuses it anyway, so it is not kept.
      cells.push(typeof cell === 'string' && cell.length <= MAX_ENTRY_LENGTH ? cell : '');
    }
    out.push(cells);
  }
  return out;
}

function readGeometry(value: unknown): GeometryVector | undefined {
  if (!Array.isArray(value) || value.length !== 4) return undefined;
  const rows: Vec2[] = [];
  for (const row of value as unknown[]) {
    if (!Array.isArray(row) || row.length !== 2) return undefined;
    const [x, y] = row as unknown[];
    if (typeof x !== 'number' || typeof y !== 'number') return undefined;
    if (!Number.isFinite(x) || !Number.isFinite(y) || Math.abs(x) > 1e6 || Math.abs(y) > 1e6)
      return undefined;
    rows.push([x, y]);
  }
  return rows as unknown as GeometryVector;
}

/** The stored entry of `exercise` (the text the memory returned, '' when none), never throwing. */
export function parseAnswers(raw: string, exercise: Exercise): SavedAnswers {
  let parsed: unknown;
  try {
    parsed = raw ? JSON.parse(raw) : undefined;
  } catch {
    return NO_ANSWERS;
  }
  if (!isRecord(parsed) || parsed.v !== 1) return NO_ANSWERS;
  const cellsIn = isRecord(parsed.cells) ? parsed.cells : {};
  const chosenIn = isRecord(parsed.chosen) ? parsed.chosen : {};
  const cells: Record<string, string[][]> = {};
  const chosen: Record<string, string[]> = {};
  let geometry: GeometryVector | undefined;
  for (const part of exercise.parts) {
    if (part.kind === 'grid') {
      const value = Object.hasOwn(cellsIn, part.id) ? cellsIn[part.id] : undefined;
      const read = readCells(value, part.cells.length, part.cells[0]?.length ?? 0);
      if (read) cells[part.id] = read;
    } else if (part.kind === 'choice') {
      const value = Object.hasOwn(chosenIn, part.id) ? chosenIn[part.id] : undefined;
      const known = new Set(part.options.map((o) => o.id));
      if (Array.isArray(value))
        chosen[part.id] = [...new Set(value)].filter(
          (id): id is string => typeof id === 'string' && known.has(id),
        );
    } else {
      geometry = readGeometry(parsed.geometry);
    }
  }
  return {
    cells,
    chosen,
    ...(geometry ? { geometry } : {}),
    checked: parsed.checked === true,
    solution: parsed.solution === true,
  };
}

export interface AnswerKeeper {
  /** What is kept now (NO_ANSWERS where there is no memory). */
  get(): SavedAnswers;
  /** Keeps what each part holds now; a part not given (a gated one not open) keeps its last. */
  keep(responses: Iterable<readonly [string, PartResponse | undefined]>): void;
  /** Keeps whether the exercise was checked and its solution is open. */
  mark(flags: Partial<Pick<SavedAnswers, 'checked' | 'solution'>>): void;
}

/** One exercise's entries in the tab's memory, written as they change; nothing without one. */
export function createAnswerKeeper(
  memory: AnswerMemory | undefined,
  exercise: Exercise,
): AnswerKeeper {
  const key = answersKey(exercise.kind, exercise.seed);
  let saved = memory ? parseAnswers(memory.recall(key), exercise) : NO_ANSWERS;
  const write = (): void => memory?.remember(key, serializeAnswers(saved));
  return {
    get: () => saved,
    keep(responses) {
      const cells: Record<string, readonly (readonly string[])[]> = { ...saved.cells };
      const chosen: Record<string, readonly string[]> = { ...saved.chosen };
      let geometry = saved.geometry;
      for (const [id, r] of responses) {
        if (r?.kind === 'grid') cells[id] = r.cells;
        else if (r?.kind === 'match') geometry = r.geometry;
        else chosen[id] = r?.kind === 'choice' ? r.chosen : [];
      }
      saved = { ...saved, cells, chosen, ...(geometry ? { geometry } : {}) };
      write();
    },
    mark(flags) {
      saved = { ...saved, ...flags };
      write();
    },
  };
}
