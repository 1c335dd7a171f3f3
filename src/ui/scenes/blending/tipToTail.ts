/**
 * Q(t) = B1(t)·G1 + … + B4(t)·G4 of a curve figure's state, as the blending scene adds it tip
 * to tail from the origin (drawn by render/pictures/tipToTail.ts) and writes it out.
 */
import type { Vec2 } from '../../../math';
import { basis } from '../../../math';
import { weightedSum } from '../../../math/weightedSum';
import type { WeightedSum } from '../../../math/weightedSum';
import type { Camera } from '../../../render/camera';
import type { Theme } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import { drawTipToTailSum } from '../../../render/pictures/tipToTail';
import type { CurveFigureState } from '../../parts/curveState';
import { handlesOf } from '../../parts/curveState';

export function sumOf(s: CurveFigureState): WeightedSum {
  return weightedSum(basis(s.basis).matrix, s.geometry, s.t);
}

/** The origin and every partial sum: what a fit must keep in view. */
export function tipToTailPoints(s: CurveFigureState): readonly Vec2[] {
  return sumOf(s).partial;
}

/** The sum drawn over the curve figure (a layer of the blending scene's curve views). */
export function drawTipToTail(pen: Pen, cam: Camera, th: Theme, s: CurveFigureState): void {
  const { weights, partial } = sumOf(s);
  drawTipToTailSum(pen, cam, th, {
    weights,
    partial,
    names: basis(s.basis).labels,
    handles: handlesOf(s.basis, s.geometry).map((hd) => hd.position),
  });
}
