/**
 * A legend's swatch: a short line in a function's colour and the dash pattern of its row
 * (solid, dashed, dotted, dash-dot), so the legend reads without colour too.
 */
import { GEOMETRY_DASH_NAMES } from '../../render/palette';
import { h } from '../kit/dom';

/** The swatch of row `row` (patterns repeat every four rows), in `color`. */
export function lineSwatch(row: number, color: string): HTMLElement {
  const swatch = h('span', {
    class: `swatch swatch-${GEOMETRY_DASH_NAMES[row % 4]}`,
    'aria-hidden': 'true',
  });
  swatch.style.setProperty('--swatch-color', color);
  return swatch;
}
