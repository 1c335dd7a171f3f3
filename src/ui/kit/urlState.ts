/**
 * The URL contract of PRODUCT.md: `?scene=<id>&basis=…&g=x1,y1;…;x4,y4&t=…`.
 * Parsing never throws: each malformed part falls back to its default and
 * yields a polite message naming what was ignored. Pure: runs in Node.
 */
import type { BasisId, GeometryVector } from '../../math';
import { BASIS_IDS, isBasisId } from '../../math';
import { MAX_MAGNITUDE } from './numberInput';

export interface CurveParams {
  readonly basis?: BasisId;
  readonly geometry?: GeometryVector;
  readonly t?: number;
}

export interface Parsed<T> {
  readonly value: T;
  readonly messages: readonly string[];
}

/** Shortens what the user gave, for quoting it back safely (it is only ever textContent). */
export function quote(raw: string, max = 24): string {
  // Control characters and lone surrogates would read as garbage (or nothing): drop them.
  // Counted in code points, so the cut never splits an emoji into a lone half.
  const clean = Array.from(raw).filter((ch) => {
    const code = ch.codePointAt(0) ?? 0;
    return code >= 32 && code !== 127 && !(code >= 0xd800 && code <= 0xdfff);
  });
  return `“${clean.length > max ? `${clean.slice(0, max).join('')}…` : clean.join('')}”`;
}

/**
 * A number as the URL writes it: decimal notation only. `Number()` alone would also take
 * `0x10`, `0b1`, `Infinity` and an empty string (as 0); those are not what a link carries.
 * Not-a-number comes back as NaN, for the caller to refuse with its own message.
 */
export function readUrlNumber(raw: string): number {
  return /^\s*[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?\s*$/i.test(raw) ? Number(raw) || 0 : NaN;
}

/**
 * A switch, 1 or 0 (`frame=1`): undefined when the URL has none, or when it is something else,
 * which adds a polite message saying what 1 means.
 */
export function readFlag(
  params: URLSearchParams,
  key: string,
  meaning: string,
  messages: string[],
): boolean | undefined {
  const raw = params.get(key);
  if (raw === null) return undefined;
  if (raw === '0' || raw === '1') return raw === '1';
  messages.push(`${key}=${quote(raw)} was ignored: it is 1 (${meaning}) or 0.`);
  return undefined;
}

/**
 * A parameter from 0 to `max` (t along a curve or a chain): undefined when the URL has none,
 * or when it is not such a number, which adds a polite message naming it.
 */
export function readParameter(
  params: URLSearchParams,
  key: string,
  max: number,
  messages: string[],
): number | undefined {
  const raw = params.get(key);
  if (raw === null) return undefined;
  const value = readUrlNumber(raw);
  if (value >= 0 && value <= max) return value;
  messages.push(`${key}=${quote(raw)} was ignored: ${key} is a number from 0 to ${max}.`);
  return undefined;
}

/**
 * A key given more than once (`t=0.2&t=0.9`): every parser reads the first value, so the
 * others are ignored, and said to be.
 */
export function repeatedKeyMessages(params: URLSearchParams): string[] {
  const seen = new Map<string, number>();
  for (const key of params.keys()) seen.set(key, (seen.get(key) ?? 0) + 1);
  const messages: string[] = [];
  for (const [key, count] of seen) {
    if (count < 2) continue;
    const first = params.get(key) ?? '';
    messages.push(
      `${quote(key, 12)} was given ${count} times; the first value, ${quote(first)}, is used and the others were ignored.`,
    );
  }
  return messages;
}

/** Reads `basis`, `g` and `t`. `g` is read in the order of the basis it comes with. */
export function parseCurveParams(params: URLSearchParams): Parsed<CurveParams> {
  const messages: string[] = [];
  const out: { basis?: BasisId; geometry?: GeometryVector; t?: number } = {};

  const basisRaw = params.get('basis');
  if (basisRaw !== null) {
    if (isBasisId(basisRaw)) out.basis = basisRaw;
    else
      messages.push(
        `Unknown basis ${quote(basisRaw)} ignored; the choices are ${BASIS_IDS.join(', ')}.`,
      );
  }

  const gRaw = params.get('g');
  if (gRaw !== null) {
    const g = parseGeometry(gRaw);
    if (g.ok) out.geometry = g.value;
    else messages.push(`The geometry g=${quote(gRaw)} was ignored: ${g.why}`);
  }

  const t = readParameter(params, 't', 1, messages);
  if (t !== undefined) out.t = t;
  return { value: out, messages };
}

function parseGeometry(
  raw: string,
): { ok: true; value: GeometryVector } | { ok: false; why: string } {
  const rows = parseGeometryRows(raw, 2);
  return rows.ok ? { ok: true, value: rows.value as unknown as GeometryVector } : rows;
}

const COORDINATES = { 2: 'two numbers, x,y', 3: 'three numbers, x,y,z' } as const;

/**
 * The four rows of `g`, each `columns` numbers (x,y in the plane; x,y,z in space, `dim=3`), or
 * why not, in words for the message.
 */
export function parseGeometryRows(
  raw: string,
  columns: 2 | 3,
): { ok: true; value: readonly number[][] } | { ok: false; why: string } {
  if (raw.length > 200 * columns) return { ok: false, why: 'it is far too long.' };
  const rows = raw.split(';');
  if (rows.length !== 4)
    return { ok: false, why: `it needs 4 points separated by “;”, and has ${rows.length}.` };
  const points: number[][] = [];
  for (const [i, row] of rows.entries()) {
    const parts = row.split(',');
    if (parts.length !== columns)
      return { ok: false, why: `point ${i + 1} needs ${COORDINATES[columns]}.` };
    const nums = parts.map(readUrlNumber);
    if (!nums.every(Number.isFinite))
      return {
        ok: false,
        why: `point ${i + 1} is not ${columns === 2 ? 'two' : 'three'} finite numbers.`,
      };
    if (nums.some((n) => Math.abs(n) > MAX_MAGNITUDE)) {
      return {
        ok: false,
        why: `point ${i + 1} lies beyond ±${MAX_MAGNITUDE.toLocaleString('en')}.`,
      };
    }
    points.push(nums.map((n) => (n === 0 ? 0 : n)));
  }
  return { ok: true, value: points };
}

/**
 * A number as the URL keeps it: the shortest decimal that reads back within 4 units in the
 * last place of the number itself. So a link restores the state to a few parts in 10^16 —
 * every digit the page shows and every verdict taken from it (a joint 1.5e-8 from continuous
 * stays so; continuity's tolerance is 10^-8 of the chain's size) — while float noise from
 * arithmetic (6.499999999999999 for 6.5) is not written out. -0 is written 0.
 */
export function urlText(x: number): string {
  if (x === 0 || !Number.isFinite(x)) return '0';
  const slack = 4 * Math.abs(x) * Number.EPSILON;
  for (let digits = 1; digits < 17; digits++) {
    const near = Number(x.toPrecision(digits));
    if (Math.abs(near - x) <= slack) return String(near);
  }
  return String(x);
}

/** The URL form of a curve's state. */
export function curveParams(
  basis: BasisId,
  geometry: GeometryVector,
  t: number,
): Record<string, string> {
  return {
    basis,
    g: geometry.map((p) => `${urlText(p[0])},${urlText(p[1])}`).join(';'),
    t: urlText(t),
  };
}
