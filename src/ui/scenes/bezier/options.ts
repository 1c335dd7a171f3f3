/**
 * The Bezier scene's state — the curve, and what the scene shows besides it (de Casteljau's
 * construction, the tangents' length) — and its URL form: the curve's `g` and `t`, and
 * `hull`, `casteljau`, `velocity` (0 or 1) and `tangents` (full or third). Parsing never
 * throws. Pure.
 */
import type { CurveFigureState } from '../../parts/curveState';
import { curveSceneRules, parseCurveScene } from '../../parts/curveScene';
import type { Parsed } from '../../kit/urlState';
import { curveParams, quote } from '../../kit/urlState';
import type { TangentLength } from './bezierMarks';

export interface BezierOptions {
  readonly casteljau: boolean;
  readonly tangents: TangentLength;
}

export interface BezierState extends CurveFigureState, BezierOptions {}

export const DEFAULT_OPTIONS: BezierOptions = { casteljau: true, tangents: 'third' };

/** What the scene draws besides the curve: its options, the hull and the velocity. */
export type BezierDisplay = BezierOptions & Pick<CurveFigureState, 'showHull' | 'showVelocity'>;

export function defaultBezierState(): BezierState {
  return { ...curveSceneRules('bezier').defaults('bezier'), ...DEFAULT_OPTIONS };
}

/** The curve, in Bezier terms, and what is drawn besides it. */
export function parseBezierParams(params: URLSearchParams): Parsed<BezierState> {
  const curve = parseCurveScene('bezier', params);
  const display = parseBezierDisplay(params);
  return {
    value: { ...curve.value, ...display.value },
    messages: [...curve.messages, ...display.messages],
  };
}

/** `hull`, `casteljau`, `velocity` (0 or 1) and `tangents` (full or third), politely. */
export function parseBezierDisplay(params: URLSearchParams): Parsed<BezierDisplay> {
  const base = defaultBezierState();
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
  const casteljau = flag('casteljau', DEFAULT_OPTIONS.casteljau);
  const value: BezierDisplay = {
    showHull: flag('hull', base.showHull),
    showVelocity: flag('velocity', base.showVelocity),
    casteljau,
    tangents,
  };
  return { value, messages };
}

/** The URL form of the state: what differs from the defaults besides the curve. */
export function bezierParams(s: BezierState): Record<string, string> {
  const params: Record<string, string> = curveParams('bezier', s.geometry, s.t);
  if (!s.showHull) params.hull = '0';
  if (s.showVelocity) params.velocity = '1';
  if (!s.casteljau) params.casteljau = '0';
  if (s.tangents !== DEFAULT_OPTIONS.tangents) params.tangents = s.tangents;
  return params;
}
