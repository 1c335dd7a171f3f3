import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Rational, invertExact, multiplyExact, identityExact, equalsExact } from '../../src/math';
import type { RationalMatrix } from '../../src/math';
import { MAX_SEED, checkExercise } from '../../src/practice';
import { RUNS } from '../math/support';
import { answersOf, exercise, rightResponse } from './support';

const seeds = fc.integer({ min: 0, max: MAX_SEED });
const r = (n: number, d = 1) => Rational.of(n, d);

/** T, T', T'' at t written out, not through constraintRow. */
function rowByHand(k: number, t: Rational): Rational[] {
  if (k === 0) return [t.mul(t).mul(t), t.mul(t), t, r(1)];
  if (k === 1) return [r(3).mul(t).mul(t), r(2).mul(t), r(1), r(0)];
  return [r(6).mul(t), r(2), r(0), r(0)];
}

/** det by Laplace expansion along the first row (exact): independent of Gauss-Jordan. */
function det(m: RationalMatrix): Rational {
  if (m.length === 1) return m[0]![0]!;
  return m[0]!.reduce((sum, x, j) => {
    const minor = m.slice(1).map((row) => row.filter((_, k) => k !== j));
    const term = x.mul(det(minor));
    return j % 2 === 0 ? sum.add(term) : sum.sub(term);
  }, r(0));
}

const strings = (m: RationalMatrix) => m.map((row) => row.map((x) => x.toString()));

describe('constraint-row', () => {
  it('seeds 2, 3, 7: T′(1/3), T′(2/3), T″(1) (by hand)', () => {
    expect(answersOf(exercise('constraint-row', 2), 'row')).toEqual([['1/3', '2/3', '1', '0']]); // [3/9, 2/3, 1, 0]
    expect(answersOf(exercise('constraint-row', 3), 'row')).toEqual([['4/3', '4/3', '1', '0']]); // [12/9, 4/3, 1, 0]
    expect(answersOf(exercise('constraint-row', 7), 'row')).toEqual([['6', '2', '0', '0']]);
  });

  it('the row is T, T′ or T″ at t written out (1000 seeds), and the live set holds the constraint', () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const e = exercise('constraint-row', seed);
        if (e.data.kind !== 'constraint-row') throw new Error('kind');
        const { derivative, t } = e.data;
        expect(answersOf(e, 'row')).toEqual([rowByHand(derivative, t).map(String)]);
        const tokens = (e.live.params.c ?? '').split(',');
        const letter = ['v', 'd', 'dd'][derivative];
        expect(tokens).toContain(`${letter}${t.toString()}`);
        // The scene gets a set that determines a cubic.
        const rows = tokens.map((token) => {
          const m = /^(dd|d|v)(.+)$/.exec(token)!;
          return rowByHand(m[1]!.length === 2 ? 2 : m[1] === 'd' ? 1 : 0, Rational.parse(m[2]!)!);
        });
        expect(det(rows).isZero()).toBe(false);
      }),
      RUNS,
    );
  });

  it("points out the slide's slip on Q'(0) (ERRATA 1)", () => {
    for (let seed = 0; seed < 400; seed++) {
      const e = exercise('constraint-row', seed);
      if (e.data.kind !== 'constraint-row') continue;
      const slip = e.solution.steps.some((s) => s.text.includes('The slide prints'));
      expect(slip).toBe(e.data.derivative === 1 && e.data.t.isZero());
    }
  });
});

describe('basis-matrix', () => {
  it('seed 7: Q(3/4), Q′(0), Q″(0), Q″(1/2), column 2 of M (by hand)', () => {
    const e = exercise('basis-matrix', 7);
    expect(answersOf(e, 'A')).toEqual([
      ['27/64', '9/16', '3/4', '1'],
      ['0', '0', '1', '0'],
      ['0', '2', '0', '0'],
      ['3', '2', '0', '0'],
    ]);
    // A·m = e2: row 2 gives m3 = 1, row 3 m2 = 0, row 4 m1 = 0, row 1 3/4 + m4 = 0.
    expect(answersOf(e, 'M')).toEqual([['0'], ['0'], ['1'], ['-3/4']]);
    const cubic = e.parts.find((p) => p.id === 'cubic');
    expect(cubic?.kind === 'choice' && cubic.answer).toEqual(['cubic']);
  });

  it('seed 1: Q′(3/4), Q″(0), Q″(3/4), Q″(1) determine no cubic (no value constraint: column d is 0)', () => {
    const e = exercise('basis-matrix', 1);
    expect(answersOf(e, 'A').map((row) => row[3])).toEqual(['0', '0', '0', '0']);
    const cubic = e.parts.find((p) => p.id === 'cubic');
    expect(cubic?.kind === 'choice' && cubic.answer).toEqual(['none']);
    expect(e.parts.some((p) => p.id === 'M')).toBe(false);
  });

  it('seed 2: column 1 of M for Q(1/3), Q(2/3), Q(1), Q′(2/3) (checked by hand: A·m = e1)', () => {
    expect(answersOf(exercise('basis-matrix', 2), 'M')).toEqual([
      ['-27/2'],
      ['63/2'],
      ['-24'],
      ['6'],
    ]);
  });

  it('A is the constraints’ rows; singular exactly when det A = 0; M·A = I (1000 seeds)', () => {
    let singular = 0;
    let whole = 0;
    fc.assert(
      fc.property(seeds, (seed) => {
        const e = exercise('basis-matrix', seed);
        if (e.data.kind !== 'basis-matrix') throw new Error('kind');
        const a = e.data.constraints.map((c) => rowByHand(c.derivative, c.t));
        expect(answersOf(e, 'A')).toEqual(strings(a));
        const isSingular = det(a).isZero();
        expect(e.data.singular).toBe(isSingular);
        const cubic = e.parts.find((p) => p.id === 'cubic');
        expect(cubic?.kind === 'choice' && cubic.answer).toEqual([isSingular ? 'none' : 'cubic']);
        const m = e.parts.find((p) => p.id === 'M');
        if (isSingular) {
          singular++;
          expect(m).toBeUndefined();
          return;
        }
        expect(m?.kind === 'grid' && m.after).toEqual({ part: 'cubic', option: 'cubic' });
        // The inverse is unique: check the asked column (or all of M) against A·M = I.
        const inverse = invertExact(a);
        if (inverse.kind !== 'inverse') throw new Error('det and inversion disagree');
        expect(equalsExact(multiplyExact(inverse.inverse, a), identityExact(4))).toBe(true);
        const column = e.data.column;
        if (column === undefined) whole++;
        const expected =
          column === undefined ? inverse.inverse : inverse.inverse.map((row) => [row[column]!]);
        expect(answersOf(e, 'M')).toEqual(strings(expected));
      }),
      RUNS,
    );
    // Both kinds of set, and both kinds of question, come up.
    expect(singular).toBeGreaterThan(200);
    expect(singular).toBeLessThan(500);
    expect(whole).toBeGreaterThan(50);
  });

  it('opens M only once "a cubic" is answered right', () => {
    const e = exercise('basis-matrix', 7);
    const right = rightResponse(e);
    expect(checkExercise(e, {}).open).toEqual(['A', 'cubic']);
    expect(
      checkExercise(e, { ...right, cubic: { kind: 'choice', chosen: ['none'] } }).open,
    ).toEqual(['A', 'cubic']);
    expect(checkExercise(e, { ...right, M: undefined }).open).toEqual(['A', 'cubic', 'M']);
    expect(checkExercise(e, { ...right, M: undefined }).solved).toBe(false);
    expect(checkExercise(e, right).solved).toBe(true);
  });

  it('explains a singular set by the row that repeats the others', () => {
    const e = exercise('basis-matrix', 1);
    const texts = e.solution.steps.map((s) => s.text).join(' ');
    expect(texts).toContain('rank 3');
    expect(texts).toContain('nothing fixes $d$');
    expect(texts).toContain('at most two second-derivative constraints can be independent');
  });

  it('names a repeated constraint as such', () => {
    let found = 0;
    for (let seed = 0; seed < 300; seed++) {
      const e = exercise('basis-matrix', seed);
      if (e.data.kind !== 'basis-matrix' || !e.data.singular) continue;
      const cs = e.data.constraints;
      const twice = cs.findIndex(
        (c, i) =>
          i > 0 && cs.slice(0, i).some((d) => d.derivative === c.derivative && d.t.equals(c.t)),
      );
      const text = e.solution.steps[1]!.text;
      if (
        twice >= 0 &&
        /^Constraint \d is constraint \d again: .* twice says nothing new\.$/.test(text)
      )
        found++;
      else if (twice >= 0) throw new Error(`seed ${seed}: ${text}`);
    }
    expect(found).toBeGreaterThan(10);
  });
});
