/**
 * The scene's one curve, a circle of radius 2 about the origin, in the slide's three forms:
 * explicit halves y = ±√(4 − x²), implicit f(x, y) = x² + y² − 4 = 0, parametric
 * (f(u), g(u)) = (2 cos u, 2 sin u). Also the scene's URL state. Pure: no DOM.
 */
import type { Vec2 } from '../../../math';
import { MAX_MAGNITUDE } from '../../kit/numberInput';
import type { Parsed } from '../../kit/urlState';
import { quote, readUrlNumber } from '../../kit/urlState';

export const RADIUS = 2;
export const TAU = 2 * Math.PI;
/** The vertical line may go this far either side: far enough to leave the circle behind. */
export const C_LIMIT = 5;

/** The y values where the vertical line x = c meets the circle, top first (none, one or two). */
export function explicitValues(c: number): number[] {
  const d = RADIUS * RADIUS - c * c;
  if (d < 0) return [];
  if (d === 0) return [0];
  const y = Math.sqrt(d);
  return [y, -y];
}

/** f(x, y) = x² + y² − 4: negative inside, zero on the curve, positive outside. */
export const implicitValue = (x: number, y: number): number => x * x + y * y - RADIUS * RADIUS;

/** (f(u), g(u)) = (2 cos u, 2 sin u). */
export const parametricPoint = (u: number): Vec2 => [RADIUS * Math.cos(u), RADIUS * Math.sin(u)];

/** The explicit halves as polylines, sampled densely near x = ±2 where they turn vertical. */
const HALF_SAMPLES = 120;
const UPPER_HALF: readonly Vec2[] = Array.from({ length: HALF_SAMPLES + 1 }, (_, i) => {
  const x = RADIUS * Math.cos((Math.PI * i) / HALF_SAMPLES);
  return [x, Math.sqrt(Math.max(0, RADIUS * RADIUS - x * x))];
});
export const EXPLICIT_HALVES: readonly [readonly Vec2[], readonly Vec2[]] = [
  UPPER_HALF,
  UPPER_HALF.map(([x, y]): Vec2 => [x, -y]),
];

/** The u of the curve point nearest `p` (the angle of p), in [0, 2π). */
export function parameterOf(p: Vec2): number {
  const u = Math.atan2(p[1], p[0]);
  return u < 0 ? u + TAU : u;
}

export interface RepresentationsState {
  /** The vertical line x = c of the explicit view. */
  readonly c: number;
  /** The parameter of the moving point, 0 ≤ u ≤ 2π. */
  readonly u: number;
  /** The probe of the implicit view. */
  readonly probe: Vec2;
  readonly playing: boolean;
}

export function defaultRepresentationsState(): RepresentationsState {
  return { c: 1, u: 1, probe: [1.5, 1], playing: false };
}

const round = (x: number, places = 6): number => Math.round(x * 10 ** places) / 10 ** places || 0;

export function representationsParams(s: RepresentationsState): Record<string, string> {
  return {
    c: String(round(s.c)),
    u: String(round(s.u, 4)),
    probe: `${round(s.probe[0])},${round(s.probe[1])}`,
  };
}

const number = readUrlNumber;

/** `c`, `u` and `probe` from the URL; each malformed one falls back with a polite message. */
export function parseRepresentationsParams(params: URLSearchParams): Parsed<RepresentationsState> {
  const messages: string[] = [];
  const base = defaultRepresentationsState();
  let { c, u, probe } = base;
  const cRaw = params.get('c');
  if (cRaw !== null) {
    const v = number(cRaw);
    if (Number.isFinite(v) && Math.abs(v) <= C_LIMIT) c = v || 0;
    else
      messages.push(`c=${quote(cRaw)} was ignored: c is a number from −${C_LIMIT} to ${C_LIMIT}.`);
  }
  const uRaw = params.get('u');
  if (uRaw !== null) {
    const v = number(uRaw);
    if (Number.isFinite(v) && v >= 0 && v <= TAU + 1e-9) u = Math.min(v, TAU) || 0;
    else messages.push(`u=${quote(uRaw)} was ignored: u is a number from 0 to 2π ≈ 6.283.`);
  }
  const pRaw = params.get('probe');
  if (pRaw !== null) {
    const parts = pRaw.split(',').map(number);
    if (
      parts.length === 2 &&
      parts.every((v) => Number.isFinite(v) && Math.abs(v) <= MAX_MAGNITUDE)
    ) {
      probe = [parts[0]! || 0, parts[1]! || 0];
    } else messages.push(`probe=${quote(pRaw)} was ignored: the probe is two numbers x,y.`);
  }
  return { value: { c, u, probe, playing: false }, messages };
}
