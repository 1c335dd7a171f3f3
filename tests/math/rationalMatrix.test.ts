import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  Rational,
  equalsExact,
  identityExact,
  invertExact,
  multiplyExact,
  rationalMatrix,
  toNumbers,
} from '../../src/math';
import type { InversionResult, RationalMatrix } from '../../src/math';
import { RUNS, asStrings, exactRows } from './support';

const SLIDE_CONSTRAINT_MATRIX = rationalMatrix([
  [0, 0, 0, 1],
  [1, 1, 1, 1],
  [0, 0, 1, 1],
  [3, 2, 1, 0],
]);

function inverseOf(result: InversionResult): RationalMatrix {
  if (result.kind !== 'inverse') throw new Error('expected an inverse');
  return result.inverse;
}

/** Σ coefficient·A[row] for a dependency, exactly. */
function combine(a: RationalMatrix, terms: readonly { row: number; coefficient: Rational }[]) {
  return (a[0] ?? []).map((_, j) =>
    terms.reduce(
      (sum, term) => sum.add(term.coefficient.mul(a[term.row]?.[j] ?? Rational.ZERO)),
      Rational.ZERO,
    ),
  );
}

const integerMatrix = (n: number, range: number) =>
  fc
    .array(fc.array(fc.integer({ min: -range, max: range }), { minLength: n, maxLength: n }), {
      minLength: n,
      maxLength: n,
    })
    .map(rationalMatrix);

describe('exact matrices', () => {
  it('are built from integers, bigints or rationals', () => {
    expect(asStrings(rationalMatrix([[1, 2n, Rational.of(1, 2)]]))).toEqual([['1', '2', '1/2']]);
    expect(() => rationalMatrix([[1.5]])).toThrow(RangeError);
    expect(() => rationalMatrix([[1, 2], [3]])).toThrow(RangeError);
  });

  it('multiply exactly, and equal entry by entry', () => {
    const half = exactRows([
      ['1/2', '0'],
      ['0', '1/3'],
    ]);
    expect(asStrings(multiplyExact(half, half))).toEqual([
      ['1/4', '0'],
      ['0', '1/9'],
    ]);
    expect(equalsExact(multiplyExact(half, identityExact(2)), half)).toBe(true);
    expect(equalsExact(half, identityExact(2))).toBe(false);
    expect(equalsExact(half, identityExact(3))).toBe(false);
    expect(equalsExact([[Rational.ONE]], [[Rational.ONE, Rational.ONE]])).toBe(false);
    expect(() => multiplyExact(half, identityExact(3))).toThrow(RangeError);
  });

  it('refuse plain numbers where they work exactly, naming rationalMatrix', () => {
    const numbers = [
      [1, 0],
      [0, 1],
    ] as unknown as RationalMatrix;
    expect(() => invertExact(numbers)).toThrow(
      /invertExact works exactly: entry \(1, 1\) is number 1/,
    );
    expect(() => multiplyExact(identityExact(2), numbers)).toThrow(/rationalMatrix/);
    expect(() => multiplyExact(identityExact(2), numbers)).toThrow(TypeError);
  });

  it('convert to numbers for the hot path', () => {
    expect(toNumbers(exactRows([['1/4', '-3/2']]))).toEqual([[0.25, -1.5]]);
  });
});

describe('invertExact (Gauss-Jordan over the rationals)', () => {
  it('inverts the slide mistaken constraint matrix to the ERRATA item 1 result, not M_h', () => {
    expect(asStrings(inverseOf(invertExact(SLIDE_CONSTRAINT_MATRIX)))).toEqual(
      asStrings(
        rationalMatrix([
          [1, -2, 1, 1],
          [-1, 3, -2, -1],
          [-1, 0, 1, 0],
          [1, 0, 0, 0],
        ]),
      ),
    );
  });

  it('records every row operation with the augmented matrix [A | I] after it', () => {
    const result = invertExact(SLIDE_CONSTRAINT_MATRIX);
    expect(result.steps.length).toBeGreaterThan(0);
    expect(result.steps[0]?.operation).toEqual({ kind: 'swap', rows: [0, 1] }); // A[0][0] = 0
    for (const step of result.steps) {
      expect(step.augmented).toHaveLength(4);
      for (const row of step.augmented) expect(row).toHaveLength(8);
    }
    const last = result.steps.at(-1)?.augmented ?? [];
    expect(
      equalsExact(
        last.map((row) => row.slice(0, 4)),
        identityExact(4),
      ),
    ).toBe(true);
    expect(
      equalsExact(
        last.map((row) => row.slice(4)),
        inverseOf(result),
      ),
    ).toBe(true);
    const kinds = new Set(result.steps.map((step) => step.operation.kind));
    expect(kinds).toEqual(new Set(['swap', 'scale', 'eliminate']));
    const scaled = invertExact(exactRows([[2]]));
    expect(scaled.steps.map((step) => step.operation)).toEqual([
      { kind: 'scale', row: 0, factor: Rational.of(1, 2) },
    ]);
  });

  it('replays: applying the recorded operations to [A | I] reproduces each snapshot', () => {
    const result = invertExact(SLIDE_CONSTRAINT_MATRIX);
    let state: Rational[][] = SLIDE_CONSTRAINT_MATRIX.map((row, i) => [
      ...row,
      ...identityExact(4)[i]!,
    ]);
    for (const { operation, augmented } of result.steps) {
      const next = state.map((row) => [...row]);
      if (operation.kind === 'swap') {
        const [i, j] = operation.rows;
        [next[i], next[j]] = [state[j]!, state[i]!];
      } else if (operation.kind === 'scale') {
        next[operation.row] = state[operation.row]!.map((x) => x.mul(operation.factor));
      } else {
        const source = state[operation.source]!;
        next[operation.target] = state[operation.target]!.map((x, j) =>
          x.sub(operation.factor.mul(source[j]!)),
        );
      }
      expect(equalsExact(next, augmented)).toBe(true);
      state = next;
    }
  });

  it('gives A^-1 with A^-1·A = A·A^-1 = I for random invertible integer matrices', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 5 }).chain((n) => integerMatrix(n, 9)),
        (a) => {
          const result = invertExact(a);
          fc.pre(result.kind === 'inverse');
          const inverse = inverseOf(result);
          expect(equalsExact(multiplyExact(inverse, a), identityExact(a.length))).toBe(true);
          expect(equalsExact(multiplyExact(a, inverse), identityExact(a.length))).toBe(true);
        },
      ),
      RUNS,
    );
  });

  it('explains a singular matrix: rank, and each dependent row as a combination of earlier ones', () => {
    fc.assert(
      fc.property(integerMatrix(4, 2), (a) => {
        const result = invertExact(a);
        if (result.kind === 'inverse') return;
        expect(result.rank + result.dependent.length).toBe(4);
        const dependentRows = new Set(result.dependent.map((d) => d.row));
        for (const { row, combination } of result.dependent) {
          for (const term of combination) {
            expect(term.row).toBeLessThan(row);
            expect(dependentRows.has(term.row)).toBe(false);
            expect(term.coefficient.isZero()).toBe(false);
          }
          expect(equalsExact([combine(a, combination)], [a[row] ?? []])).toBe(true);
        }
        for (const step of result.steps) {
          for (const x of step.augmented.flat()) expect(Number.isNaN(x.toNumber())).toBe(false);
        }
      }),
      RUNS,
    );
  });

  it('finds a row built from earlier rows, naming the combination', () => {
    const a = rationalMatrix([
      [1, 2, 0, 0],
      [0, 1, 1, 0],
      [2, 3, -1, 0], // 2·row0 - row1
      [0, 0, 0, 1],
    ]);
    const result = invertExact(a);
    expect(result.kind).toBe('singular');
    if (result.kind !== 'singular') return;
    expect(result.rank).toBe(3);
    expect(result.dependent).toEqual([
      {
        row: 2,
        combination: [
          { row: 0, coefficient: Rational.of(2) },
          { row: 1, coefficient: Rational.of(-1) },
        ],
      },
    ]);
  });

  it('calls a zero row dependent on nothing (the empty combination)', () => {
    const result = invertExact(
      rationalMatrix([
        [0, 0],
        [0, 0],
      ]),
    );
    expect(result).toMatchObject({
      kind: 'singular',
      rank: 0,
      dependent: [
        { row: 0, combination: [] },
        { row: 1, combination: [] },
      ],
      steps: [],
    });
  });

  it('inverts the empty matrix and refuses non-square ones', () => {
    expect(invertExact([])).toMatchObject({ kind: 'inverse', inverse: [] });
    expect(() => invertExact(rationalMatrix([[1, 2]]))).toThrow(RangeError);
  });

  it('does not alter its input', () => {
    const a = rationalMatrix([
      [0, 2],
      [3, 0],
    ]);
    const before = asStrings(a);
    invertExact(a);
    expect(asStrings(a)).toEqual(before);
  });
});
