import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  Rational,
  formatDecimal,
  formatPoint,
  formatPolynomial,
  formatPrecise,
  formatRational,
  formatShowingSign,
} from '../../src/math';
import { RUNS } from './support';

describe('formatDecimal: geometry-derived numbers', () => {
  it('shows at most 3 decimals with trailing zeros dropped', () => {
    expect(formatDecimal(2)).toBe('2');
    expect(formatDecimal(-0.5)).toBe('-0.5');
    expect(formatDecimal(4 / 3)).toBe('1.333');
    expect(formatDecimal(2 / 3)).toBe('0.667');
    expect(formatDecimal(10.1)).toBe('10.1');
    expect(formatDecimal(1234567)).toBe('1234567');
  });

  it('never shows a signed zero', () => {
    expect(formatDecimal(-0)).toBe('0');
    expect(formatDecimal(1e-4)).toBe('0');
    expect(formatDecimal(-1e-4)).toBe('0');
    expect(formatDecimal(-0.0004999)).toBe('0');
  });

  it('shows a dash, never NaN, for non-finite values', () => {
    expect(formatDecimal(Number.NaN)).toBe('—');
    expect(formatDecimal(Infinity)).toBe('—');
    expect(formatDecimal(-Infinity)).toBe('—');
  });

  it('is within half a thousandth of the value, with no trailing zeros', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (x) => {
        const text = formatDecimal(x);
        expect(text).toMatch(/^-?\d+(\.\d{0,2}[1-9])?$/);
        expect(text).not.toBe('-0');
        expect(Math.abs(Number(text) - x)).toBeLessThanOrEqual(0.0005 + 1e-9 * Math.abs(x));
      }),
      RUNS,
    );
  });
});

describe('formatPoint: one way to write a point', () => {
  it('writes "(2, 3)" with formatDecimal\'s numbers, its first two coordinates', () => {
    expect(formatPoint([2, 3])).toBe('(2, 3)');
    expect(formatPoint([4 / 3, -0.5])).toBe('(1.333, -0.5)');
    expect(formatPoint([-1e-4, 7, 9])).toBe('(0, 7)');
    expect(formatPoint(new Float64Array([0.25, 1]))).toBe('(0.25, 1)');
  });

  it('reads "—" for a missing or non-finite coordinate', () => {
    expect(formatPoint([NaN, 1])).toBe('(—, 1)');
    expect(formatPoint([1])).toBe('(1, —)');
  });

  it('takes another number format and another comma', () => {
    expect(formatPoint([2.0001, 0], formatPrecise)).toBe('(2.0001, 0)');
    expect(formatPoint([1, 2], formatDecimal, ',\\,')).toBe('(1,\\,2)');
  });
});

describe('formatRational: exact basis entries', () => {
  it('shows fractions reduced, integers plain', () => {
    expect(formatRational(Rational.of(3, 2))).toBe('3/2');
    expect(formatRational(Rational.of(-2, 2))).toBe('-1');
    expect(formatRational(Rational.ZERO)).toBe('0');
  });
});

describe('formatPolynomial: blending functions as plain text', () => {
  const p = (...cs: (number | Rational)[]) =>
    cs.map((c) => (c instanceof Rational ? c : Rational.of(c)));

  it('writes the lecture form', () => {
    expect(formatPolynomial(p(2, -3, 0, 1))).toBe('2t^3 - 3t^2 + 1');
    expect(formatPolynomial(p(-1, 0, 1, 0))).toBe('-t^3 + t');
    expect(formatPolynomial(p(Rational.of(-1, 6), 0, Rational.of(1, 2), -1))).toBe(
      '-(1/6)t^3 + (1/2)t - 1',
    );
    expect(formatPolynomial(p(0, 0, Rational.of(1, 2)))).toBe('1/2');
    expect(formatPolynomial(p(0, 0))).toBe('0');
    expect(formatPolynomial([])).toBe('0');
    expect(formatPolynomial(p(1, -1), 'u')).toBe('u - 1');
  });
});

describe('formatShowingSign and formatPrecise: sentences that agree with their numbers', () => {
  it('never prints a number that is not zero as 0, and never an exponent', () => {
    expect(formatShowingSign(4 - 2.0001 ** 2)).toBe('-0.0004');
    expect(formatShowingSign(2.0001 ** 2 - 4)).toBe('0.0004');
    expect(formatShowingSign(1.5e-8)).toBe('0.000000015');
    expect(formatShowingSign(0)).toBe('0');
    expect(formatShowingSign(-0)).toBe('0');
    expect(formatShowingSign(2.5)).toBe('2.5');
    expect(formatShowingSign(1e-12)).not.toMatch(/e/);
  });

  it('prints what a sentence compares with up to six decimals', () => {
    expect(formatPrecise(2.0001)).toBe('2.0001');
    expect(formatPrecise(1.9999)).toBe('1.9999');
    expect(formatPrecise(-0.0000001)).toBe('0');
    expect(formatPrecise(3)).toBe('3');
  });
});

describe('formatDecimal: the trim by hand writes what the regular expressions wrote', () => {
  // The rule as it was first written, the reference for the faster trim.
  const byRegex = (x: number): string => {
    if (!Number.isFinite(x)) return '—';
    const text = x
      .toFixed(3)
      .replace(/(\.\d*?)0+$/, '$1')
      .replace(/\.$/, '');
    return /^-0$/.test(text) ? '0' : text;
  };

  it('agrees on any double, huge and tiny ones included', () => {
    fc.assert(fc.property(fc.double(), (x) => formatDecimal(x) === byRegex(x)));
    for (const x of [0, -0, 1e21, -1e21, 1.5e30, 1e-7, -0.0005, 0.0005, 100, -100.5, 999.9995]) {
      expect(formatDecimal(x), String(x)).toBe(byRegex(x));
    }
  });
});
