/**
 * The blending functions drawn as curves over a plot frame: each geometry row's in its colour
 * and its dash pattern (a cue besides colour). Shared by the blending plot and the constraint
 * scene's plot of the student's own basis.
 */
import { GEOMETRY_DASHES } from '../palette';
import type { Theme } from '../palette';
import type { Pen } from '../pen';
import type { PlotFrame } from './plotFrame';

/** values[j][i] = B_j(i / (n − 1)), drawn through the frame's X and Y. */
export function drawBlendingCurves(
  pen: Pen,
  values: readonly ArrayLike<number>[],
  frame: Pick<PlotFrame, 'X' | 'Y'>,
  theme: Theme,
): void {
  const k = theme.strokeScale;
  values.forEach((vals, j) => {
    pen.save();
    pen.strokeStyle = theme.geometry[j]!;
    pen.lineWidth = 2.5 * k;
    pen.lineCap = 'round';
    pen.setLineDash(GEOMETRY_DASHES[j]!.map((d) => d * k));
    pen.beginPath();
    for (let i = 0; i < vals.length; i++) {
      const px = frame.X(i / (vals.length - 1));
      const py = frame.Y(vals[i]!);
      if (i === 0) pen.moveTo(px, py);
      else pen.lineTo(px, py);
    }
    pen.stroke();
    pen.restore();
  });
}
