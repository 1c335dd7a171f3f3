/** The speed plot of the movement paths (src/render/speedPlot.ts), recorded. */
import { describe, expect, it } from 'vitest';
import { LIGHT_THEME, projectorTheme } from '../../src/render/palette';
import { drawSpeedPlot } from '../../src/render/speedPlot';
import { RecordingPen } from './spaceRecorder';

const data = {
  dt: new Float64Array([4, 2, 1, 2, 4]),
  constant: 2.5,
  at: 0.375,
  seconds: 12,
  segments: 2,
  colors: { dt: '#aa0000', constant: '#00aa00' },
  dtDash: [9, 5],
};

describe('the speed over one loop', () => {
  it('draws constant speed flat, constant dt through every sample, and the cursor at the time', () => {
    const pen = new RecordingPen();
    const box = drawSpeedPlot(pen, 400, 240, LIGHT_THEME, data);
    const X = (phi: number) => box.x0 + phi * (box.x1 - box.x0);
    const Y = (v: number) => box.y0 - (v / box.top) * (box.y0 - box.y1);
    // (The legend's swatch is the other short green stroke.)
    const flat = pen.marks.find(
      (m) => m.kind === 'stroke' && m.style === '#00aa00' && m.paths[0]![0]![0] === X(0),
    )!;
    expect(flat.paths[0]).toEqual([
      [X(0), Y(2.5)],
      [X(1), Y(2.5)],
    ]);
    const dt = pen.marks.find(
      (m) => m.kind === 'stroke' && m.style === '#aa0000' && m.paths[0]!.length === 5,
    )!;
    expect(dt.dash).toEqual([9, 5]);
    expect(dt.paths[0]!.map(([, y]) => y)).toEqual([4, 2, 1, 2, 4].map(Y));
    // The axis reaches above the fastest speed, on a round step.
    expect(box.top).toBeGreaterThanOrEqual(4);
    // The cursor's dots: on the constant-dt line halfway between samples 1 and 2 (1.5), and on 2.5.
    const dots = pen.marks.filter(
      (m) => m.kind === 'fill' && (m.style === '#aa0000' || m.style === '#00aa00'),
    );
    const at = dots.map((m) => m.paths[0]![0]!);
    expect(at).toContainEqual([X(0.375), Y(1.5)]);
    expect(at).toContainEqual([X(0.375), Y(2.5)]);
    const texts = pen.marks.filter((m) => m.kind === 'text').map((m) => m.text);
    for (const t of ['0', '12', 'constant dt', 'constant speed', 'time, s', 'speed, units/s'])
      expect(texts).toContain(t);
  });

  it('thickens its lines with the projector’s strokes', () => {
    const pen = new RecordingPen();
    const widths: number[] = [];
    const stroke = pen.stroke.bind(pen);
    pen.stroke = () => (widths.push(pen.lineWidth), stroke());
    drawSpeedPlot(pen, 400, 240, projectorTheme(LIGHT_THEME), data);
    expect(Math.max(...widths)).toBeCloseTo(2.5 * 1.8, 9);
  });
});
