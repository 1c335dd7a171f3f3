import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  Rational,
  acceleration,
  basis,
  coefficients,
  curve,
  evaluate,
  evaluateInto,
  geometryMatrix,
  hermiteBasis,
  identity,
  packCoefficients,
  powers,
  sampleCurve,
  thirdDerivative,
  toNumbers,
  velocity,
} from '../../src/math';
import type { GeometryVector, Matrix, Vec2 } from '../../src/math';
import { RUNS, basisId, coordinate, expectClose, geometry, parameter, sizeOf } from './support';

/** C for Q(t) = (t^3, 2t^2 - t + 5): rows a, b, c, d. */
const C: Matrix = [
  [1, 0],
  [0, 2],
  [0, -1],
  [0, 5],
];

const anyC = fc
  .tuple(point2(), point2(), point2(), point2())
  .map((rows) => rows.map((r) => [...r]));
function point2() {
  return fc.tuple(coordinate, coordinate);
}

describe('Q(t) = T · C', () => {
  it('has T(t) = [t^3, t^2, t, 1] as a row', () => {
    expect(powers(2)).toEqual([8, 4, 2, 1]);
    expect(powers(0)).toEqual([0, 0, 0, 1]);
  });

  it('computes C = M · G for any number of columns (room for z)', () => {
    const g3d = [
      [0, 0, 0],
      [1, 0, 2],
      [0, 0, 0],
      [0, 0, 0],
    ];
    const c = coefficients(toNumbers(hermiteBasis()), g3d);
    expect(c).toEqual([
      [-2, 0, -4],
      [3, 0, 6],
      [0, 0, 0],
      [0, 0, 0],
    ]);
    expect(evaluate(c, 1)).toEqual([1, 0, 2]);
  });

  it("evaluates Q, Q' = T'·C and Q'' = T''·C by Horner", () => {
    expect(evaluate(C, 2)).toEqual([8, 11]);
    expect(velocity(C, 2)).toEqual([12, 7]);
    expect(acceleration(C, 2)).toEqual([12, 4]);
  });

  it("has Q''' = T'''·C = [6 0 0 0]·C = 6a, in every column", () => {
    expect(thirdDerivative(C)).toEqual([6, 0]);
    const space = [
      [1, -2, 0.5],
      [9, 9, 9],
      [9, 9, 9],
      [9, 9, 9],
    ];
    expect(thirdDerivative(space)).toEqual([6, -12, 3]);
    expect(() => thirdDerivative([[1, 2]])).toThrow(RangeError);
  });

  it('refuses a C without the four rows a, b, c, d', () => {
    expect(() => evaluate([[1, 2]], 0)).toThrow(RangeError);
    expect(() => velocity([], 0)).toThrow(RangeError);
  });

  it('has derivatives that match central finite differences', () => {
    fc.assert(
      fc.property(anyC, fc.double({ min: 0.01, max: 0.99, noNaN: true }), (c, t) => {
        const h = 1e-5;
        const size = sizeOf(c);
        const difference = (f: (c: Matrix, t: number) => number[]) =>
          [0, 1].map((j) => ((f(c, t + h)[j] ?? 0) - (f(c, t - h)[j] ?? 0)) / (2 * h));
        expectClose(velocity(c, t), difference(evaluate), size, 1e-6);
        expectClose(acceleration(c, t), difference(velocity), size, 1e-6);
        expectClose(thirdDerivative(c), difference(acceleration), size, 1e-6);
      }),
      RUNS,
    );
  });

  it('is affine invariant: transforming G (points affinely, tangents linearly) transforms Q', () => {
    const affine = fc.tuple(
      fc.tuple(coordinate, coordinate, coordinate, coordinate).map((x) => x.map((v) => v / 100)),
      point2(),
    );
    fc.assert(
      fc.property(basisId, geometry, affine, parameter, (id, g, [[p, q, r, s], shift], t) => {
        const b = basis(id);
        const linear = (v: Vec2): Vec2 => [p! * v[0] + q! * v[1], r! * v[0] + s! * v[1]];
        const moved = g.map((row, i) => {
          const image = linear(row);
          return b.roles[i] === 'point' ? [image[0] + shift[0], image[1] + shift[1]] : image;
        }) as unknown as GeometryVector;
        const [x = 0, y = 0] = evaluate(coefficients(b.matrix, geometryMatrix(g)), t);
        const image = linear([x, y]);
        const expected = [image[0] + shift[0], image[1] + shift[1]];
        const actual = evaluate(coefficients(b.matrix, geometryMatrix(moved)), t);
        expectClose(actual, expected, sizeOf([...g, shift, ...moved]) * 20, 1e-9);
      }),
      RUNS,
    );
  });
});

describe('sampleCurve (the drawing hot path)', () => {
  it('fills x0, y0, x1, y1, … at t = i / (n - 1), both ends included', () => {
    const out = sampleCurve(C, new Float64Array(6));
    expect([...out]).toEqual([0, 5, 0.125, 5, 1, 6]);
    expect([...sampleCurve(C, new Float64Array(2))]).toEqual([0, 5]);
    expect([...sampleCurve(C, new Float64Array(0))]).toEqual([]);
  });

  it('returns the buffer it was given', () => {
    const out = new Float64Array(8);
    expect(sampleCurve(C, out)).toBe(out);
  });

  it('refuses an odd buffer and a curve without x and y', () => {
    expect(() => sampleCurve(C, new Float64Array(3))).toThrow(RangeError);
    expect(() => sampleCurve([[1], [2], [3], [4]], new Float64Array(4))).toThrow(RangeError);
  });

  it('agrees with evaluate, whatever the buffer held before', () => {
    fc.assert(
      fc.property(
        anyC,
        fc.integer({ min: 1, max: 40 }),
        fc.double({ noNaN: false }),
        (c, n, garbage) => {
          const fresh = sampleCurve(c, new Float64Array(2 * n));
          const reused = sampleCurve(c, new Float64Array(2 * n).fill(garbage));
          expect([...reused]).toEqual([...fresh]);
          for (let i = 0; i < n; i++) {
            const t = n === 1 ? 0 : i / (n - 1);
            expectClose([fresh[2 * i]!, fresh[2 * i + 1]!], evaluate(c, t), sizeOf(c));
          }
        },
      ),
      RUNS,
    );
  });

  it('returns fresh arrays from evaluate, velocity and powers', () => {
    const q = evaluate(C, 0);
    q[0] = 99;
    expect(evaluate(C, 0)).toEqual([0, 5]);
    expect(powers(1)).not.toBe(powers(1));
  });
});

describe('evaluateInto on packed C (the single-point hot path)', () => {
  it('packs C row-major, a then b, c, d', () => {
    expect([...packCoefficients(C)]).toEqual([1, 0, 0, 2, 0, -1, 0, 5]);
    const out = new Float64Array(8);
    expect(packCoefficients(C, out)).toBe(out);
    expect(() => packCoefficients(C, new Float64Array(6))).toThrow(RangeError);
    expect(() => packCoefficients([[1, 2]])).toThrow(RangeError);
  });

  it('writes Q(t) at the offset and leaves the rest of out alone', () => {
    const out = [7, 7, 7, 7];
    expect(evaluateInto(out, 1, packCoefficients(C), 2)).toBe(out);
    expect(out).toEqual([7, 8, 11, 7]);
  });

  it('equals evaluate to the last bit, for any C and t, in 2D and in 3D', () => {
    const anyC3 = fc
      .tuple(point3(), point3(), point3(), point3())
      .map((rows) => rows.map((r) => [...r]));
    fc.assert(
      fc.property(fc.oneof(anyC, anyC3), fc.double({ noNaN: true }), (c, t) => {
        const k = c[0]!.length;
        const out = new Float64Array(k + 3).fill(Number.NaN);
        evaluateInto(out, 3, packCoefficients(c), t);
        expect([...out.subarray(3)]).toEqual(evaluate(c, t));
        expect([...out.subarray(0, 3)]).toEqual([Number.NaN, Number.NaN, Number.NaN]);
      }),
      RUNS,
    );
  });

  it('agrees with the exact curve of a Bezier geometry (T · M · G)', () => {
    fc.assert(
      fc.property(geometry, parameter, (g, t) => {
        const c = coefficients(basis('bezier').matrix, geometryMatrix(g));
        const out = new Float64Array(2);
        evaluateInto(out, 0, packCoefficients(c), t);
        // De Casteljau's construction, computed independently of C.
        const lerp = (p: readonly number[], q: readonly number[]) =>
          p.map((x, i) => x + (q[i]! - x) * t);
        const [p1, p2, p3, p4] = g;
        const a = lerp(p1, p2);
        const b = lerp(p2, p3);
        const d = lerp(p3, p4);
        const e = lerp(a, b);
        const f = lerp(b, d);
        expectClose([...out], lerp(e, f), sizeOf(g), 1e-9);
      }),
      RUNS,
    );
  });
});

function point3() {
  return fc.tuple(coordinate, coordinate, coordinate);
}

describe('the first call: curve(basis, G) and coefficients(M, G) take M in any form', () => {
  const ARCH = [
    [0, 0],
    [4, 0],
    [3, 6],
    [3, -6],
  ];
  const C_ARCH = [
    [-2, 0],
    [3, -6],
    [3, 6],
    [0, 0],
  ];

  it('gives the same C for a basis, its exact matrix (no more NaN) and its numbers', () => {
    expect(coefficients(hermiteBasis(), ARCH)).toEqual(C_ARCH);
    expect(coefficients(basis('hermite'), ARCH)).toEqual(C_ARCH);
    expect(coefficients(basis('hermite').matrix, ARCH)).toEqual(C_ARCH);
    expect(coefficients(toNumbers(hermiteBasis()), ARCH)).toEqual(C_ARCH);
  });

  it("evaluates the README's Hermite arch: C, Q(1/2), Q'(0) = R1, Q''", () => {
    const q = curve(basis('hermite'), ARCH);
    expect(q.C).toEqual(C_ARCH);
    expect(q.point(0.5)).toEqual([2, 1.5]);
    expect(q.point(1)).toEqual([4, 0]);
    expect(q.velocity(0)).toEqual([3, 6]);
    expect(q.acceleration(0.5)).toEqual(acceleration(C_ARCH, 0.5));
    expect(q.basis?.id).toBe('hermite');
    expect(q.M).toEqual(basis('hermite').matrix);
    expect(curve('hermite', ARCH).C).toEqual(C_ARCH);
    expect(curve(hermiteBasis(), ARCH).C).toEqual(C_ARCH);
    expect(curve(hermiteBasis(), ARCH).basis).toBeUndefined();
  });

  it('agrees with coefficients and evaluate for every basis and geometry, in 3D too', () => {
    fc.assert(
      fc.property(basisId, geometry, parameter, (id, g, t) => {
        const q = curve(basis(id), geometryMatrix(g));
        const c = coefficients(basis(id).matrix, geometryMatrix(g));
        expect(q.C).toEqual(c);
        expect(q.point(t)).toEqual(evaluate(c, t));
        expect(q.velocity(t)).toEqual(velocity(c, t));
      }),
      RUNS,
    );
    const space = curve('bezier', [
      [0, 0, 0],
      [1, 3, 2],
      [4, 3, -2],
      [5, 0, 7],
    ]);
    expect(space.point(0)).toEqual([0, 0, 0]);
    expect(space.point(1)).toEqual([5, 0, 7]);
  });

  it('keeps its own frozen copies: changing the G it was given changes nothing', () => {
    const g = ARCH.map((row) => [...row]);
    const q = curve('hermite', g);
    g[0]![0] = 100;
    expect(q.G[0]).toEqual([0, 0]);
    expect(Object.isFrozen(q) && Object.isFrozen(q.C) && Object.isFrozen(q.C[0])).toBe(true);
  });

  it('says what is wrong with a call it cannot take, instead of returning NaN', () => {
    const loose = curve as (m: unknown, g: unknown) => unknown;
    expect(() => loose('hermit', ARCH)).toThrow(/no basis "hermit": the bases are hermite, bezier/);
    expect(() => loose('hermite', ARCH.slice(0, 2))).toThrow(
      /G has 4 rows \(P1, P4, R1, R4\), got 2 rows/,
    );
    expect(() =>
      loose('bezier', [
        [0, 0],
        [1, '2'],
        [3, 3],
        [4, 4],
      ]),
    ).toThrow(/G holds numbers: entry \(2, 2\) is the string "2"/);
    expect(() =>
      loose('bezier', [
        [0, 0],
        [1, NaN],
        [3, 3],
        [4, 4],
      ]),
    ).toThrow(RangeError);
    expect(() => loose('bezier', [[0, 0], [1], [3, 3], [4, 4]])).toThrow(RangeError);
    expect(() => loose('bezier', basis('bezier').exact)).toThrow(/G holds numbers.*Rational/);
    expect(() =>
      loose(
        [
          [1, 0],
          [0, 1],
        ],
        ARCH,
      ),
    ).toThrow(/M of a cubic is 4×4, got 2×2/);
    expect(() => loose({ name: 'hermite' }, ARCH)).toThrow(TypeError);
    expect(() => curve('hermite', ARCH).point('0.5' as unknown as number)).toThrow(TypeError);
    const mixed = [[1, Rational.ONE, 0, 0], ...identity(4).slice(1)];
    expect(() => coefficients(mixed as unknown as Matrix, ARCH)).toThrow(/not a mix/);
  });
});
