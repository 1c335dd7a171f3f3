/**
 * The Bernstein scene's state, its URL form (`?scene=bernstein&n=5&t=0.3&i=1&stack=1`), the
 * exact maxima B_{i,n}(i/n), and the colours of n + 1 functions. Pure: no DOM.
 */
import { Rational, bernstein, binomial } from '../../../math';
import { GEOMETRY_COLORS, GEOMETRY_DASHES } from '../../../render/palette';
import type { Parsed } from '../../kit/urlState';
import { quote, readParameter, urlText } from '../../kit/urlState';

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
  const stackRaw = params.get('stack');
  if (stackRaw !== null) {
    if (stackRaw === '1' || stackRaw === '0') stacked = stackRaw === '1';
    else messages.push(`stack=${quote(stackRaw)} was ignored: it is 1 (stacked areas) or 0.`);
  }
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

// Viridis, a perceptually uniform sequential map readable with the common colour-vision
// deficiencies; its darkest end is dropped on dark pages and its palest on light ones.
const VIRIDIS = [
  '#440154',
  '#482475',
  '#414487',
  '#355f8d',
  '#2a788e',
  '#21918c',
  '#22a884',
  '#44bf70',
  '#7ad151',
  '#bddf26',
  '#fde725',
].map((hex) => [1, 3, 5].map((k) => parseInt(hex.slice(k, k + 2), 16)) as [number, number, number]);

function viridis(x: number): string {
  const at = Math.max(0, Math.min(1, x)) * (VIRIDIS.length - 1);
  const k = Math.min(VIRIDIS.length - 2, Math.floor(at));
  const f = at - k;
  const a = VIRIDIS[k]!;
  const b = VIRIDIS[k + 1]!;
  const hex = (j: 0 | 1 | 2): string =>
    Math.round(a[j] + (b[j] - a[j]) * f)
      .toString(16)
      .padStart(2, '0');
  return `#${hex(0)}${hex(1)}${hex(2)}`;
}

/**
 * The colour of B_{i,n}: for n ≤ 3 the Okabe–Ito colours of the lecture's P1…P4 (so the cubic
 * case matches the Bezier views), beyond that evenly spaced steps of viridis.
 */
export function functionColor(n: number, i: number, dark: boolean): string {
  if (n <= 3) return GEOMETRY_COLORS[i] ?? GEOMETRY_COLORS[0];
  const [lo, hi] = dark ? [0.3, 1] : [0, 0.84];
  return viridis(lo + ((hi - lo) * i) / n);
}

/** Dash pattern of B_{i,n}, cycling solid, dashed, dotted, dash-dot: a cue besides colour. */
export const functionDash = (i: number): readonly number[] => GEOMETRY_DASHES[i % 4] ?? [];

/** B₀, B₁₂: a short canvas label with Unicode subscripts. */
export function subscriptLabel(i: number): string {
  const SUB = '₀₁₂₃₄₅₆₇₈₉';
  return `B${String(i)
    .split('')
    .map((d) => SUB[Number(d)])
    .join('')}`;
}
