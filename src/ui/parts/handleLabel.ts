/**
 * A handle's name beside it (P1, R4, D3): up and to the right as a rule, in another corner
 * when that would run off the canvas or over the axis names — P4 at a phone's right edge.
 */
import type { Vec2 } from '../../math';
import type { Camera } from '../../render/camera';
import type { Box } from '../../render/labelPlacement';
import { placeLabel } from '../../render/labelPlacement';
import type { Theme } from '../../render/palette';
import type { Pen } from '../../render/pen';
import { haloText } from '../../render/shapes';
import { textWidth } from '../kit/textWidth';

export function drawHandleLabel(
  pen: Pen,
  cam: Camera,
  th: Theme,
  label: { readonly text: string; readonly color: string },
  at: Vec2,
  avoid: readonly Box[],
): void {
  const k = th.strokeScale;
  const font = `700 ${th.fontSize + 2}px ${th.fontFamily}`;
  const spot = placeLabel(
    at,
    textWidth(label.text, font),
    th.fontSize + 2,
    { dx: 10 * k, dy: 6 * k },
    cam,
    avoid,
  );
  haloText(pen, label.text, spot.x, spot.y, label.color, th.background, font);
}
