import { describe, expect, it } from 'vitest';
import {
  constraint,
  constraintName,
  constraintRow,
  equalsExact,
  hermiteBasis,
  invertExact,
} from '../../src/math';
import {
  SLIDE_TANGENT_CLAIM,
  SLIDE_TANGENT_ROW,
  slideHermiteConstraintMatrix,
} from '../../src/math/slideErrata';
import { asStrings } from './support';

describe("the slide's row for Q'(0) (ERRATA 1)", () => {
  it("is [0 0 1 1], T(0) + T'(0), where Q'(0)'s row is T'(0) = [0 0 1 0]", () => {
    expect(SLIDE_TANGENT_ROW.map(String)).toEqual(['0', '0', '1', '1']);
    expect(constraintName(SLIDE_TANGENT_CLAIM)).toBe("Q'(0)");
    expect(constraintRow(SLIDE_TANGENT_CLAIM).map(String)).toEqual(['0', '0', '1', '0']);
    const sum = constraintRow(constraint(0, 0)).map((x, i) =>
      x.add(constraintRow(constraint(1, 0))[i]!),
    );
    expect(sum.every((x, i) => x.equals(SLIDE_TANGENT_ROW[i]!))).toBe(true);
  });

  it('collects the matrix ERRATA quotes: [[0,0,0,1],[1,1,1,1],[0,0,1,1],[3,2,1,0]]', () => {
    expect(asStrings(slideHermiteConstraintMatrix())).toEqual([
      ['0', '0', '0', '1'],
      ['1', '1', '1', '1'],
      ['0', '0', '1', '1'],
      ['3', '2', '1', '0'],
    ]);
  });

  it('inverts to a matrix that is not M_h (rationalMatrix.test.ts checks which one)', () => {
    const inverse = invertExact(slideHermiteConstraintMatrix());
    expect(inverse.kind).toBe('inverse');
    if (inverse.kind !== 'inverse') return;
    expect(equalsExact(inverse.inverse, hermiteBasis())).toBe(false);
  });
});
