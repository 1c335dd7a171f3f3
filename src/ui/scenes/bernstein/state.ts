/**
 * The Bernstein scene's state, its URL form (`?scene=bernstein&n=5&t=0.3&i=1&stack=1`) and the
 * exact maxima B_{i,n}(i/n). Pure: no DOM. (The functions' colours are the plot's:
 * render/plots/bernsteinPlot.ts.)
 */
import { Rational, bernstein, binomial } from '../../../math';
import type { Parsed } from '../../kit/urlState';
import { quote, readFlag, readParameter, urlText } from '../../kit/urlState';

export const MIN_DEGREE = 1;
export const MAX_DEGREE = 16;

export interface BernsteinState {
  /** The degree n: there are n + 1 functions B_{0,n} … B_{n,n}. */
  readonly n: number;
  readonly t: number;
  /** The chosen function i, whose formula and mirror pair are shown. */
  readonly focus: number;
  /** A function under the pointer, emphasised until the pointer leaves (not in the URL). */
  readonly hover: number | undefined;
  /** Stacked areas instead of lines: the stack's top is Σ B_i = 1. */
  readonly stacked: boolean;
}

export function defaultBernsteinState(): BernsteinState {
  return { n: 4, t: 0.3, focus: 1, hover: undefined, stacked: false };
}

export function bernsteinParams(s: BernsteinState): Record<string, string> {
  const out: Record<string, string> = { n: String(s.n), t: urlText(s.t), i: String(s.focus) };
  if (s.stacked) out.stack = '1';
  return out;
}

/** Reads n, t, i and stack; each malformed one keeps its default and adds a polite message. */
export function parseBernsteinParams(params: URLSearchParams): Parsed<BernsteinState> {
  const messages: string[] = [];
  const base = defaultBernsteinState();
  let { n, t, focus, stacked } = base;
  const integer = (raw: string): number => (/^\s*\d+\s*$/.test(raw) ? Number(raw) : NaN);
  const nRaw = params.get('n');
  if (nRaw !== null) {
    const v = integer(nRaw);
    if (v >= MIN_DEGREE && v <= MAX_DEGREE) n = v;
    else
      messages.push(
        `n=${quote(nRaw)} was ignored: the degree is a whole number from ${MIN_DEGREE} to ${MAX_DEGREE}.`,
      );
  }
  t = readParameter(params, 't', 1, messages) ?? t;
  focus = Math.min(focus, n);
  const iRaw = params.get('i');
  if (iRaw !== null) {
    const v = integer(iRaw);
    if (v >= 0 && v <= n) focus = v;
    else messages.push(`i=${quote(iRaw)} was ignored: for degree ${n}, i runs from 0 to ${n}.`);
  }
  stacked = readFlag(params, 'stack', 'stacked areas', messages) ?? stacked;
  return { value: { n, t, focus, hover: undefined, stacked }, messages };
}

/** The maximum of B_{i,n} on [0, 1], at t = i/n, exactly: C(n, i) iⁱ (n − i)ⁿ⁻ⁱ / nⁿ. */
export function maximumValue(n: number, i: number): Rational {
  const big = BigInt;
  return Rational.of(
    big(binomial(n, i)) * big(i) ** big(i) * big(n - i) ** big(n - i),
    big(n) ** big(n),
  );
}

/** Where B_{i,n} peaks: t = i/n, reduced. */
export const maximumAt = (n: number, i: number): Rational => Rational.of(i, n);

/** Σ_i B_{i,n}(t), summed term by term (so a student sees the partition of unity computed). */
export function sumAt(n: number, t: number): number {
  let sum = 0;
  for (let i = 0; i <= n; i++) sum += bernstein(n, i, t);
  return sum;
}
