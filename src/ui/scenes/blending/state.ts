/**
 * The blending scene's state: one curve as two figures, in Hermite and in Bezier terms, and
 * which of them the student last changed G in (the URL records G in that basis:
 * `basis=hermite|bezier&g=…&t=…`). Pure: no DOM.
 */
import type { BasisId, GeometryVector } from '../../../math';
import type { CurveFigureState } from '../../parts/curveState';
import { defaultCurveState, withBasis } from '../../parts/curveState';
import type { Parsed } from '../../kit/urlState';
import { curveParams, parseCurveParams } from '../../kit/urlState';

export interface BlendingState {
  /** One figure per family of FAMILIES, in its order: the same curve in each basis. */
  readonly figures: readonly CurveFigureState[];
  /** The basis of the figure the student last changed G in. */
  readonly edited: BasisId;
}

/** The two figures, left to right. */
export const FAMILIES: readonly BasisId[] = ['hermite', 'bezier'];

/**
 * An S-bend lifted off the origin, so the first weighted row B1·P1 is an arrow
 * of its own: the lab's curve moved by (1, 1).
 */
const DEFAULT_BEZIER: GeometryVector = [
  [1, 1],
  [2, 4],
  [6, 5],
  [7, 2],
];

function defaultCurve(): CurveFigureState {
  return { ...defaultCurveState('bezier'), geometry: DEFAULT_BEZIER, showVelocity: false };
}

/** Every figure showing `state` in its own basis, as if G had been edited in `state`'s. */
function linked(state: CurveFigureState, edited: BasisId): BlendingState {
  return { figures: FAMILIES.map((id) => withBasis(state, id)), edited };
}

/** What Reset puts back. */
export const defaultBlendingState = (): BlendingState => {
  const state = defaultCurve();
  return linked(state, state.basis);
};

/** The curve a URL asks for; not the lab's defaults: this scene opens on its own curve, off the origin. */
export function parseBlendingParams(params: URLSearchParams): Parsed<BlendingState> {
  const parsed = parseCurveParams(params);
  const { basis: givenBasis = 'bezier', geometry, t } = parsed.value;
  const base = defaultCurve();
  const given: CurveFigureState = geometry
    ? { ...base, basis: givenBasis, geometry, t: t ?? base.t }
    : { ...base, t: t ?? base.t };
  // A URL in some other basis (Catmull-Rom, B-spline) is recorded back as Bezier.
  const state = linked(given, given.basis === 'hermite' ? 'hermite' : 'bezier');
  const figures = state.figures.map((f) => ({ ...f, showHull: f.basis === 'bezier' }));
  return { value: { ...state, figures }, messages: parsed.messages };
}

/** The URL form: the curve in the basis last edited. */
export function blendingParams(s: BlendingState): Record<string, string> {
  const figure = s.figures[FAMILIES.indexOf(s.edited)] ?? s.figures[0]!;
  return curveParams(s.edited, figure.geometry, figure.t);
}
