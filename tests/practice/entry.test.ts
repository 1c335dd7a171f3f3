import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Rational } from '../../src/math';
import { checkEntry, isTerminating, readEntry, roundTo } from '../../src/practice/entry';
import { RUNS } from '../math/support';
import { equivalentForms, nearMisses, roundedDecimal } from './forms';

const r = (n: number, d = 1) => Rational.of(n, d);
const status = (answer: Rational, text: string) => checkEntry(answer, text).status;

describe('reading an entry', () => {
  it('reads integers, fractions and decimals exactly', () => {
    const read = (text: string) => {
      const e = readEntry(text);
      return e.kind === 'number' ? e.value.toString() : e.kind;
    };
    expect(read('3')).toBe('3');
    expect(read('3/8')).toBe('3/8');
    expect(read('-1/3')).toBe('-1/3');
    expect(read('6/16')).toBe('3/8');
    expect(read('0.375')).toBe('3/8');
    expect(read('.5')).toBe('1/2');
    expect(read('-.5')).toBe('-1/2');
    expect(read('2.')).toBe('2');
    expect(read('0,375')).toBe('3/8'); // a decimal comma
    expect(read('  +3/8  ')).toBe('3/8');
    expect(read('\u22123/8')).toBe('-3/8'); // typographic minus
    expect(read('\u20133/8')).toBe('-3/8'); // en dash, as phones autocorrect it
    expect(read('3 / 8')).toBe('3/8');
    expect(read('- 3')).toBe('-3');
    expect(read('3\u20448')).toBe('3/8'); // fraction slash
    expect(read('')).toBe('empty');
    expect(read('   ')).toBe('empty');
  });

  it('takes -3/-8 as 3/8 and 3/-8 as -3/8 (two minus signs cancel, as on paper)', () => {
    const e = readEntry('-3/-8');
    expect(e.kind === 'number' && e.value.toString()).toBe('3/8');
    const f = readEntry('3/-8');
    expect(f.kind === 'number' && f.value.toString()).toBe('-3/8');
  });

  it('says politely what can be typed, quoting what was', () => {
    expect(readEntry('3//8')).toEqual({
      kind: 'malformed',
      message:
        '“3//8” is not a number: type an integer (3), a fraction (3/8) or a decimal (0.375).',
    });
    expect(readEntry('3/0')).toEqual({
      kind: 'malformed',
      message: '“3/0” divides by zero: a fraction’s denominator can’t be 0.',
    });
    const mixed = readEntry('1 1/2');
    expect(mixed.kind === 'malformed' && mixed.message).toContain('as one fraction (1 1/2 as 3/2)');
    for (const text of [
      'abc',
      '1e3',
      '1.2.3',
      '--3',
      '3/',
      '/8',
      '.',
      '1.5/2',
      'NaN',
      '∞',
      '3 8',
      '½',
    ]) {
      expect(readEntry(text).kind, text).toBe('malformed');
    }
    const long = readEntry('1'.repeat(41));
    expect(long.kind === 'malformed' && long.message).toContain('too long');
    const control = readEntry('3\u0000//8');
    expect(control.kind === 'malformed' && control.message.startsWith('“3//8”')).toBe(true);
  });

  it('never throws, whatever is typed', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 60 }), (text) => {
        const e = readEntry(text);
        expect(['empty', 'number', 'malformed']).toContain(e.kind);
        checkEntry(r(1, 3), text);
      }),
      RUNS,
    );
  });
});

describe('checking an entry', () => {
  it('accepts a non-terminating value as a decimal of at least 3 places, rounded', () => {
    const third = r(1, 3);
    expect(status(third, '0.333')).toBe('right');
    expect(status(third, '0.3333')).toBe('right');
    expect(status(third, '.333333')).toBe('right');
    expect(status(third, '0.33')).toBe('wrong');
    expect(status(third, '0.334')).toBe('wrong');
    const twoThirds = r(2, 3);
    expect(status(twoThirds, '0.667')).toBe('right');
    expect(status(twoThirds, '0.6667')).toBe('right');
    expect(status(twoThirds, '0.666')).toBe('wrong');
    expect(status(twoThirds, '0.67')).toBe('wrong');
    expect(status(r(-2, 3), '-0.667')).toBe('right');
    expect(status(r(-2, 3), '−0.667')).toBe('right');
    expect(status(r(-2, 3), '-0.666')).toBe('wrong');
    expect(status(r(113, 27), '4.185')).toBe('right');
    expect(status(r(-113, 27), '-4.1852')).toBe('right');
  });

  it('wants a terminating value exactly', () => {
    const threeEighths = r(3, 8);
    expect(status(threeEighths, '0.375')).toBe('right');
    expect(status(threeEighths, '0.3750')).toBe('right');
    expect(status(threeEighths, '0.38')).toBe('wrong');
    expect(status(threeEighths, '0.37')).toBe('wrong');
    expect(status(r(5), '5.00')).toBe('right');
    expect(status(r(0), '-0')).toBe('right');
    expect(status(r(0), '0.000')).toBe('right');
  });

  it('says how close a near miss is, without giving the answer away', () => {
    expect(checkEntry(r(1, 3), '0.33').message).toBe(
      'Close: a decimal needs at least 3 decimals here, or type the exact fraction.',
    );
    expect(checkEntry(r(2, 3), '0.666').message).toBe(
      'Close: round the last decimal to the nearest, or type the exact fraction.',
    );
    expect(checkEntry(r(3, 8), '0.38').message).toBe(
      'Close, but this value has an exact decimal: type all its digits, or a fraction.',
    );
    expect(checkEntry(r(1, 3), '0.5').message).toBeUndefined();
    expect(checkEntry(r(1, 3), '1/4').message).toBeUndefined();
    expect(checkEntry(r(1, 3), '').status).toBe('empty');
  });

  it('rounds half away from zero and knows terminating values', () => {
    expect(roundTo(r(1, 3), 3).toString()).toBe('333/1000');
    expect(roundTo(r(2, 3), 3).toString()).toBe('667/1000');
    expect(roundTo(r(-2, 3), 2).toString()).toBe('-67/100');
    expect(roundTo(r(1, 8), 2).toString()).toBe('13/100'); // 0.125 → 0.13
    expect(isTerminating(r(3, 8))).toBe(true);
    expect(isTerminating(r(7, 20))).toBe(true);
    expect(isTerminating(r(1, 3))).toBe(false);
    expect(isTerminating(r(1, 6))).toBe(false);
  });

  const answer = fc
    .tuple(fc.integer({ min: -200, max: 200 }), fc.integer({ min: 1, max: 216 }))
    .map(([n, d]) => Rational.of(n, d));

  it('accepts every equivalent form of any hand-friendly answer', () => {
    fc.assert(
      fc.property(answer, (a) => {
        for (const form of equivalentForms(a))
          expect(status(a, form), `${form} for ${a}`).toBe('right');
      }),
      RUNS,
    );
  });

  it('rejects near misses of any hand-friendly answer', () => {
    fc.assert(
      fc.property(answer, (a) => {
        for (const miss of nearMisses(a)) expect(status(a, miss), `${miss} for ${a}`).toBe('wrong');
      }),
      RUNS,
    );
  });

  it('long division agrees with roundTo on every hand-friendly answer', () => {
    fc.assert(
      fc.property(answer, fc.integer({ min: 0, max: 8 }), (a, places) => {
        expect(Rational.parse(roundedDecimal(a, places))?.equals(roundTo(a, places))).toBe(true);
      }),
      RUNS,
    );
  });
});
