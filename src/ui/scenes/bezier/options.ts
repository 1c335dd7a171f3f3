/**
 * What the Bezier scene shows besides the curve state, and its URL form: `hull`, `casteljau`,
 * `velocity` (0 or 1) and `tangents` (full or third). Parsing never throws. Pure.
 */
import { quote } from '../../kit/urlState';
import type { TangentLength } from './bezierMarks';

export interface BezierOptions {
  readonly casteljau: boolean;
  readonly tangents: TangentLength;
}

export const DEFAULT_OPTIONS: BezierOptions = { casteljau: true, tangents: 'third' };

/** Reads `hull`, `casteljau`, `velocity` (0 or 1) and `tangents` (full or third), politely. */
export function parseBezierOptions(params: URLSearchParams): {
  options: BezierOptions;
  hull: boolean;
  velocity: boolean;
  messages: string[];
} {
  const messages: string[] = [];
  const flag = (name: string, fallback: boolean): boolean => {
    const raw = params.get(name);
    if (raw === null) return fallback;
    if (raw === '0' || raw === '1') return raw === '1';
    messages.push(`${name}=${quote(raw)} was ignored: use 1 to show it or 0 to hide it.`);
    return fallback;
  };
  const rawTangents = params.get('tangents');
  let tangents = DEFAULT_OPTIONS.tangents;
  if (rawTangents === 'full' || rawTangents === 'third') tangents = rawTangents;
  else if (rawTangents !== null)
    messages.push(`tangents=${quote(rawTangents)} was ignored: the choices are full and third.`);
  return {
    options: { casteljau: flag('casteljau', DEFAULT_OPTIONS.casteljau), tangents },
    hull: flag('hull', true),
    velocity: flag('velocity', false),
    messages,
  };
}
