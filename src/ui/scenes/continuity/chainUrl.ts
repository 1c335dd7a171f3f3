/**
 * The continuity scene's URL: `?scene=continuity&level=C1&basis=bezier&g=…|…&t=1.25`, where
 * `g` lists the segments separated by `|`, each as its four rows `x,y;x,y;x,y;x,y` in the
 * basis's order. Parsing never throws: a malformed part is ignored with a polite message and
 * its default used. Pure: runs in Node.
 */
import type { GeometryVector, Vec2 } from '../../../math';
import { CONTINUITY_LEVELS } from '../../../math';
import { MAX_MAGNITUDE } from '../../kit/numberInput';
import type { Parsed } from '../../kit/urlState';
import { quote, readParameter, readUrlNumber, urlText } from '../../kit/urlState';
import type { ChainBasis, ChainState, LevelChoice } from './chainState';
import {
  CHAIN_BASES,
  LEVEL_CHOICES,
  MAX_SEGMENTS,
  MIN_SEGMENTS,
  defaultChainState,
  defaultSegments,
  holdEverywhere,
  levelFallbacks,
  withinBounds,
} from './chainState';

/** Room for MAX_SEGMENTS segments of numbers at full precision (urlText: up to ~22 characters), and no more. */
const MAX_G_LENGTH = MAX_SEGMENTS * 4 * 2 * 24;

type Result<T> = { ok: true; value: T } | { ok: false; why: string };

function parseLevel(raw: string): LevelChoice | undefined {
  const wanted = raw.trim().toLowerCase();
  return LEVEL_CHOICES.find((level) => level.toLowerCase() === wanted);
}

function parsePoint(raw: string, where: string): Result<Vec2> {
  const parts = raw.split(',');
  if (parts.length !== 2) return { ok: false, why: `${where} needs two numbers, x,y.` };
  const nums = parts.map(readUrlNumber);
  if (!nums.every(Number.isFinite))
    return { ok: false, why: `${where} is not two finite numbers.` };
  if (nums.some((v) => Math.abs(v) > MAX_MAGNITUDE)) {
    return { ok: false, why: `${where} lies beyond ±${MAX_MAGNITUDE.toLocaleString('en')}.` };
  }
  return { ok: true, value: [nums[0]! || 0, nums[1]! || 0] };
}

/** The segments of `g`, each four points; at least MIN_SEGMENTS, at most MAX_SEGMENTS. */
export function parseSegments(raw: string): Result<GeometryVector[]> {
  if (raw.length > MAX_G_LENGTH) return { ok: false, why: 'it is far too long.' };
  const parts = raw.split('|');
  if (parts.length < MIN_SEGMENTS) {
    return {
      ok: false,
      why: `it needs at least ${MIN_SEGMENTS} segments separated by “|”, and has ${parts.length}.`,
    };
  }
  if (parts.length > MAX_SEGMENTS) {
    return {
      ok: false,
      why: `it has ${parts.length} segments; at most ${MAX_SEGMENTS} are shown.`,
    };
  }
  const segments: GeometryVector[] = [];
  for (const [k, part] of parts.entries()) {
    const rows = part.split(';');
    if (rows.length !== 4) {
      return {
        ok: false,
        why: `segment ${k + 1} needs 4 points separated by “;”, and has ${rows.length}.`,
      };
    }
    const points: Vec2[] = [];
    for (const [i, row] of rows.entries()) {
      const point = parsePoint(row, `point ${i + 1} of segment ${k + 1}`);
      if (!point.ok) return point;
      points.push(point.value);
    }
    segments.push(points as unknown as GeometryVector);
  }
  return { ok: true, value: segments };
}

/**
 * The state a URL asks for, defaults for whatever it lacks or garbles, and the messages. The
 * level is then made to hold (segment 1 the reference): a hand-written `g` may not obey it,
 * and our own URLs round to 6 decimals, which a G1 direction or a C2 row can notice.
 */
export function parseChainParams(params: URLSearchParams): Parsed<ChainState> {
  const messages: string[] = [];
  const defaults = defaultChainState();

  let basis: ChainBasis = defaults.basis;
  const basisRaw = params.get('basis');
  if (basisRaw !== null) {
    const found = CHAIN_BASES.find((b) => b === basisRaw.trim().toLowerCase());
    if (found) basis = found;
    else
      messages.push(
        `Basis ${quote(basisRaw)} ignored: this scene joins ${CHAIN_BASES.join(' or ')} segments.`,
      );
  }

  let level: LevelChoice = defaults.level;
  const levelRaw = params.get('level');
  if (levelRaw !== null) {
    const found = parseLevel(levelRaw);
    if (found) level = found;
    else
      messages.push(
        `Continuity level ${quote(levelRaw)} ignored; the choices are none, ${CONTINUITY_LEVELS.join(', ')}.`,
      );
  }

  let segments = defaultSegments(basis);
  const gRaw = params.get('g');
  if (gRaw !== null) {
    const parsed = parseSegments(gRaw);
    if (parsed.ok) segments = parsed.value;
    else messages.push(`The geometry g=${quote(gRaw)} was ignored: ${parsed.why}`);
  }

  const n = segments.length;
  const t = readParameter(params, 't', n, messages) ?? Math.min(defaults.t, n);

  // The strongest level the chain can hold without running off the map (see withinBounds).
  for (const candidate of levelFallbacks(level)) {
    const held = holdEverywhere(candidate, basis, segments);
    if (candidate !== 'none' && !withinBounds(held)) continue;
    if (candidate !== level) {
      messages.push(
        `Holding ${level} across these ${n} segments would push points beyond ±${MAX_MAGNITUDE.toLocaleString('en')}, so ${candidate === 'none' ? 'nothing' : candidate} is held instead.`,
      );
    }
    return {
      value: { basis, level: candidate, segments: held, t, playing: false, joint: 0 },
      messages,
    };
  }
  return { value: { ...defaults, t: Math.min(t, defaults.segments.length) }, messages };
}

export function segmentsParam(segments: readonly GeometryVector[]): string {
  return segments.map((g) => g.map((p) => `${urlText(p[0])},${urlText(p[1])}`).join(';')).join('|');
}

/** The URL form of the state (without `scene`, which the app adds). */
export function chainParams(state: ChainState): Record<string, string> {
  return {
    level: state.level,
    basis: state.basis,
    g: segmentsParam(state.segments),
    t: urlText(state.t),
  };
}
