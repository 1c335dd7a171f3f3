import { describe, expect, it } from 'vitest';
import type { GeometryVector } from '../../src/math';
import { defaultCurveState, derive } from '../../src/ui/parts/curveState';
import { curveMarks } from '../../src/ui/parts/curveView';

describe('curveMarks: what the curve view draws of a state', () => {
  it('Hermite: R1 leaves P1, R4 arrives at P4, each a third of its length; no hull', () => {
    const geometry: GeometryVector = [
      [0, 0],
      [6, 1],
      [3, 9],
      [3, -9],
    ];
    const s = { ...defaultCurveState('hermite'), geometry, showHull: true };
    const m = curveMarks(s);
    expect(m.tangents).toEqual([
      { row: 2, from: [0, 0], to: [1, 3] },
      { row: 3, from: [5, 4], to: [6, 1] },
    ]);
    expect(m.c).toBe(derive(s).c);
  });

  it('a basis of control points: the polygon, the hull and the velocity as the state asks', () => {
    const s = { ...defaultCurveState('bezier'), showHull: true, showVelocity: true, t: 0.7 };
    const m = curveMarks(s);
    expect(m.tangents).toBeUndefined();
    expect(m.polygon).toBe(s.geometry);
    expect([m.hull, m.velocity, m.t]).toEqual([true, true, 0.7]);
    expect(m.samples).toBe(derive(s).samples);
  });
});
