import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { MAX_MAGNITUDE, fieldVerdict, parseNumber } from '../../src/ui/kit/numberInput';

describe('parseNumber', () => {
  it('reads decimals, commas, fractions and the Unicode minus', () => {
    expect(parseNumber('2')).toEqual({ ok: true, value: 2, clamped: false });
    expect(parseNumber(' -0.5 ')).toEqual({ ok: true, value: -0.5, clamped: false });
    expect(parseNumber('1,25')).toEqual({ ok: true, value: 1.25, clamped: false });
    expect(parseNumber('\u22123')).toEqual({ ok: true, value: -3, clamped: false });
    expect(parseNumber('1/4')).toEqual({ ok: true, value: 0.25, clamped: false });
    expect(parseNumber('2e3')).toEqual({ ok: true, value: 2000, clamped: false });
    expect(parseNumber('-0')).toEqual({ ok: true, value: 0, clamped: false });
  });
  it('refuses what is not a number, politely', () => {
    for (const bad of ['', 'abc', 'NaN', 'Infinity', '1/0', '--2', '1..2', '<b>']) {
      const r = parseNumber(bad);
      expect(r.ok, bad).toBe(false);
      if (!r.ok) expect(r.message.length).toBeGreaterThan(5);
    }
    expect(parseNumber('1e999').ok).toBe(false);
  });
  it('clamps huge magnitudes and says so', () => {
    expect(parseNumber('1e9')).toEqual({ ok: true, value: MAX_MAGNITUDE, clamped: true });
    expect(parseNumber('-1e9')).toEqual({ ok: true, value: -MAX_MAGNITUDE, clamped: true });
  });
});

describe('fieldVerdict: the one refusal rule of every number field', () => {
  it('refuses with the field named and the last good value kept', () => {
    expect(fieldVerdict('abc', 'P1 x', 2)).toEqual({
      message: 'P1 x: “abc” is not a number. Keeping 2.',
      invalid: true,
    });
    expect(fieldVerdict('1e999', 'a y', -0.5).message).toBe(
      'a y: That number is too large. Keeping -0.5.',
    );
    expect(fieldVerdict('--3', 'G1 x', 0).invalid).toBe(true);
  });
  it('clamps and says so; a good number says nothing', () => {
    expect(fieldVerdict('-1e9', 'D3 y', 1)).toEqual({
      value: -MAX_MAGNITUDE,
      message: 'D3 y: numbers are kept within ±1,000,000; using -1000000.',
      invalid: false,
    });
    expect(fieldVerdict('2,5', 'P1 x', 0)).toEqual({ value: 2.5, message: '', invalid: false });
  });
  it('only ever hands back finite numbers within the range, whatever is typed', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 40 }), (text) => {
        const v = fieldVerdict(text, 'x', 0);
        if (v.value === undefined) expect(v.invalid).toBe(true);
        else {
          expect(Number.isFinite(v.value)).toBe(true);
          expect(Math.abs(v.value)).toBeLessThanOrEqual(MAX_MAGNITUDE);
        }
      }),
      { numRuns: 2000 },
    );
  });
});
