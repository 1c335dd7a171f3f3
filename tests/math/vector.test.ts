import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { add, cross, distance, dot, length, lerp, scale, sub, vec2 } from '../../src/math';
import { RUNS, expectClose, point } from './support';

describe('Vec2', () => {
  it('is the labelled tuple [x, y]', () => {
    expect(vec2(3, -4)).toEqual([3, -4]);
  });

  it('adds, subtracts and scales component-wise', () => {
    expect(add([1, 2], [10, 20])).toEqual([11, 22]);
    expect(sub([1, 2], [10, 20])).toEqual([-9, -18]);
    expect(scale([1, -2], 3)).toEqual([3, -6]);
  });

  it('has dot, 2D cross (z of the 3D cross), length and distance', () => {
    expect(dot([1, 2], [3, 4])).toBe(11);
    expect(cross([1, 0], [0, 1])).toBe(1); // counter-clockwise turn is positive
    expect(cross([0, 1], [1, 0])).toBe(-1);
    expect(length([3, 4])).toBe(5);
    expect(distance([1, 1], [4, 5])).toBe(5);
  });

  it('lerps exactly to each end and to the midpoint', () => {
    expect(lerp([0, 0], [2, 4], 0.5)).toEqual([1, 2]);
    fc.assert(
      fc.property(point, point, (a, b) => {
        expectClose(lerp(a, b, 0), a, 1, 0); // exactly (0 and -0 alike)
        expectClose(lerp(a, b, 1), b, 1, 0);
      }),
      RUNS,
    );
  });

  it('returns new tuples, never its inputs', () => {
    fc.assert(
      fc.property(point, (p) => {
        expect(add(p, [0, 0])).not.toBe(p);
        expect(scale(p, 1)).not.toBe(p);
        expect(lerp(p, p, 0)).not.toBe(p);
      }),
      RUNS,
    );
  });
});
