/** The cubic's picture: the rows of C tip to tail, the curve, the weighted sum and Q(t). */
import { describe, expect, it } from 'vitest';
import type { Matrix, Vec2 } from '../../src/math';
import { evaluate, sampleCurve, velocity } from '../../src/math';
import type { Camera } from '../../src/render/camera';
import { worldToScreen } from '../../src/render/camera';
import { LIGHT_THEME } from '../../src/render/palette';
import type { CubicPicture } from '../../src/render/pictures/cubicChain';
import { drawCubicPicture } from '../../src/render/pictures/cubicChain';
import { RecordingPen, passesThrough } from './recordingPen';

const th = LIGHT_THEME;
const cam: Camera = { centerX: 5, centerY: 2, scale: 30, width: 480, height: 360 };
const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
/** Rows a, b, c, d of the constraints scene's opening curve. */
const C: Matrix = [
  [2, 6],
  [-3, -9],
  [6, 0],
  [2, 4],
];
const TIPS: Vec2[] = [
  [2, 4],
  [8, 4],
  [5, -5],
  [7, 1],
];

function picture(t: number, showSum: boolean): CubicPicture {
  const v = velocity(C, t);
  return {
    tips: TIPS,
    rows: [3, 2, 1, 0],
    names: ['a', 'b', 'c', 'd'],
    samples: sampleCurve(C, new Float64Array(402)),
    t,
    q: evaluate(C, t) as unknown as Vec2,
    velocity: [v[0]!, v[1]!],
    weighted: showSum
      ? [
          [2, 4],
          [2 + 6 * t, 4],
          [2 + 6 * t - 3 * t * t, 4 - 9 * t * t],
          evaluate(C, t) as unknown as Vec2,
        ]
      : undefined,
  };
}

describe('the cubic picture', () => {
  it('lays the rows tip to tail and names each link at its middle', () => {
    const pen = new RecordingPen();
    drawCubicPicture(pen, cam, th, picture(0.5, false));
    // d from the origin, thin and dashed.
    const d = pen.strokes(th.polygon)[0]!;
    expect(d.subpaths[0]![0]).toEqual(scr([0, 0]));
    expect(d.style.lineDash).toEqual([4, 4]);
    for (const [link, name, row] of [
      [1, 'c', 2],
      [2, 'b', 1],
      [3, 'a', 0],
    ] as const) {
      const [from, to] = [TIPS[link - 1]!, TIPS[link]!];
      const shaft = pen.strokes(th.geometry[row]).find((m) => passesThrough(m, scr(from)))!;
      expect(shaft.style.globalAlpha).toBe(0.55);
      const label = pen.label(name)!;
      const mid = scr([(from[0] + to[0]) / 2, (from[1] + to[1]) / 2]);
      expect([label.x, label.y]).toEqual([mid[0] + 6, mid[1] - 4]);
      expect(label.style.fillStyle).toBe(th.geometry[row]);
    }
    expect(pen.depth).toBe(0);
  });

  it('draws the curve from Q(0) = d to Q(1)', () => {
    const pen = new RecordingPen();
    drawCubicPicture(pen, cam, th, picture(0.5, false));
    const curve = pen.strokes(th.curve).find((m) => m.subpaths[0]?.length === 201)!;
    expect(curve.subpaths[0]![0]).toEqual(scr([2, 4]));
    expect(passesThrough(curve, scr([7, 1]), 1e-6)).toBe(true);
  });

  it('sums the weighted links to Q(t) only when asked', () => {
    const shaftsOf = (pen: RecordingPen) =>
      [0, 1, 2].flatMap((row) =>
        pen.strokes(th.geometry[row]).filter((m) => m.style.lineWidth === 2.5),
      );
    const off = new RecordingPen();
    drawCubicPicture(off, cam, th, picture(0.5, false));
    expect(shaftsOf(off)).toHaveLength(0);
    const on = new RecordingPen();
    drawCubicPicture(on, cam, th, picture(0.5, true));
    expect(shaftsOf(on)).toHaveLength(3);
  });

  it('marks Q(t) with its name and its velocity at a third', () => {
    const pen = new RecordingPen();
    const p = picture(0.25, true);
    drawCubicPicture(pen, cam, th, p);
    const q = scr(p.q);
    const label = pen.label('Q(0.25)')!;
    expect([label.x, label.y]).toEqual([q[0] + 10, q[1] + 20]);
    const heads = pen.fills(th.velocity);
    expect(heads[0]!.subpaths[0]![0]).toEqual(
      scr([p.q[0] + p.velocity[0] / 3, p.q[1] + p.velocity[1] / 3]),
    );
  });
});
