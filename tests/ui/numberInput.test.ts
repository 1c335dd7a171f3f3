import { describe, expect, it } from 'vitest';
import { MAX_MAGNITUDE, parseNumber } from '../../src/ui/numberInput';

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
