/** Grid tick labels: plain decimals, as precise as the step needs, distinct, never touching. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { gridStep } from '../../src/render/camera';
import { labelEvery, tickDecimals, tickLabel } from '../../src/render/drawGrid';

describe('tickLabel', () => {
  it('writes plain decimals with the precision of the step, never an exponent', () => {
    expect(tickLabel(1e6, 2e5)).toBe('1000000');
    expect(tickLabel(999990, 10)).toBe('999990');
    expect(tickLabel(0.0006, 0.0002)).toBe('0.0006');
    expect(tickLabel(0.099, 0.001)).toBe('0.099');
    expect(tickLabel(0.30000000000000004, 0.1)).toBe('0.3');
    expect(tickLabel(-1e-17, 0.1)).toBe('0.0');
    expect(tickLabel(-0.00001, 0.0001)).toBe('0.0000');
    expect(tickDecimals(5)).toBe(0);
    expect(tickDecimals(0.5)).toBe(1);
    expect(tickDecimals(1e-4)).toBe(4);
  });

  it('gives neighbouring ticks different labels at every zoom and every place', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1e-4, max: 1e6, noNaN: true }),
        fc.integer({ min: -1e6, max: 1e6 }),
        (scale, at) => {
          const step = gridStep(scale, 82);
          const i = Math.round(at / step);
          const labels = [i - 1, i, i + 1].map((k) => tickLabel(k * step, step));
          expect(new Set(labels).size).toBe(3);
          for (const text of labels) expect(text).not.toMatch(/e/i);
        },
      ),
      { numRuns: 2000 },
    );
  });

  it('labels every n-th tick when labels are wider than the lines are apart', () => {
    expect(labelEvery(80, 40)).toBe(1);
    expect(labelEvery(80, 100)).toBe(2);
    expect(labelEvery(40, 150)).toBe(5);
    expect(labelEvery(10, 150)).toBe(20);
  });
});
