/**
 * The state of the cubic scene: the power-basis coefficients C (rows a, b, c, d; columns
 * x, y) and the parameter t. Q(t) = T·C = t³a + t²b + tc + d, so the rows chain tip to tail:
 * d, then d + c, d + c + b, and d + c + b + a = Q(1). Each handle is one link's tip, and
 * moving it changes that row alone (the later links ride along).
 */
import type { Matrix, Vec2 } from '../../../math';
import { MAX_MAGNITUDE } from '../../kit/numberInput';
import type { Parsed } from '../../kit/urlState';
import { quote, readParameter, readUrlNumber, urlText } from '../../kit/urlState';

export interface CubicState {
  /** Rows a, b, c, d; columns x, y. */
  readonly c: Matrix;
  readonly t: number;
  readonly playing: boolean;
  /** Draw T·C as the sum t³a + t²b + tc + d, tip to tail. */
  readonly showSum: boolean;
}

/**
 * The opening cubic: x(t) = 2t³ − 3t² + 6t + 2, y(t) = 6t³ − 9t² + 4, a step down from
 * (2, 4) to (7, 1) that leaves and arrives level — the same curve the constraints scene
 * opens with, so its Hermite geometry can be read off here: d = P1, c = R1.
 */
export const DEFAULT_C: Matrix = [
  [2, 6],
  [-3, -9],
  [6, 0],
  [2, 4],
];
/** Halfway, where the weighted rows d + t·c + t²·b + t³·a are all long enough to see. */
export const DEFAULT_T = 0.5;

export const ROW_NAMES = ['a', 'b', 'c', 'd'] as const;

export function defaultCubicState(): CubicState {
  return { c: DEFAULT_C, t: DEFAULT_T, playing: false, showSum: true };
}

/** The order the links are laid tip to tail: d first (the constant), then c, b, a. */
export const CHAIN: readonly number[] = [3, 2, 1, 0];

const row = (c: Matrix, i: number): Vec2 => [c[i]?.[0] ?? 0, c[i]?.[1] ?? 0];

/** The chain's vertices: [d, d + c, d + c + b, d + c + b + a], indexed like CHAIN. */
export function chainTips(c: Matrix): Vec2[] {
  const tips: Vec2[] = [];
  let at: Vec2 = [0, 0];
  for (const i of CHAIN) {
    const r = row(c, i);
    at = [at[0] + r[0], at[1] + r[1]];
    tips.push(at);
  }
  return tips;
}

/** The weighted chain at t: d, d + t·c, d + t·c + t²·b, … ending at Q(t). Starts at d. */
export function weightedTips(c: Matrix, t: number): Vec2[] {
  const weights = [t * t * t, t * t, t, 1];
  const tips: Vec2[] = [];
  let at: Vec2 = [0, 0];
  for (const i of CHAIN) {
    const r = row(c, i);
    const w = weights[i] ?? 0;
    at = [at[0] + w * r[0], at[1] + w * r[1]];
    tips.push(at);
  }
  return tips;
}

const clean = (x: number): number => Number(x.toPrecision(12)) || 0;

/** C after the tip of chain link `link` (0 = d, 1 = c, 2 = b, 3 = a) moves to `to`. */
export function moveTip(c: Matrix, link: number, to: Vec2): Matrix {
  const before = link === 0 ? ([0, 0] as Vec2) : (chainTips(c)[link - 1] ?? [0, 0]);
  const i = CHAIN[link] ?? 3;
  return c.map((r, k) => (k === i ? [clean(to[0] - before[0]), clean(to[1] - before[1])] : r));
}

/** C with one entry replaced. */
export function withEntry(c: Matrix, i: number, j: number, value: number): Matrix {
  return c.map((r, k) => (k === i ? r.map((x, l) => (l === j ? value : x)) : r));
}

export type ParsedC = { ok: true; value: Matrix } | { ok: false; why: string };

/** Reads `C=ax,ay;bx,by;cx,cy;dx,dy`. */
export function parseCoefficients(raw: string): ParsedC {
  if (raw.length > 400) return { ok: false, why: 'it is far too long.' };
  const rows = raw.split(';');
  if (rows.length !== 4)
    return { ok: false, why: `it needs the 4 rows a; b; c; d, and has ${rows.length}.` };
  const out: number[][] = [];
  for (const [i, text] of rows.entries()) {
    const parts = text.split(',');
    const name = ROW_NAMES[i];
    if (parts.length !== 2) return { ok: false, why: `row ${name} needs two numbers, x,y.` };
    const nums = parts.map(readUrlNumber);
    if (!nums.every(Number.isFinite))
      return { ok: false, why: `row ${name} is not two finite numbers.` };
    if (nums.some((n) => Math.abs(n) > MAX_MAGNITUDE))
      return {
        ok: false,
        why: `row ${name} lies beyond ±${MAX_MAGNITUDE.toLocaleString('en')}.`,
      };
    out.push(nums.map((n) => n || 0));
  }
  return { ok: true, value: out };
}

/** The URL form of the state. */
export function cubicParams(s: CubicState): Record<string, string> {
  return {
    C: s.c.map((r) => r.map(urlText).join(',')).join(';'),
    t: urlText(s.t),
  };
}

/** The state a URL asks for, and polite messages about what was ignored. */
export function parseCubicParams(params: URLSearchParams): Parsed<CubicState> {
  const messages: string[] = [];
  let state = defaultCubicState();
  const cRaw = params.get('C');
  if (cRaw !== null) {
    const parsed = parseCoefficients(cRaw);
    if (parsed.ok) state = { ...state, c: parsed.value };
    else messages.push(`The coefficients C=${quote(cRaw)} were ignored: ${parsed.why}`);
  }
  const t = readParameter(params, 't', 1, messages);
  if (t !== undefined) state = { ...state, t };
  return { value: state, messages };
}
