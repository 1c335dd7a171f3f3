/** The constraints scene's pictures: the plot of the student's basis, and the curve it draws. */
import { describe, expect, it } from 'vitest';
import type { Vec2 } from '../../src/math';
import { Rational, basis, sampleBlending } from '../../src/math';
import type { Camera } from '../../src/render/camera';
import { worldToScreen } from '../../src/render/camera';
import { GEOMETRY_DASHES, LIGHT_THEME } from '../../src/render/palette';
import { drawBasisCurve, drawNoCurve } from '../../src/render/pictures/basisCurve';
import { drawBasisPlot } from '../../src/render/plots/basisPlot';
import { RecordingPen, hasArcAt } from './recordingPen';

const th = LIGHT_THEME;

describe('the plot of the student’s basis', () => {
  const W = 400;
  const H = 240;
  const blending = sampleBlending(basis('hermite').matrix, 121);
  const ts = [Rational.of(0), Rational.of(1, 2), Rational.of(1)];
  const pen = new RecordingPen();
  drawBasisPlot(pen, W, H, th, { blending, ts });
  const x0 = th.fontSize * 3.2;
  const X = (t: number): number => x0 + t * (W - 14 - x0);

  it('marks every constraint’s t with a dashed line and its exact value', () => {
    const marks = pen.strokes(th.axis).filter((m) => m.style.lineDash.join() === '3,4');
    expect(marks.map((m) => m.subpaths[0]![0]![0])).toEqual(
      [0, 0.5, 1].map((t) => Math.round(X(t)) + 0.5),
    );
    expect(pen.label('t = 1/2')!.style.textAlign).toBe('center');
    expect(pen.label('t = 0')!.style.textAlign).toBe('left');
    expect(pen.label('t = 1')!.style.textAlign).toBe('right');
  });

  it('draws one curve per row in its colour and dash', () => {
    for (let j = 0; j < 4; j++) {
      const curve = pen.strokes(th.geometry[j]).find((m) => m.subpaths[0]?.length === 121)!;
      expect(curve.style.lineDash).toEqual([...GEOMETRY_DASHES[j]!]);
      expect(curve.subpaths[0]![0]![0]).toBe(X(0));
    }
    expect(pen.label('t')!.x).toBe(X(0.5));
    expect(pen.depth).toBe(0);
  });
});

describe('the curve of the student’s basis', () => {
  const cam: Camera = { centerX: 0, centerY: 0, scale: 40, width: 400, height: 300 };
  const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
  const samples = new Float64Array([0, 0, 1, 1, 2, 0]);

  it('draws each derivative row from Q(t) to its tip, ringed where it is taken', () => {
    const pen = new RecordingPen();
    drawBasisCurve(pen, cam, th, {
      samples,
      vectors: [{ row: 2, anchor: [1, 1], tip: [2, 2] }],
      realTangent: undefined,
    });
    const ring = pen.arcsOf('stroke', th.geometry[2]).filter((a) => a.r === 4.5);
    expect(hasArcAt(ring, scr([1, 1]))).toBe(true);
    const head = pen.fills(th.geometry[2])[0]!;
    expect(head.subpaths[0]![0]).toEqual(scr([2, 2]));
    expect(pen.strokes(th.geometry[2])[0]!.style.lineDash).toEqual([2, 4]);
    expect(pen.label("real Q'(0)")).toBeUndefined();
  });

  it('shows the curve’s real Q′(0) beside the slide’s row', () => {
    const pen = new RecordingPen();
    drawBasisCurve(pen, cam, th, {
      samples,
      vectors: [],
      realTangent: { from: [0, 0], to: [1, 0] },
    });
    const label = pen.label("real Q'(0)")!;
    expect([label.x, label.y]).toEqual([scr([1, 0])[0] + 8, scr([1, 0])[1] + 18]);
    expect(pen.strokes(th.polygon)[0]!.style.lineDash).toEqual([3, 4]);
  });

  it('says why there is no curve', () => {
    const pen = new RecordingPen();
    drawNoCurve(pen, cam, th);
    const why = pen.label('No curve: these constraints do not determine one.')!;
    expect([why.x, why.y, why.style.textAlign]).toEqual([200, 150, 'center']);
  });
});
