/**
 * What a student types into one answer cell, read exactly, and checked against the exact
 * answer. Accepted: an integer (3), a fraction (3/8, -3/8, 3/-8, -3/-8, 6/16), a decimal
 * (0.375, .375, 2., or 0,375 with a decimal comma). A leading + or a typographic minus
 * (U+2212, also the en dash and full-width hyphen a phone may produce), spaces around the
 * number, after its sign and around the fraction bar are all fine. Never throws.
 *
 * A decimal stands for the exact value only as far as it goes: a terminating value (3/8)
 * must be typed exactly (0.375, not 0.38); a non-terminating one (1/3) is right as a decimal
 * with at least MIN_DECIMALS decimals that is the value rounded to that many places
 * (0.333 and 0.3333 for 1/3, 0.667 for 2/3; not 0.33, 0.334 or 0.666).
 */

import { Rational } from '../math';

/** A non-terminating value typed as a decimal needs at least this many decimals. */
export const MIN_DECIMALS = 3;

/** Longer entries are refused outright (no answer here needs more than a few characters). */
export const MAX_ENTRY_LENGTH = 40;

/** A cell's text, read. */
export type Entry =
  | { readonly kind: 'empty' }
  /** `decimals` is set when it was typed as a decimal: the digits after the point. */
  | { readonly kind: 'number'; readonly value: Rational; readonly decimals?: number }
  | { readonly kind: 'malformed'; readonly message: string };

/** A cell's verdict; `message` explains a malformed entry, or says how close a wrong one is. */
export interface CellVerdict {
  readonly status: 'right' | 'wrong' | 'malformed' | 'empty';
  readonly message?: string;
}

const WHAT_TO_TYPE = 'type an integer (3), a fraction (3/8) or a decimal (0.375).';

/** The entry as a student would recognise it in a message: control characters dropped, cut short. */
export function quoteEntry(text: string, max = 24, trim = true): string {
  const clean = Array.from(trim ? text.trim() : text).filter((ch) => {
    const code = ch.codePointAt(0) ?? 0;
    return code >= 32 && code !== 127 && !(code >= 0xd800 && code <= 0xdfff);
  });
  const shown = clean.length > max ? `${clean.slice(0, max).join('')}…` : clean.join('');
  return `“${shown}”`;
}

// Dashes that are a minus in a student's hand: U+2212 minus, U+2013 en dash, U+FE63 small
// hyphen-minus, U+FF0D full-width hyphen-minus. Slashes: U+2044 fraction, U+2215 division.
const MINUS = /[\u2212\u2013\uFE63\uFF0D]/g;
const SLASH = /[\u2044\u2215]/g;

const SIGN = '([+-]?)\\s*';
const INTEGER = new RegExp(`^${SIGN}(\\d+)$`);
const FRACTION = new RegExp(`^${SIGN}(\\d+)\\s*/\\s*${SIGN}(\\d+)$`);
const DECIMAL = new RegExp(`^${SIGN}(\\d*)[.,](\\d*)$`);
const MIXED = /^[+-]?\s*\d+\s+\d+\s*\/\s*\d+$/;

const signed = (sign: string, magnitude: Rational): Rational =>
  sign === '-' ? magnitude.neg() : magnitude;

/** Reads one cell's text. */
export function readEntry(text: string): Entry {
  const s = text.trim().replace(MINUS, '-').replace(SLASH, '/');
  if (s === '') return { kind: 'empty' };
  if (s.length > MAX_ENTRY_LENGTH) {
    return {
      kind: 'malformed',
      message: `That entry is too long to be an answer: ${WHAT_TO_TYPE}`,
    };
  }
  const integer = INTEGER.exec(s);
  if (integer)
    return {
      kind: 'number',
      value: signed(integer[1] ?? '', Rational.of(BigInt(integer[2] ?? '0'))),
    };
  const fraction = FRACTION.exec(s);
  if (fraction) {
    const [, numSign = '', num = '0', denSign = '', den = '0'] = fraction;
    if (BigInt(den) === 0n) {
      return {
        kind: 'malformed',
        message: `${quoteEntry(text)} divides by zero: a fraction’s denominator can’t be 0.`,
      };
    }
    const value = Rational.of(BigInt(num), BigInt(den));
    // -3/-8 is 3/8: two minus signs cancel, as they would on paper (a + is no sign at all).
    const negative = (numSign === '-') !== (denSign === '-');
    return { kind: 'number', value: negative ? value.neg() : value };
  }
  const decimal = DECIMAL.exec(s);
  if (decimal && ((decimal[2] ?? '') !== '' || (decimal[3] ?? '') !== '')) {
    const [, sign = '', whole = '', digits = ''] = decimal;
    const magnitude = Rational.of(BigInt(`${whole}${digits}` || '0'), 10n ** BigInt(digits.length));
    return { kind: 'number', value: signed(sign, magnitude), decimals: digits.length };
  }
  if (MIXED.test(s)) {
    return {
      kind: 'malformed',
      message: `${quoteEntry(text)} is not a number here: write a mixed number as one fraction (1 1/2 as 3/2), or ${WHAT_TO_TYPE}`,
    };
  }
  return { kind: 'malformed', message: `${quoteEntry(text)} is not a number: ${WHAT_TO_TYPE}` };
}

/** value has a finite decimal expansion (its reduced denominator is 2^a·5^b). */
export function isTerminating(value: Rational): boolean {
  let d = value.den;
  while (d % 2n === 0n) d /= 2n;
  while (d % 5n === 0n) d /= 5n;
  return d === 1n;
}

/** value rounded to `decimals` places, half away from zero (a tie only arises for terminating values). */
export function roundTo(value: Rational, decimals: number): Rational {
  const scale = 10n ** BigInt(decimals);
  const magnitude = value.num < 0n ? -value.num : value.num;
  const rounded = (2n * magnitude * scale + value.den) / (2n * value.den);
  return Rational.of(value.num < 0n ? -rounded : rounded, scale);
}

/** |a − b|. */
function distance(a: Rational, b: Rational): Rational {
  const d = a.sub(b);
  return d.sign() < 0 ? d.neg() : d;
}

/** Whether a typed decimal is the exact answer as far as the rule above goes. */
function decimalVerdict(answer: Rational, value: Rational, decimals: number): CellVerdict {
  if (value.equals(answer)) return { status: 'right' };
  if (isTerminating(answer)) {
    const close = value.equals(roundTo(answer, decimals));
    return close
      ? {
          status: 'wrong',
          message:
            'Close, but this value has an exact decimal: type all its digits, or a fraction.',
        }
      : { status: 'wrong' };
  }
  const rounded = value.equals(roundTo(answer, decimals));
  if (rounded && decimals >= MIN_DECIMALS) return { status: 'right' };
  if (rounded && decimals > 0) {
    return {
      status: 'wrong',
      message: `Close: a decimal needs at least ${MIN_DECIMALS} decimals here, or type the exact fraction.`,
    };
  }
  const unit = Rational.of(1n, 10n ** BigInt(decimals));
  if (distance(value, answer).compare(unit) < 0) {
    return {
      status: 'wrong',
      message: 'Close: round the last decimal to the nearest, or type the exact fraction.',
    };
  }
  return { status: 'wrong' };
}

/** The verdict on one cell whose exact answer is `answer`. */
export function checkEntry(answer: Rational, text: string): CellVerdict {
  const entry = readEntry(text);
  if (entry.kind === 'empty') return { status: 'empty' };
  if (entry.kind === 'malformed') return { status: 'malformed', message: entry.message };
  if (entry.decimals !== undefined) return decimalVerdict(answer, entry.value, entry.decimals);
  return { status: entry.value.equals(answer) ? 'right' : 'wrong' };
}
