import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Rational, formatRational } from '../../src/math';
import { RUNS, smallRational } from './support';

const r = (n: number, d = 1) => Rational.of(n, d);

describe('Rational', () => {
  it('is always reduced with a positive denominator', () => {
    expect(r(6, -4).toString()).toBe('-3/2');
    expect(r(6, -4).num).toBe(-3n);
    expect(r(6, -4).den).toBe(2n);
    expect(r(0, -5).toString()).toBe('0');
    expect(Rational.of(10n, 4n).toString()).toBe('5/2');
    expect(r(7).toString()).toBe('7');
  });

  it('accepts integers only, and no zero denominator', () => {
    expect(() => Rational.of(0.5)).toThrow(RangeError);
    expect(() => Rational.of(1, 0)).toThrow(RangeError);
    expect(() => Rational.of(Number.NaN)).toThrow(RangeError);
  });

  it('has ZERO and ONE', () => {
    expect(Rational.ZERO.isZero()).toBe(true);
    expect(Rational.ONE.equals(r(3, 3))).toBe(true);
  });

  it('parses integers, fractions and decimals', () => {
    expect(Rational.parse('3')?.toString()).toBe('3');
    expect(Rational.parse('-3/2')?.toString()).toBe('-3/2');
    expect(Rational.parse(' 1 / 3 ')?.toString()).toBe('1/3');
    expect(Rational.parse('0.25')?.toString()).toBe('1/4');
    expect(Rational.parse('-.5')?.toString()).toBe('-1/2');
    expect(Rational.parse('+2.')?.toString()).toBe('2');
    expect(Rational.parse('4/-6')?.toString()).toBe('-2/3');
    expect(Rational.parse('\u22123/4')?.toString()).toBe('-3/4'); // a typographic minus
  });

  it('rejects garbage and zero denominators without throwing', () => {
    for (const text of ['', ' ', 'abc', '1/0', '1/', '/2', '.', '1.2.3', '1e3', 'NaN', '1/2/3']) {
      expect(Rational.parse(text)).toBeUndefined();
    }
  });

  it('does field arithmetic exactly', () => {
    expect(r(1, 2).add(r(1, 3)).toString()).toBe('5/6');
    expect(r(1, 2).sub(r(1, 3)).toString()).toBe('1/6');
    expect(r(2, 3).mul(r(9, 4)).toString()).toBe('3/2');
    expect(r(2, 3).div(r(4, 9)).toString()).toBe('3/2');
    expect(r(-2, 3).neg().toString()).toBe('2/3');
    expect(r(-2, 3).inv().toString()).toBe('-3/2');
    expect(r(-2, 3).pow(3).toString()).toBe('-8/27');
    expect(r(5).pow(0).toString()).toBe('1');
  });

  it('refuses division by zero and non-natural exponents', () => {
    expect(() => r(1).div(Rational.ZERO)).toThrow(RangeError);
    expect(() => Rational.ZERO.inv()).toThrow(RangeError);
    expect(() => r(2).pow(-1)).toThrow(RangeError);
    expect(() => r(2).pow(0.5)).toThrow(RangeError);
  });

  it('knows its sign, integrality and order', () => {
    expect([r(-1, 2).sign(), Rational.ZERO.sign(), r(1, 2).sign()]).toEqual([-1, 0, 1]);
    expect(r(4, 2).isInteger()).toBe(true);
    expect(r(1, 2).isInteger()).toBe(false);
    expect(r(1, 3).compare(r(1, 2))).toBe(-1);
    expect(r(1, 2).compare(r(2, 4))).toBe(0);
    expect(r(1, 2).compare(r(1, 3))).toBe(1);
  });

  it('converts to a number, even when numerator and denominator overflow a double', () => {
    expect(r(-3, 2).toNumber()).toBe(-1.5);
    const huge = Rational.of(10n ** 400n + 1n, 3n * 10n ** 400n);
    expect(huge.toNumber()).toBeCloseTo(1 / 3, 15);
    expect(Rational.of(10n ** 400n, 3n).toNumber()).toBe(Infinity);
  });

  it('is immutable', () => {
    const half = r(1, 2);
    expect(Object.isFrozen(half)).toBe(true);
    half.add(half);
    expect(half.toString()).toBe('1/2');
  });

  it('obeys the field laws, and agrees with float arithmetic', () => {
    fc.assert(
      fc.property(smallRational, smallRational, smallRational, (x, y, z) => {
        expect(x.add(y).equals(y.add(x))).toBe(true);
        expect(x.mul(y).equals(y.mul(x))).toBe(true);
        expect(
          x
            .add(y)
            .add(z)
            .equals(x.add(y.add(z))),
        ).toBe(true);
        expect(
          x
            .mul(y)
            .mul(z)
            .equals(x.mul(y.mul(z))),
        ).toBe(true);
        expect(x.mul(y.add(z)).equals(x.mul(y).add(x.mul(z)))).toBe(true);
        expect(x.add(x.neg()).isZero()).toBe(true);
        expect(x.sub(y).equals(x.add(y.neg()))).toBe(true);
        if (!x.isZero()) expect(x.mul(x.inv()).equals(Rational.ONE)).toBe(true);
        if (!y.isZero()) expect(x.div(y).mul(y).equals(x)).toBe(true);
        expect(x.add(y).toNumber()).toBeCloseTo(x.toNumber() + y.toNumber(), 12);
        expect(x.mul(y).toNumber()).toBeCloseTo(x.toNumber() * y.toNumber(), 12);
        expect(x.compare(y)).toBe(Math.sign(x.toNumber() - y.toNumber()));
      }),
      RUNS,
    );
  });

  it('round-trips through its text form', () => {
    fc.assert(
      fc.property(
        fc.bigInt({ min: -(10n ** 30n), max: 10n ** 30n }),
        fc.bigInt({ min: 1n, max: 10n ** 30n }),
        (num, den) => {
          const x = Rational.of(num, den);
          expect(Rational.parse(x.toString())?.equals(x)).toBe(true);
          expect(Rational.parse(formatRational(x))?.equals(x)).toBe(true);
        },
      ),
      RUNS,
    );
  });

  it('parses decimals to exactly the fraction they denote', () => {
    fc.assert(
      fc.property(fc.integer({ min: -1e6, max: 1e6 }), fc.integer({ min: 0, max: 6 }), (n, k) => {
        const text = (n / 10 ** k).toFixed(k);
        expect(Rational.parse(text)?.equals(Rational.of(n, 10 ** k))).toBe(true);
      }),
      RUNS,
    );
  });
});
