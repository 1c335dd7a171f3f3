import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { columnCount, entry, identity, multiply, transpose } from '../../src/math';
import { freezeMatrix } from '../../src/math/matrix.js';
import type { Matrix } from '../../src/math';
import { RUNS, coordinate, expectMatrixClose, tryToMutate, writable } from './support';

describe('number matrices, row-major m[row][col]', () => {
  it('multiplies an n×k by a k×m matrix', () => {
    const a = [
      [1, 2, 3],
      [4, 5, 6],
    ];
    const b = [
      [1, 0],
      [0, 1],
      [1, 1],
    ];
    expect(multiply(a, b)).toEqual([
      [4, 5],
      [10, 11],
    ]);
  });

  it('multiplies T (a row) by C (4 rows) into Q (a row)', () => {
    expect(multiply([[8, 4, 2, 1]], [[1], [0], [0], [0]])).toEqual([[8]]);
  });

  it('refuses mismatched or ragged shapes', () => {
    expect(() => multiply([[1, 2]], [[1, 2]])).toThrow(RangeError);
    expect(() => multiply([[1, 2], [3]], [[1], [2]])).toThrow(RangeError);
    expect(() => columnCount([[1], [2, 3]])).toThrow(RangeError);
    expect(columnCount([])).toBe(0);
  });

  it('transposes and builds the identity', () => {
    expect(
      transpose([
        [1, 2, 3],
        [4, 5, 6],
      ]),
    ).toEqual([
      [1, 4],
      [2, 5],
      [3, 6],
    ]);
    expect(identity(2)).toEqual([
      [1, 0],
      [0, 1],
    ]);
  });

  it('names missing entries instead of returning undefined', () => {
    expect(entry([[1, 2]], 0, 1)).toBe(2);
    expect(() => entry([[1, 2]], 1, 0)).toThrow(RangeError);
  });

  it('has the identity as a neutral element on both sides', () => {
    const square = fc.array(fc.array(coordinate, { minLength: 3, maxLength: 3 }), {
      minLength: 3,
      maxLength: 3,
    });
    fc.assert(
      fc.property(square, (m) => {
        expectMatrixClose(multiply(identity(3), m), m, 1, 0); // exactly
        expectMatrixClose(multiply(m, identity(3)), m, 1, 0);
        expect(transpose(transpose(m))).toEqual(m);
      }),
      RUNS,
    );
  });

  it('returns fresh matrices, and frozen copies refuse mutation', () => {
    const m: Matrix = [[1, 2]];
    const product = multiply(m, identity(2));
    expect(product).not.toBe(m);
    const frozen = freezeMatrix(m);
    tryToMutate(() => {
      (writable(frozen)[0] ?? [])[0] = 99;
    });
    expect(frozen).toEqual([[1, 2]]);
    expect(Object.isFrozen(frozen[0])).toBe(true);
  });
});
