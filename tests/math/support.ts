/** Shared generators and comparisons for the math-core specs. */

import fc from 'fast-check';
import { expect } from 'vitest';
import { BASIS_IDS, Rational } from '../../src/math';
import type {
  BasisId,
  GeometryVector,
  GeometryVector3,
  Matrix,
  RationalMatrix,
  Vec2,
  Vec3,
} from '../../src/math';

/** Every property runs at least this often. */
export const RUNS = { numRuns: 1000 } as const;

/** World coordinates of a sensible size (no NaN, no infinities). */
export const coordinate = fc.double({ min: -1000, max: 1000, noNaN: true });

export const point: fc.Arbitrary<Vec2> = fc.tuple(coordinate, coordinate);

export const geometry: fc.Arbitrary<GeometryVector> = fc.tuple(point, point, point, point);

export const point3: fc.Arbitrary<Vec3> = fc.tuple(coordinate, coordinate, coordinate);

export const geometry3: fc.Arbitrary<GeometryVector3> = fc.tuple(point3, point3, point3, point3);

export const parameter = fc.double({ min: 0, max: 1, noNaN: true });

export const basisId: fc.Arbitrary<BasisId> = fc.constantFrom(...BASIS_IDS);

/** Small exact rationals n/d with |n| ≤ 50, 1 ≤ d ≤ 12. */
export const smallRational: fc.Arbitrary<Rational> = fc
  .tuple(fc.integer({ min: -50, max: 50 }), fc.integer({ min: 1, max: 12 }))
  .map(([n, d]) => Rational.of(n, d));

/** The largest absolute coordinate (at least 1): the scale relative tolerances use. */
export function sizeOf(values: Iterable<readonly number[]>): number {
  let size = 1;
  for (const row of values) for (const x of row) size = Math.max(size, Math.abs(x));
  return size;
}

/** |actual - expected| ≤ tolerance · size, coordinate by coordinate. */
export function expectClose(
  actual: readonly number[],
  expected: readonly number[],
  size = 1,
  tolerance = 1e-9,
): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((x, i) => {
    const y = expected[i] ?? Number.NaN;
    if (!(Math.abs(x - y) <= tolerance * size)) {
      throw new Error(`coordinate ${i}: ${x} vs ${y} (tolerance ${tolerance * size})`);
    }
  });
}

/** Two matrices of the same shape, entry by entry within tolerance · size (0 and -0 alike). */
export function expectMatrixClose(actual: Matrix, expected: Matrix, size = 1, tolerance = 1e-9) {
  expect(actual.length).toBe(expected.length);
  actual.forEach((row, i) => expectClose(row, expected[i] ?? [], size, tolerance));
}

/** A matrix as strings, for exact comparisons with readable failures. */
export function asStrings(m: RationalMatrix | readonly (readonly Rational[])[]): string[][] {
  return m.map((row) => row.map((x) => x.toString()));
}

/** An exact matrix written as strings: [['1/2', '-3']]. */
export function exactRows(rows: readonly (readonly (string | number)[])[]): RationalMatrix {
  return rows.map((row) =>
    row.map((x) => {
      const parsed = Rational.parse(String(x));
      if (parsed === undefined) throw new Error(`not a rational: ${x}`);
      return parsed;
    }),
  );
}

/** Tries to mutate a returned value; frozen values refuse (TypeError), fresh ones accept. */
export function tryToMutate(mutate: () => void): void {
  try {
    mutate();
  } catch (error) {
    expect(error).toBeInstanceOf(TypeError);
  }
}

/** m as a writable matrix, to attempt the mutations a careless caller might make. */
export function writable(m: Matrix | RationalMatrix): unknown[][] {
  return m as unknown[][];
}
