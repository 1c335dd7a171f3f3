/** The blending plot: the four functions, the t cursor with the weights on it, and the bars. */
import { describe, expect, it } from 'vitest';
import { basis, blendingValues, sampleBlending } from '../../src/math';
import { LIGHT_THEME } from '../../src/render/palette';
import { blendingPlotBox, drawBlendingPlot } from '../../src/render/plots/blendingPlot';
import { RecordingPen, hasArcAt } from './recordingPen';

const th = LIGHT_THEME;
const W = 560;
const H = 240;
const m = basis('hermite').matrix;
const data = sampleBlending(m, 121);

function plot(t: number, width = W): RecordingPen {
  const pen = new RecordingPen();
  drawBlendingPlot(pen, width, H, th, { data, weights: blendingValues(m, t), t });
  return pen;
}

describe('the blending plot', () => {
  const box = blendingPlotBox(W, H, th);
  const lo = Math.min(0, data.min - 0.05);
  const hi = Math.max(1, data.max + 0.05);
  const X = (u: number): number => box.x0 + u * (box.x1 - box.x0);
  const Y = (v: number): number => box.y0 - ((v - lo) / (hi - lo)) * (box.y0 - box.y1);

  it('puts each weight at t on the cursor, in its row’s colour', () => {
    const pen = plot(0.3);
    const weights = blendingValues(m, 0.3);
    weights.forEach((w, j) => {
      expect(hasArcAt(pen.arcsOf('fill', th.geometry[j]), [X(0.3), Y(w)])).toBe(true);
    });
    const label = pen.label('t = 0.3')!;
    expect([label.x, label.style.textAlign]).toEqual([X(0.3) + 6, 'left']);
    expect(plot(0.8).label('t = 0.8')!.style.textAlign).toBe('right');
    expect(pen.depth).toBe(0);
  });

  it('draws a bar per weight from zero, alternate ones hatched', () => {
    const pen = plot(0.3);
    const weights = blendingValues(m, 0.3);
    const bars = weights.map((_, j) =>
      pen.fills(th.geometry[j]).find((f) => f.kind === 'fillRect')!,
    );
    bars.forEach((bar, j) => {
      const r = bar.rects[0]!;
      const w = weights[j]!;
      expect(r.x).toBeGreaterThanOrEqual(box.barsX);
      expect(r.y).toBeCloseTo(Y(Math.max(0, w)));
      expect(r.h).toBeCloseTo(Math.max(1, Y(Math.min(0, w)) - Y(Math.max(0, w))));
    });
    // R4's weight t³ − t² is negative: its bar hangs below zero.
    expect(bars[3]!.rects[0]!.y).toBeCloseTo(Y(0));
    const hatches = pen.strokes(th.background).filter((s) => s.style.lineWidth === 1.5);
    expect(hatches).toHaveLength(2);
    expect(pen.label('weights at t')).toBeDefined();
    expect(plot(0.3, 300).label('weights')).toBeDefined();
  });

  it('labels t along the foot and the weights up the side', () => {
    const pen = plot(0.3);
    expect(
      ['0', '0.5', '1'].map(
        (t) => pen.labels().find((l) => l.text === t && l.style.textBaseline === 'top')?.x,
      ),
    ).toEqual([0, 0.5, 1].map(X));
    expect(pen.label('t')!.x).toBe(X(0.75));
  });
});
