import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  dropZ,
  geometryFromMatrix,
  geometryFromMatrix3,
  geometryMatrix,
  geometryMatrix3,
  isSpaceGeometry,
  liftGeometry,
} from '../../src/math';
import type { GeometryVector, GeometryVector3 } from '../../src/math';
import { RUNS, geometry, geometry3 } from './support';

describe('the geometry vector G', () => {
  const g: GeometryVector = [
    [0, 0],
    [4, 0],
    [1, 2],
    [1, -2],
  ];

  it('is a 4×2 matrix: one row per geometry element, columns x and y', () => {
    expect(geometryMatrix(g)).toEqual([
      [0, 0],
      [4, 0],
      [1, 2],
      [1, -2],
    ]);
  });

  it('reads back from the x, y columns of any 4-row matrix', () => {
    expect(
      geometryFromMatrix([
        [1, 2, 9],
        [3, 4, 9],
        [5, 6, 9],
        [7, 8, 9],
      ]),
    ).toEqual([
      [1, 2],
      [3, 4],
      [5, 6],
      [7, 8],
    ]);
    expect(() => geometryFromMatrix([[1, 2]])).toThrow(RangeError);
    expect(() => geometryFromMatrix([[1], [2], [3], [4]])).toThrow(RangeError);
  });

  it('round-trips through fresh arrays', () => {
    fc.assert(
      fc.property(geometry, (vector) => {
        const m = geometryMatrix(vector);
        const back = geometryFromMatrix(m);
        expect(back).toEqual(vector);
        expect(m[0]).not.toBe(vector[0]);
        expect(back[0]).not.toBe(m[0]);
      }),
      RUNS,
    );
  });
});

describe('the geometry vector G in space (x, y, z)', () => {
  const g: GeometryVector3 = [
    [0, 0, 0],
    [4, 0, 1],
    [1, 2, 3],
    [1, -2, -3],
  ];

  it('is a 4×3 matrix: one row per geometry element, columns x, y and z', () => {
    expect(geometryMatrix3(g)).toEqual([
      [0, 0, 0],
      [4, 0, 1],
      [1, 2, 3],
      [1, -2, -3],
    ]);
    expect(() => geometryFromMatrix3([[1, 2, 3]])).toThrow(RangeError);
    expect(() =>
      geometryFromMatrix3([
        [1, 2],
        [3, 4],
        [5, 6],
        [7, 8],
      ]),
    ).toThrow(RangeError);
  });

  it('round-trips through fresh arrays', () => {
    fc.assert(
      fc.property(geometry3, (vector) => {
        const m = geometryMatrix3(vector);
        const back = geometryFromMatrix3(m);
        expect(back).toEqual(vector);
        expect(m[0]).not.toBe(vector[0]);
        expect(back[0]).not.toBe(m[0]);
      }),
      RUNS,
    );
  });

  it('lifts a plane G to z = 0 and drops z again', () => {
    fc.assert(
      fc.property(geometry, (plane) => {
        const lifted = liftGeometry(plane);
        expect(isSpaceGeometry(lifted)).toBe(true);
        expect(isSpaceGeometry(plane)).toBe(false);
        expect(lifted.map((row) => row[2])).toEqual([0, 0, 0, 0]);
        expect(dropZ(lifted)).toEqual(plane);
      }),
      RUNS,
    );
  });
});
