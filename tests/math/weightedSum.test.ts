import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { basis, coefficients, convertGeometry, evaluate, geometryMatrix } from '../../src/math';
import type { GeometryVector } from '../../src/math';
import { weightedSum } from '../../src/math/weightedSum';
import { RUNS, basisId, geometry, parameter, sizeOf } from './support';

const ARCH: GeometryVector = [
  [0, 0],
  [1, 3],
  [4, 3],
  [5, 0],
];

describe('Q(t) = Σ B_j(t) G_j, the weighted sum of the geometry rows', () => {
  it('weights the Bezier arch at t = 1/2 by 1/8, 3/8, 3/8, 1/8', () => {
    const sum = weightedSum(basis('bezier').matrix, ARCH, 0.5);
    expect(sum.weights).toEqual([0.125, 0.375, 0.375, 0.125]);
    expect(sum.terms).toEqual([
      [0, 0],
      [0.375, 1.125],
      [1.5, 1.125],
      [0.625, 0],
    ]);
    expect(sum.partial[0]).toEqual([0, 0]);
    expect(sum.partial[4]).toEqual([2.5, 2.25]);
  });

  it('weights the same curve in Hermite terms by 1/2, 1/2, 1/8, -1/8, tangents included', () => {
    const gh = convertGeometry('bezier', 'hermite', ARCH);
    const sum = weightedSum(basis('hermite').matrix, gh, 0.5);
    expect(sum.weights).toEqual([0.5, 0.5, 0.125, -0.125]);
    // R1 = (3, 9), R4 = (3, -9): 0.125·R1 - 0.125·R4 = (0, 2.25).
    expect(sum.terms[2][0]).toBeCloseTo(0.375, 12);
    expect(sum.terms[3][1]).toBeCloseTo(1.125, 12);
    expect(sum.partial[4][0]).toBeCloseTo(2.5, 12);
    expect(sum.partial[4][1]).toBeCloseTo(2.25, 12);
  });

  it('runs tip to tail: each partial sum is the previous one plus the next term', () => {
    fc.assert(
      fc.property(basisId, geometry, parameter, (id, g, t) => {
        const { terms, partial } = weightedSum(basis(id).matrix, g, t);
        for (let k = 0; k < 4; k++) {
          expect(partial[k + 1]![0]).toBe(partial[k]![0] + terms[k]![0]);
          expect(partial[k + 1]![1]).toBe(partial[k]![1] + terms[k]![1]);
        }
      }),
      RUNS,
    );
  });

  it('ends at Q(t) = T · M · G for every basis', () => {
    fc.assert(
      fc.property(basisId, geometry, parameter, (id, g, t) => {
        const m = basis(id).matrix;
        const q = evaluate(coefficients(m, geometryMatrix(g)), t);
        const end = weightedSum(m, g, t).partial[4];
        const tol = 1e-9 * sizeOf(g);
        expect(Math.abs(end[0] - q[0]!)).toBeLessThanOrEqual(tol);
        expect(Math.abs(end[1] - q[1]!)).toBeLessThanOrEqual(tol);
      }),
      RUNS,
    );
  });

  it('gives the same point for a curve and its converted geometry (the figures agree)', () => {
    fc.assert(
      fc.property(geometry, parameter, (gb, t) => {
        const gh = convertGeometry('bezier', 'hermite', gb);
        const b = weightedSum(basis('bezier').matrix, gb, t).partial[4];
        const h = weightedSum(basis('hermite').matrix, gh, t).partial[4];
        const tol = 1e-9 * sizeOf(gb);
        expect(Math.abs(b[0] - h[0])).toBeLessThanOrEqual(tol);
        expect(Math.abs(b[1] - h[1])).toBeLessThanOrEqual(tol);
      }),
      RUNS,
    );
  });
});
