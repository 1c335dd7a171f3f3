/**
 * Exact rationals p/q over bigint. The lecture's basis and constraint matrices are exact
 * (M_h, 9/2, -27/2 …), so the app derives and shows them without a float's rounding.
 * Invariants: always reduced, den > 0, immutable (instances are frozen).
 */

function gcd(a: bigint, b: bigint): bigint {
  let x = a < 0n ? -a : a;
  let y = b < 0n ? -b : b;
  while (y !== 0n) [x, y] = [y, x % y];
  return x;
}

function bitLength(n: bigint): number {
  return (n < 0n ? -n : n).toString(2).length;
}

function toBigInt(value: number | bigint, what: string): bigint {
  if (typeof value === 'bigint') return value;
  if (!Number.isInteger(value)) throw new RangeError(`${what} must be an integer, got ${value}`);
  return BigInt(value);
}

// Whole input patterns for parse: "3", "-3/2", " 1 / 3 ", "0.25", "-.5", "2.".
const INTEGER = /^[+-]?\d+$/;
const FRACTION = /^([+-]?\d+)\s*\/\s*([+-]?\d+)$/;
const DECIMAL = /^([+-]?)(\d*)\.(\d*)$/;

/** An exact rational number num/den. */
export class Rational {
  readonly num: bigint;
  readonly den: bigint;

  static readonly ZERO: Rational = new Rational(0n, 1n);
  static readonly ONE: Rational = new Rational(1n, 1n);

  // Callers go through `of`, which reduces; the constructor trusts its (already reduced) input.
  private constructor(num: bigint, den: bigint) {
    this.num = num;
    this.den = den;
    Object.freeze(this);
  }

  /** num/den reduced; integers only (RangeError on a non-integer number or a zero denominator). */
  static of(num: number | bigint, den: number | bigint = 1n): Rational {
    let n = toBigInt(num, 'numerator');
    let d = toBigInt(den, 'denominator');
    if (d === 0n) throw new RangeError('zero denominator');
    if (d < 0n) [n, d] = [-n, -d];
    const g = gcd(n, d);
    return new Rational(n / g, d / g);
  }

  /** The exact value of a finite double (a dyadic fraction m/2^k); RangeError for NaN or ±∞. */
  static fromNumber(x: number): Rational {
    if (!Number.isFinite(x)) throw new RangeError(`not a finite number: ${x}`);
    let k = 0n;
    // Doubling is exact, so after at most 1074 steps x is an integer.
    while (!Number.isInteger(x)) {
      x *= 2;
      k += 1n;
    }
    return Rational.of(BigInt(x), 1n << k);
  }

  /** "3", "-3/2", " 1 / 3 ", "0.25" (→ 1/4); undefined for anything else or a zero denominator. */
  static parse(text: string): Rational | undefined {
    // A typographic minus (U+2212) is what a student copying from the slides may paste.
    const s = text.trim().replace(/\u2212/g, '-');
    if (INTEGER.test(s)) return Rational.of(BigInt(s));
    const fraction = FRACTION.exec(s);
    if (fraction) {
      const den = BigInt(fraction[2] ?? '0');
      return den === 0n ? undefined : Rational.of(BigInt(fraction[1] ?? '0'), den);
    }
    const decimal = DECIMAL.exec(s);
    if (decimal) {
      const [, sign = '', whole = '', digits = ''] = decimal;
      if (whole === '' && digits === '') return undefined;
      const magnitude = Rational.of(BigInt(whole + digits || '0'), 10n ** BigInt(digits.length));
      return sign === '-' ? magnitude.neg() : magnitude;
    }
    return undefined;
  }

  /** this + o. */
  add(o: Rational): Rational {
    return Rational.of(this.num * o.den + o.num * this.den, this.den * o.den);
  }

  /** this - o. */
  sub(o: Rational): Rational {
    return Rational.of(this.num * o.den - o.num * this.den, this.den * o.den);
  }

  /** this · o. */
  mul(o: Rational): Rational {
    return Rational.of(this.num * o.num, this.den * o.den);
  }

  /** this / o (RangeError when o = 0). */
  div(o: Rational): Rational {
    if (o.isZero()) throw new RangeError('division by zero');
    return Rational.of(this.num * o.den, this.den * o.num);
  }

  /** -this. */
  neg(): Rational {
    return new Rational(-this.num, this.den);
  }

  /** 1 / this (RangeError when this = 0). */
  inv(): Rational {
    return Rational.ONE.div(this);
  }

  /** this^k for an integer k ≥ 0 (t^3, t^2 … in the constraint rows). */
  pow(k: number): Rational {
    if (!Number.isInteger(k) || k < 0) throw new RangeError(`exponent must be a natural number`);
    const e = BigInt(k);
    return new Rational(this.num ** e, this.den ** e);
  }

  /** this = 0. */
  isZero(): boolean {
    return this.num === 0n;
  }

  /** den = 1. */
  isInteger(): boolean {
    return this.den === 1n;
  }

  /** The sign of this. */
  sign(): -1 | 0 | 1 {
    return this.num > 0n ? 1 : this.num < 0n ? -1 : 0;
  }

  /** this = o (reduced forms are unique, so compare fields). */
  equals(o: Rational): boolean {
    return this.num === o.num && this.den === o.den;
  }

  /** The sign of this - o. */
  compare(o: Rational): -1 | 0 | 1 {
    return this.sub(o).sign();
  }

  /** The nearest-ish double; huge num/den are shifted first so their quotient doesn't become NaN. */
  toNumber(): number {
    const shift = Math.max(bitLength(this.num), bitLength(this.den)) - 1000;
    if (shift <= 0) return Number(this.num) / Number(this.den);
    const s = BigInt(shift);
    return Number(this.num >> s) / Number(this.den >> s);
  }

  /** "3", "-3/2". */
  toString(): string {
    return this.den === 1n ? this.num.toString() : `${this.num}/${this.den}`;
  }
}

/** A row-major matrix of exact rationals, `m[row][col]` (see matrix.ts for the conventions). */
export type RationalMatrix = readonly (readonly Rational[])[];
