import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  Rational,
  acceleration,
  basisFromConstraints,
  constraint,
  constraintMatrix,
  constraintName,
  constraintRow,
  equalsExact,
  evaluate,
  identityExact,
  multiplyExact,
  velocity,
} from '../../src/math';
import type { Constraint, DerivativeOrder } from '../../src/math';
import { RUNS, asStrings, coordinate, exactRows, smallRational } from './support';

const third = Rational.of(1, 3);
const row = (c: Constraint) => constraintRow(c).map(String);

describe('constraints as rows of the constraint matrix A', () => {
  it('writes Q(t) as T(t) = [t^3 t^2 t 1]', () => {
    expect(row(constraint(0, 0))).toEqual(['0', '0', '0', '1']);
    expect(row(constraint(0, 1))).toEqual(['1', '1', '1', '1']);
    expect(row(constraint(0, third))).toEqual(['1/27', '1/9', '1/3', '1']);
  });

  it("writes Q'(t) as T'(t) = [3t^2 2t 1 0] — so Q'(0) is [0 0 1 0] (ERRATA item 1)", () => {
    expect(row(constraint(1, 0))).toEqual(['0', '0', '1', '0']);
    expect(row(constraint(1, 1))).toEqual(['3', '2', '1', '0']);
  });

  it("writes Q''(t) as T''(t) = [6t 2 0 0]", () => {
    expect(row(constraint(2, third))).toEqual(['2', '2', '0', '0']);
    expect(row(constraint(2, -1))).toEqual(['-6', '2', '0', '0']);
  });

  it('takes integer t as a number and anything else as a Rational', () => {
    expect(() => constraint(0, 0.5)).toThrow(RangeError);
    expect(() => constraint(3 as DerivativeOrder, 0)).toThrow(RangeError);
    expect(Object.isFrozen(constraint(0, 0))).toBe(true);
  });

  it('names constraints as the lecture writes them', () => {
    // (Reading a name back is URL state, the constraints scene's parseSlotToken.)
    expect(constraintName(constraint(0, 0))).toBe('Q(0)');
    expect(constraintName(constraint(1, 1))).toBe("Q'(1)");
    expect(constraintName(constraint(2, third))).toBe("Q''(1/3)");
  });

  it('stacks rows into A, one per constraint', () => {
    const a = constraintMatrix([constraint(0, 0), constraint(1, 0)]);
    expect(asStrings(a)).toEqual([
      ['0', '0', '0', '1'],
      ['0', '0', '1', '0'],
    ]);
  });

  it('row · C is the constrained value of Q = T·C (value, velocity, acceleration)', () => {
    const cubic = fc.array(fc.tuple(coordinate, coordinate), { minLength: 4, maxLength: 4 });
    fc.assert(
      fc.property(cubic, fc.constantFrom(0, 1, 2), smallRational, (c, k, t) => {
        const weights = constraintRow(constraint(k as DerivativeOrder, t)).map((x) => x.toNumber());
        const byRow = [0, 1].map((j) => weights.reduce((s, w, i) => s + w * (c[i]?.[j] ?? 0), 0));
        const evaluator = [evaluate, velocity, acceleration][k] ?? evaluate;
        const expected = evaluator(c, t.toNumber());
        const size =
          Math.max(1, ...c.flat().map(Math.abs)) * Math.max(1, Math.abs(t.toNumber())) ** 3;
        byRow.forEach((x, j) => expect(Math.abs(x - (expected[j] ?? 0))).toBeLessThan(1e-9 * size));
      }),
      RUNS,
    );
  });
});

describe('basisFromConstraints: M = A^-1', () => {
  it('needs exactly four constraints', () => {
    expect(() => basisFromConstraints([constraint(0, 0)])).toThrow(RangeError);
  });

  it('derives the interpolating basis from Q(0), Q(1/3), Q(2/3), Q(1), with entries like 9/2 and -27/2', () => {
    const constraints = [
      constraint(0, 0),
      constraint(0, third),
      constraint(0, Rational.of(2, 3)),
      constraint(0, 1),
    ];
    const result = basisFromConstraints(constraints);
    expect(result.kind).toBe('inverse');
    if (result.kind !== 'inverse') return;
    expect(asStrings(result.inverse)).toEqual(
      asStrings(
        exactRows([
          ['-9/2', '27/2', '-27/2', '9/2'],
          ['9', '-45/2', '18', '-9/2'],
          ['-11/2', '9', '-9/2', '1'],
          ['1', '0', '0', '0'],
        ]),
      ),
    );
    const product = multiplyExact(constraintMatrix(constraints), result.inverse);
    expect(equalsExact(product, identityExact(4))).toBe(true);
  });

  it("explains Q'(0) asked twice: the second is the first again", () => {
    const result = basisFromConstraints([
      constraint(0, 0),
      constraint(0, 1),
      constraint(1, 0),
      constraint(1, 0),
    ]);
    expect(result).toMatchObject({
      kind: 'singular',
      rank: 3,
      dependent: [{ row: 3, combination: [{ row: 2, coefficient: Rational.ONE }] }],
    });
  });

  it("explains three second derivatives: Q''(1) = 2·Q''(1/2) - Q''(0)", () => {
    const result = basisFromConstraints([
      constraint(2, 0),
      constraint(2, Rational.of(1, 2)),
      constraint(2, 1),
      constraint(0, 0),
    ]);
    expect(result.kind).toBe('singular');
    if (result.kind !== 'singular') return;
    expect(result.rank).toBe(3);
    expect(result.dependent).toHaveLength(1);
    expect(result.dependent[0]?.row).toBe(2);
    expect(result.dependent[0]?.combination.map((t) => [t.row, t.coefficient.toString()])).toEqual([
      [0, '-1'],
      [1, '2'],
    ]);
  });

  it('never throws or yields NaN for any four constraints', () => {
    const anyConstraint = fc
      .tuple(fc.constantFrom<DerivativeOrder>(0, 1, 2), smallRational)
      .map(([k, t]) => constraint(k, t));
    fc.assert(
      fc.property(fc.array(anyConstraint, { minLength: 4, maxLength: 4 }), (cs) => {
        const result = basisFromConstraints(cs);
        if (result.kind === 'inverse') {
          const product = multiplyExact(constraintMatrix(cs), result.inverse);
          expect(equalsExact(product, identityExact(4))).toBe(true);
        } else {
          expect(result.rank).toBeLessThan(4);
          expect(result.dependent.length).toBe(4 - result.rank);
        }
      }),
      RUNS,
    );
  });
});
