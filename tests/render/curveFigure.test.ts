import { describe, expect, it } from 'vitest';
import { basis, coefficients, evaluate, geometryMatrix } from '../../src/math';
import type { GeometryVector, Vec2 } from '../../src/math';
import type { Camera } from '../../src/render/camera';
import { worldToScreen } from '../../src/render/camera';
import type { CurveMarks } from '../../src/render/curveFigure';
import { drawCurveFigure } from '../../src/render/curveFigure';
import { LIGHT_THEME, projectorTheme } from '../../src/render/palette';
import { recordingPen } from './recordingPen';

const cam: Camera = { centerX: 3, centerY: 2, scale: 40, width: 400, height: 300 };
const G: GeometryVector = [
  [0, 0],
  [1, 3],
  [5, 4],
  [6, 1],
];

function marks(over: Partial<CurveMarks> = {}): CurveMarks {
  const c = coefficients(basis('bezier').matrix, geometryMatrix(G));
  const samples = new Float64Array(22);
  for (let i = 0; i <= 10; i++) samples.set(evaluate(c, i / 10), 2 * i);
  return { polygon: G, hull: false, c, samples, t: 0.3, velocity: false, ...over };
}
const scr = (p: readonly number[]): Vec2 => worldToScreen(cam, p[0]!, p[1]!);

describe('drawCurveFigure', () => {
  it('Bezier: the dashed control polygon through the four points, then the curve, then Q(t)', () => {
    const pen = recordingPen();
    drawCurveFigure(pen, cam, LIGHT_THEME, marks());
    const strokes = pen.calls('stroke');
    expect(strokes[0]!.style).toMatchObject({
      strokeStyle: LIGHT_THEME.polygon,
      lineDash: [6, 5],
      lineWidth: 1.25,
    });
    const polygon = pen.calls().slice(0, pen.calls().indexOf(strokes[0]!));
    const points = polygon.filter((c) => c.op === 'moveTo' || c.op === 'lineTo');
    expect(points.map((c) => c.args)).toEqual(G.map(scr));
    expect(strokes[1]!.style).toMatchObject({ strokeStyle: LIGHT_THEME.curve, lineWidth: 3 });
    // No hull was asked for: nothing filled before the moving point.
    expect(pen.calls('fill')).toHaveLength(1);
    const [label] = pen.calls('fillText').slice(-1);
    expect(label!.args[0]).toBe('Q(0.3)');
    const q = scr(evaluate(marks().c, 0.3));
    expect(pen.calls('arc').at(-1)!.args.slice(0, 2)).toEqual(q);
  });

  it('shades the convex hull first when asked', () => {
    const pen = recordingPen();
    drawCurveFigure(pen, cam, LIGHT_THEME, marks({ hull: true }));
    const [hull] = pen.calls('fill');
    expect(hull!.style.fillStyle).toBe(LIGHT_THEME.hull);
    expect(pen.calls().indexOf(hull!)).toBeLessThan(pen.calls().indexOf(pen.calls('stroke')[0]!));
  });

  it('Hermite: each tangent an arrow in its row’s colour, and no polygon', () => {
    const H: GeometryVector = [
      [0, 0],
      [6, 1],
      [3, 9],
      [3, -9],
    ];
    const c = coefficients(basis('hermite').matrix, geometryMatrix(H));
    const tangents = [
      { row: 2, from: H[0], to: [1, 3] as Vec2 },
      { row: 3, from: [5, 4] as Vec2, to: H[1] },
    ];
    const pen = recordingPen();
    const k = projectorTheme(LIGHT_THEME).strokeScale;
    drawCurveFigure(pen, cam, projectorTheme(LIGHT_THEME), marks({ c, tangents }));
    const shafts = pen.calls('stroke').slice(0, 2);
    expect(shafts.map((s) => s.style.strokeStyle)).toEqual([
      LIGHT_THEME.geometry[2],
      LIGHT_THEME.geometry[3],
    ]);
    expect(shafts.every((s) => s.style.lineWidth === 2 * k)).toBe(true);
    expect(pen.calls('moveTo')[0]!.args).toEqual(scr(H[0]));
    expect(pen.calls('stroke').some((s) => s.style.lineDash.length > 0)).toBe(false);
  });

  it('the velocity: a dashed arrow from Q(t), a third of Q′(t) long', () => {
    const pen = recordingPen();
    drawCurveFigure(pen, cam, LIGHT_THEME, marks({ velocity: true }));
    const arrow = pen.calls('stroke').find((s) => s.style.strokeStyle === LIGHT_THEME.velocity);
    expect(arrow!.style.lineDash).toEqual([7, 4]);
    expect(arrow!.style.lineWidth).toBe(2.25);
    const from = pen.calls()[pen.calls().indexOf(arrow!) - 2]!;
    expect(from.op).toBe('moveTo');
    expect(from.args).toEqual(scr(evaluate(marks().c, 0.3)));
  });
});
