/**
 * The practice scene's pure pieces: the typed answers a tab keeps (read back as untrusted
 * input, cut to the exercise's parts), the progress store over storage that may hold garbage
 * or throw, and the TeX lists that wrap between their items.
 */
import { describe, expect, it } from 'vitest';
import {
  PROGRESS_STORAGE_KEY,
  emptyProgress,
  generateExercise,
  recordSolutionShown,
  serializeProgress,
} from '../../src/practice';
import type { ProgressStorage } from '../../src/ui/scenes/practice/progressStore';
import { NOTES, createProgressStore } from '../../src/ui/scenes/practice/progressStore';
import {
  NO_ANSWERS,
  answersKey,
  createAnswerKeeper,
  parseAnswers,
  serializeAnswers,
} from '../../src/ui/scenes/practice/savedAnswers';
import { wrappableTex, wrappingLines } from '../../src/ui/scenes/practice/wrapTex';

/** A Storage in memory; `fail` makes reading, writing or reaching it throw. */
function fakeStorage(
  initial: Record<string, string> = {},
  fail: { get?: boolean; set?: boolean } = {},
) {
  const data = new Map(Object.entries(initial));
  const storage: ProgressStorage = {
    getItem: (k) => {
      if (fail.get) throw new Error('SecurityError');
      return data.get(k) ?? null;
    },
    setItem: (k, v) => {
      if (fail.set) throw new Error('QuotaExceededError');
      data.set(k, v);
    },
    removeItem: (k) => void data.delete(k),
  };
  return { storage, data };
}

describe('the typed answers a tab keeps', () => {
  const exercise = generateExercise('basis-matrix', 7);

  it('round-trips what was typed, chosen, checked and opened', () => {
    const saved = {
      cells: {
        A: [
          ['27/64', '9/16', '0.75', '1'],
          ['0', '0', '1', '0'],
          ['', '', '', ''],
          ['3', '2', '0', 'x'],
        ],
      },
      chosen: { cubic: ['cubic'] },
      checked: true,
      solution: true,
    };
    const back = parseAnswers(serializeAnswers(saved), exercise);
    expect(back).toEqual(saved);
    expect(answersKey('basis-matrix', 7)).toBe('practice:basis-matrix:7');
  });

  it('keeps nothing for an exercise nothing was done in', () => {
    expect(serializeAnswers(NO_ANSWERS)).toBe('');
    expect(serializeAnswers({ ...NO_ANSWERS, cells: { Q: [['', '']] } })).toBe('');
    expect(parseAnswers('', exercise)).toEqual(NO_ANSWERS);
  });

  it('reads garbage as nothing, and cuts what is stored to the parts the exercise has', () => {
    for (const raw of ['{', 'null', '[1]', '{"v":2,"checked":true}', '"x"', '{"v":1,"cells":7}']) {
      const r = parseAnswers(raw, exercise);
      expect(r.checked, raw).toBe(false);
      expect(r.cells, raw).toEqual({});
    }
    const odd = JSON.stringify({
      v: 1,
      cells: {
        A: [['1', 2, null, 'y'.repeat(41)], 'not a row'],
        nope: [['1']],
        hasOwnProperty: [['1']],
      },
      chosen: { cubic: ['cubic', 'cubic', 'evil', 3] },
      geometry: [
        [0, 0],
        [1, 1],
        [2, 2],
        [3, Infinity],
      ],
      checked: 'yes',
    });
    const r = parseAnswers(odd, exercise);
    expect(r.cells).toEqual({
      A: [
        ['1', '', '', ''],
        ['', '', '', ''],
        ['', '', '', ''],
        ['', '', '', ''],
      ],
    });
    expect(r.chosen).toEqual({ cubic: ['cubic'] });
    expect(r.checked).toBe(false);
    expect(r.geometry).toBeUndefined();
  });

  it('keeps a matching exercise’s handles where they were left', () => {
    const matching = generateExercise('matching', 7);
    const g = [
      [0, 0],
      [1.5, 3],
      [4, 3],
      [5, -0.25],
    ];
    const back = parseAnswers(serializeAnswers({ ...NO_ANSWERS, geometry: g as never }), matching);
    expect(back.geometry).toEqual(g);
    const bad = parseAnswers(
      JSON.stringify({
        v: 1,
        geometry: [
          [0, 0],
          [1, 'x'],
          [2, 2],
          [3, 3],
        ],
      }),
      matching,
    );
    expect(bad.geometry).toBeUndefined();
  });
});

describe('the answer keeper', () => {
  it('writes each change into the memory, keeping a gated part not open now', () => {
    const exercise = generateExercise('basis-matrix', 7);
    const memory = new Map<string, string>();
    const store = {
      recall: (k: string) => memory.get(k) ?? '',
      remember: (k: string, v: string) => void (v ? memory.set(k, v) : memory.delete(k)),
    };
    const keeper = createAnswerKeeper(store, exercise);
    const m = [['0'], ['0'], ['1'], ['-3/4']];
    keeper.keep([['M', { kind: 'grid', cells: m }]]);
    keeper.keep([
      ['A', { kind: 'grid', cells: [['1', '', '', '']] }],
      ['cubic', undefined],
    ]);
    keeper.mark({ checked: true });
    const again = createAnswerKeeper(store, exercise).get();
    expect(again.cells.M).toEqual(m);
    expect(again.cells.A?.[0]).toEqual(['1', '', '', '']);
    expect(again.chosen.cubic).toEqual([]);
    expect(again.checked).toBe(true);
    // Without a memory (the embed) nothing is kept and nothing throws.
    const none = createAnswerKeeper(undefined, exercise);
    none.keep([['M', { kind: 'grid', cells: m }]]);
    expect(none.get().cells.M).toEqual(m);
  });
});

describe('the progress store', () => {
  const solved = recordSolutionShown(emptyProgress(), generateExercise('hermite-point', 7));

  it('keeps the record in storage and reads it back in the next visit', () => {
    const { storage, data } = fakeStorage();
    const store = createProgressStore(() => storage);
    expect(store.note()).toBeUndefined();
    store.set(solved);
    expect(data.get(PROGRESS_STORAGE_KEY)).toBe(serializeProgress(solved));
    const again = createProgressStore(() => storage);
    expect(again.get().kinds['hermite-point'].attempted).toBe(1);
    again.forget();
    expect(data.has(PROGRESS_STORAGE_KEY)).toBe(false);
    expect(again.get().kinds['hermite-point'].attempted).toBe(0);
  });

  it('drops an unreadable record with a polite note, and starts afresh', () => {
    for (const raw of ['{', '<script>x</script>', '{"version":99}', 'null', 'x'.repeat(200_000)]) {
      const { storage, data } = fakeStorage({ [PROGRESS_STORAGE_KEY]: raw });
      const store = createProgressStore(() => storage);
      expect(store.note(), raw.slice(0, 20)).toBe(NOTES.unreadable);
      expect(store.get()).toEqual(emptyProgress());
      expect(data.has(PROGRESS_STORAGE_KEY)).toBe(false);
    }
  });

  it('counts for the visit where storage throws or is full, and says so', () => {
    const blocked = createProgressStore(() => {
      throw new Error('SecurityError');
    });
    expect(blocked.note()).toBe(NOTES.blocked);
    blocked.set(solved);
    expect(blocked.get()).toBe(solved);

    const { storage } = fakeStorage({}, { set: true });
    const full = createProgressStore(() => storage);
    expect(full.note()).toBeUndefined();
    full.set(solved);
    expect(full.get()).toBe(solved);
    expect(full.note()).toBe(NOTES.unsaved);

    const unreadable = createProgressStore(() => fakeStorage({}, { get: true }).storage);
    expect(unreadable.note()).toBe(NOTES.blocked);
  });

  it('keeps nothing in an embedded figure, and says why', () => {
    const store = createProgressStore(undefined);
    expect(store.note()).toBe(NOTES.embedded);
    store.set(solved);
    expect(store.get()).toBe(solved);
  });
});

describe('TeX lists that wrap between their items', () => {
  it('groups each item and allows a break after each top-level separator', () => {
    expect(wrappableTex("\\mathbf{Q}(0) = G_1,\\quad \\mathbf{Q}'(1) = G_2")).toBe(
      "\\displaystyle {\\mathbf{Q}(0) = G_1},\\quad\\allowbreak {\\mathbf{Q}'(1) = G_2}",
    );
    expect(wrappableTex('A = x \\qquad B = y')).toBe(
      '\\displaystyle {A = x} \\qquad\\allowbreak {B = y}',
    );
  });
  it('leaves separators inside braces, environments and \\left…\\right alone', () => {
    const inside =
      '\\begin{bmatrix}a,\\quad b\\end{bmatrix} = \\left(x,\\quad y\\right) = {p,\\quad q}';
    expect(wrappableTex(inside)).toBeUndefined();
    expect(wrappableTex('x \\rightarrow y,\\quad z')).toBe(
      '\\displaystyle {x \\rightarrow y},\\quad\\allowbreak {z}',
    );
  });
});

describe('a wide step of a worked solution as lines that wrap', () => {
  it('makes each row of an aligned block a line, without its alignment marks', () => {
    const tex =
      '\\begin{aligned}\\mathbf{Q}(\\tfrac{1}{2}) &= \\tfrac{1}{2}\\,P_1 + \\tfrac{1}{8}\\,R_1 \\\\ &= (\\tfrac{5}{2},\\ \\tfrac{21}{8})\\end{aligned}';
    expect(wrappingLines(tex)).toEqual([
      '\\displaystyle \\mathbf{Q}(\\tfrac{1}{2}) = \\tfrac{1}{2}\\,P_1 + \\tfrac{1}{8}\\,R_1',
      '\\displaystyle = (\\tfrac{5}{2},\\ \\tfrac{21}{8})',
    ]);
  });
  it('keeps a matrix’s & and \\\\ inside its environment, and one formula as one line', () => {
    const product =
      '\\mathbf{T}\\cdot\\mathbf{M}_h = \\begin{bmatrix}1 & 0 \\\\ 0 & 1\\end{bmatrix} = \\begin{bmatrix}a & b\\end{bmatrix}';
    expect(wrappingLines(product)).toEqual([`\\displaystyle ${product}`]);
    const rows =
      '\\begin{aligned}x &= \\begin{bmatrix}1 & 2 \\\\ 3 & 4\\end{bmatrix} \\\\ y &= 0\\end{aligned}';
    expect(wrappingLines(rows)).toEqual([
      '\\displaystyle x = \\begin{bmatrix}1 & 2 \\\\ 3 & 4\\end{bmatrix}',
      '\\displaystyle y = 0',
    ]);
  });
  it('lets a list in a row wrap between its items too', () => {
    expect(wrappingLines('P_4 = (6,\\ 3),\\quad P_5 = (7,\\ 2)')).toEqual([
      '\\displaystyle {P_4 = (6,\\ 3)},\\quad\\allowbreak {P_5 = (7,\\ 2)}',
    ]);
  });
});
