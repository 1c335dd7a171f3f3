/**
 * A curve view with room for a scene's own marks (de Casteljau's levels, the
 * tangent arrows, a tip-to-tail sum): the shared curve view with an underlay and
 * an overlay drawn with its camera, and the scene's own legend (none when the
 * scene captions the figure itself).
 */
import type { CurveFigureState } from './curveState';
import type { CurveLayer, CurveView, CurveViewOptions } from './curveView';
import { createCurveView } from './curveView';
import type { Store } from '../kit/store';

export type FigureLayer = CurveLayer;

export interface FigureViewOptions extends Omit<CurveViewOptions, 'legend'> {
  /** The legend under the picture (plain text); none when the scene captions it itself. */
  readonly legend?: (s: CurveFigureState) => string;
}

export type FigureView = CurveView;

export function createFigureView(
  store: Store<CurveFigureState>,
  options: FigureViewOptions,
): FigureView {
  return createCurveView(store, { ...options, legend: options.legend ?? null });
}
