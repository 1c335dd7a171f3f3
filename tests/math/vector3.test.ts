import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  add3,
  cross3,
  distance3,
  dot3,
  length3,
  lerp3,
  scale3,
  sub3,
  unit3,
  vec3,
} from '../../src/math';
import { RUNS, expectClose, point3, sizeOf } from './support';

describe('3D vectors (x, y, z, right-handed)', () => {
  it('does the arithmetic of points and vectors', () => {
    expect(vec3(1, 2, 3)).toEqual([1, 2, 3]);
    expect(add3([1, 2, 3], [4, 5, 6])).toEqual([5, 7, 9]);
    expect(sub3([1, 2, 3], [4, 5, 6])).toEqual([-3, -3, -3]);
    expect(scale3([1, -2, 3], 2)).toEqual([2, -4, 6]);
    expect(dot3([1, 2, 3], [4, 5, 6])).toBe(32);
    expect(length3([2, 3, 6])).toBe(7);
    expect(distance3([1, 1, 1], [3, 4, 7])).toBe(7);
    expect(lerp3([0, 0, 0], [2, 4, 8], 0.25)).toEqual([0.5, 1, 2]);
  });

  it('is right-handed: x × y = z, y × z = x, z × x = y', () => {
    expect(cross3([1, 0, 0], [0, 1, 0])).toEqual([0, 0, 1]);
    expect(cross3([0, 1, 0], [0, 0, 1])).toEqual([1, 0, 0]);
    expect(cross3([0, 0, 1], [1, 0, 0])).toEqual([0, 1, 0]);
  });

  it('gives a × b perpendicular to both, of length |a||b| sin θ', () => {
    fc.assert(
      fc.property(point3, point3, (a, b) => {
        const c = cross3(a, b);
        const size = sizeOf([a, b]) ** 2;
        expect(Math.abs(dot3(c, a))).toBeLessThanOrEqual(1e-12 * size * sizeOf([a]));
        expect(Math.abs(dot3(c, b))).toBeLessThanOrEqual(1e-12 * size * sizeOf([b]));
        // Lagrange: |a × b|² + (a · b)² = |a|²|b|².
        const lhs = dot3(c, c) + dot3(a, b) ** 2;
        const rhs = dot3(a, a) * dot3(b, b);
        expect(Math.abs(lhs - rhs)).toBeLessThanOrEqual(1e-12 * size * size);
      }),
      RUNS,
    );
  });

  it('lerps exactly at both ends', () => {
    fc.assert(
      fc.property(point3, point3, (a, b) => {
        // === so that 0 and -0 count alike.
        expect(lerp3(a, b, 0).every((x, i) => x === a[i])).toBe(true);
        expect(lerp3(a, b, 1).every((x, i) => x === b[i])).toBe(true);
      }),
      RUNS,
    );
  });

  it('has a unit vector for every non-zero vector and none for zero', () => {
    expect(unit3([0, 0, 0])).toBeUndefined();
    fc.assert(
      fc.property(point3, (v) => {
        const u = unit3(v);
        if (length3(v) === 0) return expect(u).toBeUndefined();
        expect(u).toBeDefined();
        expect(Math.abs(length3(u!) - 1)).toBeLessThanOrEqual(1e-15);
        expectClose(scale3(u!, length3(v)), v, sizeOf([v]), 1e-15);
      }),
      RUNS,
    );
  });
});
