import { describe, expect, it } from 'vitest';
import type { Camera } from '../../src/render/camera';
import { worldToScreen } from '../../src/render/camera';
import { LIGHT_THEME, projectorTheme } from '../../src/render/palette';
import { strokeCurve, strokeSamples } from '../../src/render/shapes';
import { recordingPen } from './recordingPen';

const cam: Camera = { centerX: 1, centerY: 2, scale: 50, width: 400, height: 300 };

describe('strokeSamples', () => {
  it('strokes one path through the samples at their screen points (the camera’s map)', () => {
    const samples = new Float64Array([0, 0, 1, 2, 2, 1, 3, 3]);
    const pen = recordingPen();
    strokeSamples(pen, cam, samples);
    const ops = pen.calls().map((c) => c.op);
    expect(ops).toEqual(['beginPath', 'moveTo', 'lineTo', 'lineTo', 'lineTo', 'stroke']);
    const points = pen.calls().filter((c) => c.op === 'moveTo' || c.op === 'lineTo');
    points.forEach((c, i) => {
      const [sx, sy] = worldToScreen(cam, samples[2 * i]!, samples[2 * i + 1]!);
      expect(c.args[0]).toBeCloseTo(sx, 9);
      expect(c.args[1]).toBeCloseTo(sy, 9);
    });
  });

  it('draws only the first `count` samples, however long the buffer (a reused one)', () => {
    const pen = recordingPen();
    strokeSamples(pen, cam, new Float64Array(400).fill(1), 3);
    expect(pen.calls('lineTo')).toHaveLength(2);
    // A longer curve after a short one is drawn whole.
    const again = recordingPen();
    strokeSamples(again, cam, new Float64Array(1000), 500);
    expect(again.calls('lineTo')).toHaveLength(499);
  });
});

describe('strokeCurve', () => {
  it('strokes the samples in the curve colour, 3 × the stroke scale wide, rounded, and restores the pen', () => {
    const th = projectorTheme(LIGHT_THEME);
    const pen = recordingPen();
    pen.strokeStyle = '#abcdef';
    strokeCurve(pen, cam, th, new Float64Array([0, 0, 1, 1, 2, 0]));
    const [stroke] = pen.calls('stroke');
    expect(stroke!.style).toMatchObject({
      strokeStyle: th.curve,
      lineWidth: 3 * th.strokeScale,
      lineJoin: 'round',
      lineCap: 'round',
    });
    expect(pen.calls('lineTo')).toHaveLength(2);
    expect(pen.strokeStyle).toBe('#abcdef');
  });
});
