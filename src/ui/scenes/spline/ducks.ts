/**
 * The spline scene's state and its URL form: the ducks (the points the strip must pass
 * through), which duck the readout looks at, and whether the curvature comb is shown.
 * Parsing never throws: a malformed part falls back to its default with a polite message.
 */
import type { Matrix, Vec2 } from '../../../math';
import { evaluate } from '../../../math';
import { MAX_MAGNITUDE } from '../../kit/numberInput';
import type { Parsed } from '../../kit/urlState';
import { quote, readFlag, readUrlNumber, urlText } from '../../kit/urlState';

export interface SplineState {
  readonly ducks: readonly Vec2[];
  /** Index of the duck the readout describes (the one last focused or dragged). */
  readonly selected: number;
  readonly comb: boolean;
}

/** The opening bench: six ducks bending the strip into a hull-like S. */
export const DEFAULT_DUCKS: readonly Vec2[] = [
  [0, 1.2],
  [2, 2.6],
  [4, 2.8],
  [6, 1.4],
  [8, 0.6],
  [10, 1.8],
];

export function defaultSplineState(): SplineState {
  return { ducks: DEFAULT_DUCKS, selected: 2, comb: false };
}

/** Add and Remove stay within this range; a lofting bench with more ducks gets crowded. */
export const MIN_DUCKS = 5;
export const MAX_DUCKS = 24;
/** A URL may carry more (measuring the spline at 100 or 1000 ducks); two make a straight strip. */
export const MIN_URL_DUCKS = 2;
export const MAX_URL_DUCKS = 1000;

export const duckLabel = (index: number): string => `D${index + 1}`;

export function splineParams(s: SplineState): Record<string, string> {
  const out: Record<string, string> = {
    p: s.ducks.map((d) => `${urlText(d[0])},${urlText(d[1])}`).join(';'),
    duck: String(s.selected + 1),
  };
  if (s.comb) out.comb = '1';
  return out;
}

function parseDucks(raw: string): { ok: true; value: Vec2[] } | { ok: false; why: string } {
  if (raw.length > MAX_URL_DUCKS * 48) return { ok: false, why: 'it is far too long.' };
  const rows = raw.split(';');
  if (rows.length < MIN_URL_DUCKS || rows.length > MAX_URL_DUCKS) {
    return {
      ok: false,
      why: `the strip needs ${MIN_URL_DUCKS} to ${MAX_URL_DUCKS} ducks separated by “;”, and this has ${rows.length}.`,
    };
  }
  const ducks: Vec2[] = [];
  for (const [i, row] of rows.entries()) {
    const parts = row.split(',');
    const nums = parts.map(readUrlNumber);
    if (nums.length !== 2 || !nums.every(Number.isFinite)) {
      return { ok: false, why: `duck ${i + 1} is not two numbers x,y.` };
    }
    if (nums.some((n) => Math.abs(n) > MAX_MAGNITUDE)) {
      return {
        ok: false,
        why: `duck ${i + 1} lies beyond ±${MAX_MAGNITUDE.toLocaleString('en')}.`,
      };
    }
    ducks.push([nums[0]! || 0, nums[1]! || 0]);
  }
  return { ok: true, value: ducks };
}

/** The state a URL asks for (`p=x1,y1;x2,y2;…&duck=3&comb=1`), defaults for what it lacks or garbles. */
export function parseSplineParams(params: URLSearchParams): Parsed<SplineState> {
  const messages: string[] = [];
  const base = defaultSplineState();
  let ducks = base.ducks;
  let selected = base.selected;
  let comb = base.comb;

  const pRaw = params.get('p');
  if (pRaw !== null) {
    const parsed = parseDucks(pRaw);
    if (parsed.ok) {
      ducks = parsed.value;
      selected = Math.min(selected, ducks.length - 1);
    } else messages.push(`The ducks p=${quote(pRaw)} were ignored: ${parsed.why}`);
  }
  const duckRaw = params.get('duck');
  if (duckRaw !== null) {
    const k = /^\s*\d+\s*$/.test(duckRaw) ? Number(duckRaw) : NaN;
    if (k >= 1 && k <= ducks.length) selected = k - 1;
    else
      messages.push(
        `duck=${quote(duckRaw)} was ignored: it names a duck from 1 to ${ducks.length}.`,
      );
  }
  comb = readFlag(params, 'comb', 'show the comb', messages) ?? comb;
  return { value: { ducks, selected, comb }, messages };
}

/**
 * A new duck placed on the strip halfway along the piece after duck `after` (the piece before
 * it for the last duck), so the strip hardly moves when it is added. Returns its index.
 */
export function insertDuck(
  s: SplineState,
  pieces: readonly Matrix[],
): { state: SplineState; index: number } {
  const n = s.ducks.length;
  const piece = Math.min(s.selected, n - 2);
  const c = pieces[piece];
  const a = s.ducks[piece] ?? [0, 0];
  const b = s.ducks[piece + 1] ?? a;
  const at = c ? evaluate(c, 0.5) : [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
  const round = (v: number): number => Math.round(v * 1000) / 1000 || 0;
  const duck: Vec2 = [round(at[0] ?? 0), round(at[1] ?? 0)];
  const ducks = [...s.ducks.slice(0, piece + 1), duck, ...s.ducks.slice(piece + 1)];
  return { state: { ...s, ducks, selected: piece + 1 }, index: piece + 1 };
}

/** Removes the selected duck; the readout moves to its neighbour. */
export function removeDuck(s: SplineState): SplineState {
  const ducks = s.ducks.filter((_, i) => i !== s.selected);
  return { ...s, ducks, selected: Math.min(s.selected, ducks.length - 1) };
}
