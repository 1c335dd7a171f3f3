import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { BasisId, GeometryVector, GeometryVector3 } from '../../src/math';
import {
  BASIS_IDS,
  basis,
  coefficients,
  conversionMatrix,
  convertGeometry,
  equalsExact,
  evaluate,
  convertGeometryFast,
  dropZ,
  geometryMatrix,
  geometryMatrix3,
  hermiteFromBezier,
  identityExact,
  multiplyExact,
} from '../../src/math';
import {
  RUNS,
  asStrings,
  basisId,
  expectClose,
  geometry,
  geometry3,
  parameter,
  sizeOf,
} from './support';

describe('change of basis: G_to = M_to^-1 · M_from · G_from', () => {
  it('is M_hb from Bezier to Hermite, and the identity within one basis', () => {
    expect(asStrings(conversionMatrix('bezier', 'hermite'))).toEqual(
      asStrings(hermiteFromBezier()),
    );
    for (const id of BASIS_IDS) {
      expect(equalsExact(conversionMatrix(id, id), identityExact(4))).toBe(true);
    }
  });

  it('gives Bezier points P2 = P1 + R1/3 and P3 = P4 - R4/3 from Hermite geometry', () => {
    expect(asStrings(conversionMatrix('hermite', 'bezier'))).toEqual([
      ['1', '0', '0', '0'],
      ['1', '0', '1/3', '0'],
      ['0', '1', '0', '-1/3'],
      ['0', '1', '0', '0'],
    ]);
  });

  it('composes: from → via → to equals from → to, exactly', () => {
    for (const from of BASIS_IDS) {
      for (const via of BASIS_IDS) {
        for (const to of BASIS_IDS) {
          const composed = multiplyExact(conversionMatrix(via, to), conversionMatrix(from, via));
          expect(equalsExact(composed, conversionMatrix(from, to))).toBe(true);
        }
      }
    }
  });

  it('round-trips Hermite ↔ Bezier', () => {
    fc.assert(
      fc.property(geometry, (g) => {
        const size = sizeOf(g);
        const back = convertGeometry('bezier', 'hermite', convertGeometry('hermite', 'bezier', g));
        back.forEach((row, i) => expectClose(row, g[i] ?? [], size));
        const again = convertGeometry('hermite', 'bezier', convertGeometry('bezier', 'hermite', g));
        again.forEach((row, i) => expectClose(row, g[i] ?? [], size));
      }),
      RUNS,
    );
  });

  it('keeps the shape for any pair of bases, and converting back is the identity', () => {
    fc.assert(
      fc.property(basisId, basisId, geometry, parameter, (from, to, g, t) => {
        const converted = convertGeometry(from, to, g);
        const size = sizeOf([...g, ...converted]) * 10;
        const before = evaluate(coefficients(basis(from).matrix, geometryMatrix(g)), t);
        const after = evaluate(coefficients(basis(to).matrix, geometryMatrix(converted)), t);
        expectClose(after, before, size);
        convertGeometry(to, from, converted).forEach((row, i) =>
          expectClose(row, g[i] ?? [], size),
        );
      }),
      RUNS,
    );
  });

  it('hands out memoised, frozen matrices and fresh geometry', () => {
    const m = conversionMatrix('bspline', 'bezier');
    expect(conversionMatrix('bspline', 'bezier')).toBe(m);
    expect(Object.isFrozen(m[0])).toBe(true);
    const g = [
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
    ] as const;
    expect(convertGeometry('bezier', 'bezier', g)[0]).not.toBe(g[0]);
  });
});

describe('convertGeometry is exact, rounded once', () => {
  it('keeps integers integers through every basis and back', () => {
    const arch = [
      [0, 0],
      [1, 3],
      [4, 3],
      [5, 0],
    ] as const;
    let g: GeometryVector = arch;
    let from: BasisId = 'bezier';
    for (const to of ['hermite', 'catmull-rom', 'bspline', 'hermite', 'bezier'] as const) {
      g = convertGeometry(from, to, g);
      from = to;
    }
    expect(g).toEqual(arch);
  });
});

describe('convertGeometry in space: three columns, each converted as the plane converts x and y', () => {
  it('keeps the space curve for any pair of bases, and converting back is the identity', () => {
    fc.assert(
      fc.property(basisId, basisId, geometry3, parameter, (from, to, g, t) => {
        const converted = convertGeometry(from, to, g);
        expect(converted.every((row) => row.length === 3)).toBe(true);
        const size = sizeOf([...g, ...converted]) * 10;
        const before = evaluate(coefficients(basis(from).matrix, geometryMatrix3(g)), t);
        const after = evaluate(coefficients(basis(to).matrix, geometryMatrix3(converted)), t);
        expectClose(after, before, size);
        convertGeometry(to, from, converted).forEach((row, i) =>
          expectClose(row, g[i] ?? [], size),
        );
      }),
      RUNS,
    );
  });

  it('gives x and y exactly what the plane gives, and z as the plane gives a column', () => {
    fc.assert(
      fc.property(basisId, basisId, geometry3, (from, to, g) => {
        const space = convertGeometry(from, to, g);
        expect(dropZ(space)).toEqual(convertGeometry(from, to, dropZ(g)));
        const zAsX: GeometryVector = [
          [g[0][2], 0],
          [g[1][2], 0],
          [g[2][2], 0],
          [g[3][2], 0],
        ];
        expect(space.map((row) => row[2])).toEqual(
          convertGeometry(from, to, zAsX).map((row) => row[0]),
        );
      }),
      RUNS,
    );
  });

  it('keeps integers integers through every basis and back, z too', () => {
    const arch: GeometryVector3 = [
      [0, 0, 0],
      [1, 3, 2],
      [4, 3, -2],
      [5, 0, 7],
    ];
    let g: GeometryVector3 = arch;
    let from: BasisId = 'bezier';
    for (const to of ['hermite', 'catmull-rom', 'bspline', 'hermite', 'bezier'] as const) {
      g = convertGeometry(from, to, g);
      from = to;
    }
    expect(g).toEqual(arch);
  });

  it('converts in floats too (convertGeometryFast), three columns in, three out', () => {
    fc.assert(
      fc.property(basisId, basisId, geometry3, (from, to, g) => {
        const fast = convertGeometryFast(from, to, g);
        const exact = convertGeometry(from, to, g);
        const size = sizeOf(g) * 10;
        fast.forEach((row, i) => {
          expect(row.length).toBe(3);
          expectClose(row, exact[i] ?? [], size);
        });
      }),
      RUNS,
    );
  });
});
