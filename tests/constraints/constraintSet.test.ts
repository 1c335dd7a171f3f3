import { describe, expect, it } from 'vitest';
import {
  Rational,
  constraint,
  constraintName,
  equalsExact,
  hermiteBasis,
  invertExact,
  rationalMatrix,
} from '../../src/math';
import {
  HERMITE_SLOTS,
  PRESETS,
  combinationText,
  explainSingular,
  invertSlots,
  parseSlotToken,
  parseSlotsParam,
  slot,
  slotsMatrix,
  slotsParam,
} from '../../src/ui/scenes/constraints/constraintSet';
import type { Slots } from '../../src/ui/scenes/constraints/constraintSet';
import { operationText } from '../../src/ui/scenes/constraints/gaussJordan';

const preset = (id: string): Slots => {
  const p = PRESETS.find((x) => x.id === id);
  if (!p) throw new Error(id);
  return p.slots;
};
const strings = (m: readonly (readonly Rational[])[]): string[][] =>
  m.map((row) => row.map((x) => x.toString()));

describe('the constraint matrix of the slots', () => {
  it('is the Hermite A for Q(0), Q(1), Q′(0), Q′(1), and inverts to M_h', () => {
    expect(strings(slotsMatrix(HERMITE_SLOTS))).toEqual([
      ['0', '0', '0', '1'],
      ['1', '1', '1', '1'],
      ['0', '0', '1', '0'],
      ['3', '2', '1', '0'],
    ]);
    const r = invertSlots(HERMITE_SLOTS);
    expect(r.kind).toBe('inverse');
    if (r.kind === 'inverse')
      expect(strings(r.inverse)).toEqual([
        ['2', '-2', '1', '1'],
        ['-3', '3', '-2', '-1'],
        ['0', '0', '1', '0'],
        ['1', '0', '0', '0'],
      ]);
  });

  it("gives the slide's wrong inverse for the slide's row [0 0 1 1] (ERRATA 1)", () => {
    const r = invertSlots(preset('slide'));
    expect(strings(slotsMatrix(preset('slide')))[2]).toEqual(['0', '0', '1', '1']);
    expect(r.kind === 'inverse' && strings(r.inverse)).toEqual([
      ['1', '-2', '1', '1'],
      ['-1', '3', '-2', '-1'],
      ['-1', '0', '1', '0'],
      ['1', '0', '0', '0'],
    ]);
  });

  it("holds the slide's whole constraint matrix, whose inverse is not M_h (ERRATA 1)", () => {
    // Moved from the math core's hermite test: the slide's slip is the scene's to show.
    const slide = slotsMatrix(preset('slide'));
    expect(strings(slide)).toEqual([
      ['0', '0', '0', '1'],
      ['1', '1', '1', '1'],
      ['0', '0', '1', '1'],
      ['3', '2', '1', '0'],
    ]);
    const inverse = invertExact(slide);
    expect(inverse.kind).toBe('inverse');
    if (inverse.kind !== 'inverse') return;
    expect(equalsExact(inverse.inverse, hermiteBasis())).toBe(false);
  });
});

describe('URL tokens', () => {
  it('reads the compact and the written forms', () => {
    expect(parseSlotsParam('v0,v1,d0,d1')).toEqual({ ok: true, slots: HERMITE_SLOTS });
    expect(parseSlotsParam("Q(0),Q(1),Q'(0),Q'(1)")).toEqual({ ok: true, slots: HERMITE_SLOTS });
    expect(parseSlotsParam('Q(0), Q(1), Q′(0), Q′(1)')).toEqual({ ok: true, slots: HERMITE_SLOTS });
    expect(parseSlotToken("Q''(1/4)")).toEqual({ ok: true, slot: slot(2, Rational.of(1, 4)) });
    expect(parseSlotToken('dd0.25')).toEqual({ ok: true, slot: slot(2, Rational.of(1, 4)) });
    expect(parseSlotToken('slide')).toEqual({ ok: true, slot: { kind: 'slide' } });
    // The math core's constraintName, read back (the core's own parser was this one's twin).
    const third = Rational.of(1, 3);
    for (const c of [constraint(0, 0), constraint(1, 1), constraint(2, third)])
      expect(parseSlotToken(constraintName(c))).toEqual({
        ok: true,
        slot: slot(c.derivative, c.t),
      });
    expect(parseSlotToken(" Q''(1/3) ")).toEqual({ ok: true, slot: slot(2, third) });
    expect(parseSlotToken("Q'(0.5)")).toEqual({ ok: true, slot: slot(1, Rational.of(1, 2)) });
  });

  it('round-trips every preset', () => {
    for (const p of PRESETS)
      expect(parseSlotsParam(slotsParam(p.slots))).toEqual({ ok: true, slots: p.slots });
    expect(slotsParam(preset('interpolating'))).toBe('v0,v1/3,v2/3,v1');
  });

  it('refuses politely, saying what is wrong', () => {
    expect(parseSlotsParam('v0,v1,d0')).toEqual({
      ok: false,
      why: 'a cubic takes exactly 4 constraints, and it has 3.',
    });
    const bad = parseSlotsParam('v0,x7,d0,d1');
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.why).toMatch(/^constraint 2 is not a constraint/);
    const far = parseSlotsParam('v0,v2,d0,d1');
    if (!far.ok) expect(far.why).toMatch(/t = 2: the segment runs over 0 ≤ t ≤ 1/);
    expect(far.ok).toBe(false);
    expect(parseSlotToken('v1/0').ok).toBe(false);
    expect(parseSlotToken('v1/1000').ok).toBe(false);
    expect(parseSlotToken("Q'''(0)").ok).toBe(false);
    for (const bad of ['', 'Q', 'Q()', 'P(0)', 'Q(x)', 'Q(1/0)'])
      expect(parseSlotToken(bad).ok).toBe(false);
  });
});

describe('explaining a singular set', () => {
  it('names the repeated constraint', () => {
    const slots = preset('twice');
    const r = invertSlots(slots);
    if (r.kind !== 'singular') throw new Error('expected singular');
    const e = explainSingular(slots, r);
    expect(e.dependencies).toEqual([
      "Constraint 4 is the same as constraint 3: Q'(0) twice says nothing new, so the cubic is not determined.",
    ]);
    expect(e.consequence).toContain('rank 3');
  });

  it('names the combination for three second derivatives', () => {
    const slots = preset('second');
    const r = invertSlots(slots);
    if (r.kind !== 'singular') throw new Error('expected singular');
    const e = explainSingular(slots, r);
    // T''(1) = [6 2 0 0] = 2·[3 2 0 0] − [0 2 0 0] = 2·T''(1/2) − T''(0).
    expect(e.dependencies).toEqual([
      "Constraint 4, Q''(1), is a combination of constraints 2 and 3: row 4 = −row 2 + 2·row 3. Whatever those fix, it repeats (or contradicts), so it adds nothing new.",
    ]);
    expect(e.hints.join(' ')).toContain('at most two second derivatives');
  });

  it('hints that nothing fixes d without a value constraint', () => {
    const slots: Slots = [slot(1, 0), slot(1, 1), slot(2, 0), slot(1, Rational.of(1, 2))];
    const r = invertExact(slotsMatrix(slots));
    if (r.kind !== 'singular') throw new Error('expected singular');
    expect(explainSingular(slots, r).hints[0]).toContain('nothing fixes d');
  });

  it('writes combinations with signs and fractions', () => {
    expect(
      combinationText([
        { row: 0, coefficient: Rational.of(-1, 2) },
        { row: 2, coefficient: Rational.ONE },
        { row: 3, coefficient: Rational.of(-3) },
      ]),
    ).toBe('−(1/2)·row 1 + row 3 − 3·row 4');
  });
});

describe('Gauss-Jordan steps in words', () => {
  it('writes each kind of row operation as on paper', () => {
    const r = invertExact(
      rationalMatrix([
        [0, 0, 0, 1],
        [1, 1, 1, 1],
        [0, 0, 1, 0],
        [3, 2, 1, 0],
      ]),
    );
    if (r.kind !== 'inverse') throw new Error('expected inverse');
    expect(r.steps.map((s) => operationText(s.operation))).toEqual([
      'R1 ↔ R2',
      'R4 ← R4 − 3·R1',
      'R2 ↔ R4',
      'R2 ← −R2',
      'R1 ← R1 − R2',
      'R1 ← R1 + R3',
      'R2 ← R2 − 2·R3',
      'R1 ← R1 + 2·R4',
      'R2 ← R2 − 3·R4',
    ]);
    expect(operationText({ kind: 'scale', row: 1, factor: Rational.of(2, 3) })).toBe(
      'R2 ← (2/3)·R2',
    );
    expect(
      operationText({ kind: 'eliminate', target: 2, source: 0, factor: Rational.of(-1, 27) }),
    ).toBe('R3 ← R3 + (1/27)·R1');
  });
});
