/** Q(t) built tip to tail: the weighted rows from O, their weights, the joints. */
import { describe, expect, it } from 'vitest';
import type { GeometryVector, Vec2 } from '../../src/math';
import { basis } from '../../src/math';
import { weightedSum } from '../../src/math/weightedSum';
import type { Camera } from '../../src/render/camera';
import { worldToScreen } from '../../src/render/camera';
import { LIGHT_THEME } from '../../src/render/palette';
import { drawTipToTailSum } from '../../src/render/pictures/tipToTail';
import { RecordingPen, hasArcAt, passesThrough } from './recordingPen';

const th = LIGHT_THEME;
const cam: Camera = { centerX: 3, centerY: 2, scale: 60, width: 600, height: 400 };
const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
const G: GeometryVector = [
  [3, 1],
  [2, 4],
  [4, 4],
  [6, 1],
];
const sum = weightedSum(basis('bezier').matrix, G, 0.3);

function draw(): RecordingPen {
  const pen = new RecordingPen();
  drawTipToTailSum(pen, cam, th, {
    weights: sum.weights,
    partial: sum.partial,
    names: basis('bezier').labels,
    handles: G,
  });
  return pen;
}

describe('the tip-to-tail sum', () => {
  it('starts each weighted row where the last ended, in the row’s colour', () => {
    const pen = draw();
    for (let j = 0; j < 4; j++) {
      const shaft = pen.strokes(th.geometry[j])[0]!;
      expect(shaft.subpaths[0]![0]).toEqual(scr(sum.partial[j]!));
      expect(passesThrough(shaft, scr(sum.partial[j + 1]!), 20)).toBe(true);
    }
    expect(pen.depth).toBe(0);
  });

  it('writes each long enough term’s weight, "0.343·P1"', () => {
    const pen = draw();
    const label = pen.label(`0.343·P1`)!;
    expect(label.style.fillStyle).toBe(th.geometry[0]);
    // P4's weight at t = 0.3 is 0.027: its arrow is too short to name.
    expect(pen.labels().some((t) => t.text.endsWith('·P4'))).toBe(false);
  });

  it('marks O and the joints between the terms', () => {
    const pen = draw();
    const o = pen.label('O')!;
    expect(o.style.fillStyle).toBe(th.point);
    expect(hasArcAt(pen.arcsOf('fill', th.point), scr([0, 0]))).toBe(true);
    const joints = pen.arcsOf('fill', th.label);
    expect(joints).toHaveLength(3);
    for (let j = 1; j < 4; j++) expect(hasArcAt(joints, scr(sum.partial[j]!))).toBe(true);
  });
});
