/** The Bernstein plot: curves, peaks at i/n, the mirror pair, the stacked partition of unity. */
import { describe, expect, it } from 'vitest';
import { bernstein } from '../../src/math';
import { DARK_THEME, LIGHT_THEME } from '../../src/render/palette';
import {
  bernsteinAt,
  bernsteinPlotBox,
  drawBernsteinPlot,
  functionColor,
  subscriptLabel,
} from '../../src/render/plots/bernsteinPlot';
import { RecordingPen, hasArcAt } from './recordingPen';

const th = LIGHT_THEME;
const W = 520;
const H = 320;
const box = bernsteinPlotBox(W, H, th);
const X = (t: number): number => box.x0 + t * (box.x1 - box.x0);
const Y = (v: number): number => box.y0 - v * (box.y0 - box.y1);

function plot(n: number, t: number, emphasis: number, stacked = false): RecordingPen {
  const pen = new RecordingPen();
  drawBernsteinPlot(pen, W, H, th, { n, t, emphasis, stacked });
  return pen;
}

describe('the Bernstein plot', () => {
  it('marks each maximum at t = i/n with a dot and its name', () => {
    const pen = plot(4, 0.3, 1);
    for (let i = 0; i <= 4; i++) {
      const dot = [X(i / 4), Y(bernstein(4, i, i / 4))] as const;
      const dots = pen.arcsOf('fill', functionColor(4, i, false));
      expect(hasArcAt(dots, dot)).toBe(true);
      // The chosen pair (B₁ and its mirror B₃) is drawn larger.
      const r = dots.find((a) => hasArcAt([a], dot))!.r;
      expect(r).toBe(i === 1 || i === 3 ? 5.5 : 4);
      const label = pen.label(subscriptLabel(i))!;
      expect(label.y).toBeCloseTo(dot[1] - 8);
      expect(label.style.fillStyle).toBe(functionColor(4, i, false));
    }
    expect(pen.depth).toBe(0);
  });

  it('ticks the t axis at every i/n, written as reduced fractions', () => {
    const pen = plot(4, 0.3, 1);
    const ticks = ['0', '1/4', '1/2', '3/4', '1'].map((text) =>
      pen.labels().find((t) => t.text === text && t.style.textBaseline === 'top'),
    );
    expect(ticks.map((t) => t?.x)).toEqual([0, 1, 2, 3, 4].map((i) => X(i / 4)));
    // Degree 16 labels every fourth tick (and the last).
    const dense = plot(16, 0.3, 1);
    expect(dense.label('1/16')).toBeUndefined();
    expect(dense.label('1/4')).toBeDefined();
  });

  it('draws the chosen pair strongest and solid or dashed by their index', () => {
    const pen = plot(4, 0.3, 1);
    const curve = (i: number) =>
      pen.strokes(functionColor(4, i, false)).find((m) => m.subpaths[0]?.length === 241)!;
    expect(curve(1).style.lineWidth).toBe(3.5);
    expect(curve(3).style.lineWidth).toBe(3.5);
    expect(curve(2).style.lineWidth).toBe(2);
    expect(curve(2).style.globalAlpha).toBe(0.55);
    expect(curve(0).style.lineDash).toEqual([]);
    expect(curve(1).style.lineDash).toEqual([9, 5]);
  });

  it('shows the symmetry B_i(t) = B_{n−i}(1 − t) at the cursor', () => {
    const pen = plot(4, 0.3, 1);
    const level = Y(bernstein(4, 1, 0.3));
    const line = pen.strokes(th.curve).find((m) => m.style.lineDash.join() === '6,4')!;
    expect(line.subpaths[0]).toEqual([
      [X(0.3), level],
      [X(0.7), level],
    ]);
    expect(bernstein(4, 3, 0.7)).toBeCloseTo(bernstein(4, 1, 0.3), 12);
    const rings = pen.arcsOf('stroke', functionColor(4, 3, false)).filter((a) => a.r === 5.5);
    expect(hasArcAt(rings, [X(0.7), level])).toBe(true);
  });

  it('writes t beside the cursor, on the side with room', () => {
    const left = plot(4, 0.3, 1).label('t = 0.3')!;
    expect(left.x).toBe(X(0.3) + 6);
    const right = plot(4, 0.8, 1).label('t = 0.8')!;
    expect(right.x).toBeLessThan(X(0.8));
  });

  it('stacks the bands to exactly 1 at every t', () => {
    const pen = plot(3, 0.4, 0, true);
    expect(pen.label('Σ Bᵢ(t) = 1')).toBeDefined();
    const sums = pen.arcsOf('fill', th.curve).filter((a) => a.r === 3);
    expect(sums).toHaveLength(4);
    expect(sums[3]!.y).toBeCloseTo(Y(1), 9);
    expect(sums[0]!.y).toBeCloseTo(Y(bernstein(3, 0, 0.4)), 9);
    expect(sums.every((a) => a.x === X(0.4))).toBe(true);
    const bands = pen.fills().filter((m) => m.subpaths[0]?.length === 2 * 241 + 1);
    expect(bands).toHaveLength(4);
  });

  it('finds the function under the pointer: the nearest curve, or the band in the stack', () => {
    const v = { n: 4, stacked: false };
    // At t = 1/4, B₁ peaks at 27/64 ≈ 0.42; B₀ = 81/256 ≈ 0.32 and B₂ ≈ 0.21.
    expect(bernsteinAt(box, th, v, 0.25, Y(27 / 64) + 3)).toBe(1);
    expect(bernsteinAt(box, th, v, 0.25, Y(81 / 256))).toBe(0);
    expect(bernsteinAt(box, th, v, 0.25, Y(0.9))).toBeUndefined();
    const stack = { n: 4, stacked: true };
    expect(bernsteinAt(box, th, stack, 0.25, Y(0.1))).toBe(0);
    expect(bernsteinAt(box, th, stack, 0.25, Y(81 / 256 + 0.05))).toBe(1);
    expect(bernsteinAt(box, th, stack, 0.25, Y(0.97))).toBe(3);
    expect(bernsteinAt(box, th, stack, 0.25, Y(0.998))).toBe(4);
    expect(bernsteinAt(box, th, stack, 0.25, Y(1.1))).toBeUndefined();
  });

  it('gives distinct colours and readable labels', () => {
    for (const n of [3, 4, 12, 16]) {
      const colors = Array.from({ length: n + 1 }, (_, i) => functionColor(n, i, false));
      expect(new Set(colors).size).toBe(n + 1);
      for (const c of colors) expect(c).toMatch(/^#[0-9a-fA-F]{6}$/);
    }
    expect(subscriptLabel(12)).toBe('B₁₂');
  });

  it('draws in the dark scheme’s viridis range on a dark page', () => {
    const pen = new RecordingPen();
    drawBernsteinPlot(pen, W, H, DARK_THEME, { n: 6, t: 0.5, emphasis: 2, stacked: false });
    expect(pen.strokes(functionColor(6, 0, true)).length).toBeGreaterThan(0);
    expect(pen.strokes(functionColor(6, 0, false))).toHaveLength(0);
  });
});
