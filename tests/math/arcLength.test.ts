import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  arcLength,
  arcLengthTable,
  cross3,
  distance3,
  frenetFrame3,
  length3,
  lengthAt,
  parameterAt,
  segmentCurve2,
  segmentCurve3,
  splitBezier,
} from '../../src/math';
import type { GeometryVector3, ParametricCurve3, Vec3 } from '../../src/math';
import { RUNS, geometry, geometry3, parameter, point3, sizeOf } from './support';
import { helix, moveBezier, rotation, translation } from './space';
import { ARC_LENGTH_TOLERANCE } from '../../src/math/arcLength.js';

const TOL = ARC_LENGTH_TOLERANCE;

/**
 * |a - b| ≤ k·TOL·length, plus the rounding of the geometry the curve was made from (C = M·G
 * rounds each coefficient by a few ε·|G|, which no quadrature can take back).
 */
function expectLengthClose(a: number, b: number, length: number, k = 1, geometrySize = 0): void {
  const allowed = k * TOL * length + 64 * Number.EPSILON * (length + geometrySize);
  if (!(Math.abs(a - b) <= allowed)) throw new Error(`${a} vs ${b} (allowed ${allowed})`);
}

/** Collinear Bezier points in order along a line: a straight segment that never turns back. */
const straight: fc.Arbitrary<GeometryVector3> = fc
  .tuple(
    point3,
    point3,
    fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { minLength: 2, maxLength: 2 }),
  )
  .map(([p, d, ls]) => {
    const [l2, l3] = [...ls].sort((x, y) => x - y);
    const at = (l: number): Vec3 => [p[0] + l * d[0], p[1] + l * d[1], p[2] + l * d[2]];
    return [at(0), at(l2!), at(l3!), at(1)];
  });

const bezier3 = (g: GeometryVector3): ParametricCurve3 => segmentCurve3('bezier', g);

/** Curves of a sensible extent: away from the rounding of where they sit. */
const sized = (g: GeometryVector3, curve = bezier3(g)) => curve.scale > 1e-6 * sizeOf(g);

describe('arc length, by adaptive Gauss–Legendre to ARC_LENGTH_TOLERANCE (1e-10 of the length)', () => {
  it('is the chord for a straight segment, whatever the spacing of its points', () => {
    fc.assert(
      fc.property(straight, (g) => {
        const chord = distance3(g[0], g[3]);
        expectLengthClose(arcLength(bezier3(g)), chord, chord, 1, sizeOf(g));
      }),
      RUNS,
    );
  });

  it('is the closed form for the parabola (t, t², 0) on [0, 1] and for a helix', () => {
    const parabola = bezier3([
      [0, 0, 0],
      [1 / 3, 0, 0],
      [2 / 3, 1 / 3, 0],
      [1, 1, 0],
    ]);
    const exact = (2 * Math.sqrt(5) + Math.asinh(2)) / 4;
    expectLengthClose(arcLength(parabola), exact, exact);
    fc.assert(
      fc.property(
        fc.double({ min: 0.1, max: 100, noNaN: true }),
        fc.double({ min: -100, max: 100, noNaN: true }),
        (r, h) => {
          const expected = Math.hypot(r, h) * 40;
          expectLengthClose(arcLength(helix(r, h)), expected, expected);
        },
      ),
      RUNS,
    );
  });

  it('is additive over a de Casteljau split at t, and each part is the length up to t', () => {
    fc.assert(
      fc.property(geometry3, parameter, (g, t) => {
        const whole = arcLength(bezier3(g));
        const [left, right] = splitBezier(g, t);
        const [l, r] = [arcLength(bezier3(left)), arcLength(bezier3(right))];
        const size = sizeOf(g);
        expectLengthClose(l + r, whole, whole, 3, size);
        expectLengthClose(arcLength(bezier3(g), 0, t), l, whole, 2, size);
        expectLengthClose(arcLength(bezier3(g), t, 1), r, whole, 2, size);
      }),
      RUNS,
    );
  });

  it('lies between the chord and the control polygon of a Bezier segment', () => {
    fc.assert(
      fc.property(geometry3, (g) => {
        const length = arcLength(bezier3(g));
        const chord = distance3(g[0], g[3]);
        const polygon = distance3(g[0], g[1]) + distance3(g[1], g[2]) + distance3(g[2], g[3]);
        const slack = TOL * length + 64 * Number.EPSILON * sizeOf(g);
        expect(length).toBeGreaterThanOrEqual(chord - slack);
        expect(length).toBeLessThanOrEqual(polygon + slack);
      }),
      RUNS,
    );
  });

  it('does not change when the curve is rotated and moved', () => {
    fc.assert(
      fc.property(geometry3, rotation, translation, (g, r, shift) => {
        const moved = moveBezier(g, r, shift);
        fc.pre(sized(g) && sized(moved));
        const before = arcLength(bezier3(g));
        const after = arcLength(bezier3(moved));
        // The motion itself rounds each coordinate by about ε·(|G| + |shift|).
        const rounding = 1e-13 * (sizeOf(g) + length3(shift));
        expectLengthClose(after, before, before + rounding / TOL, 3);
      }),
      RUNS,
    );
  });

  it('is as accurate across a cusp, where the speed touches 0', () => {
    const cusp = bezier3([
      [0, 0, 0],
      [1, 1, 0],
      [0, 1, 0],
      [1, 0, 0],
    ]);
    expect(frenetFrame3(cusp, 0.5).speed).toBe(0);
    // Each half is smooth up to its end, so the halves are a reference for the whole.
    const halves = arcLength(cusp, 0, 0.5) + arcLength(cusp, 0.5, 1);
    expectLengthClose(arcLength(cusp), halves, halves, 2);
  });

  it('is signed by the direction of the interval, 0 on a point and for a point', () => {
    const c = bezier3([
      [0, 0, 0],
      [1, 2, 0],
      [3, 1, 1],
      [4, 0, 0],
    ]);
    expect(arcLength(c, 0.7, 0.2)).toBe(-arcLength(c, 0.2, 0.7));
    expect(arcLength(c, 0.4, 0.4)).toBe(0);
    const p: Vec3 = [1, 2, 3];
    expect(arcLength(bezier3([p, p, p, p]))).toBe(0);
  });

  it('measures plane curves through the same door', () => {
    fc.assert(
      fc.property(geometry, (g) => {
        const plane = arcLength(segmentCurve2('bezier', g));
        const lifted = g.map(([x, y]) => [x, y, 0]) as unknown as GeometryVector3;
        expect(plane).toBe(arcLength(bezier3(lifted)));
      }),
      RUNS,
    );
  });
});

describe('the arc-length reparametrisation: s(t) sampled, t(s) by inversion', () => {
  it('is exact at the ends and at every sample', () => {
    fc.assert(
      fc.property(geometry3, (g) => {
        const table = arcLengthTable(bezier3(g), 16);
        expect(parameterAt(table, 0)).toBe(0);
        // (A curve of length 0 has one end for s = 0: its start.)
        expect(parameterAt(table, table.length)).toBe(table.length > 0 ? 1 : 0);
        expect(parameterAt(table, -5)).toBe(0);
        expect(parameterAt(table, table.length * 2)).toBe(1);
        expect(parameterAt(table, Number.NaN)).toBe(0);
        expect(lengthAt(table, 0)).toBe(0);
        expect(lengthAt(table, 1)).toBe(table.length);
        table.parameters.forEach((t, k) => {
          expect(lengthAt(table, t)).toBe(table.lengths[k]);
          // Where the curve moves, the sample's own s gives back its t.
          const next = table.lengths[k + 1] ?? Infinity;
          if (next > table.lengths[k]! && (k === 0 || table.lengths[k - 1]! < table.lengths[k]!))
            expect(parameterAt(table, table.lengths[k]!)).toBe(t);
        });
      }),
      { numRuns: 200 },
    );
  });

  it('is monotone: s₁ < s₂ gives t(s₁) ≤ t(s₂), also for neighbouring floats', () => {
    fc.assert(
      fc.property(geometry3, parameter, parameter, (g, a, b) => {
        const table = arcLengthTable(bezier3(g));
        const [s1, s2] = [Math.min(a, b) * table.length, Math.max(a, b) * table.length];
        expect(parameterAt(table, s1)).toBeLessThanOrEqual(parameterAt(table, s2));
        const next = s1 + Math.abs(s1) * Number.EPSILON;
        expect(parameterAt(table, s1)).toBeLessThanOrEqual(parameterAt(table, next));
      }),
      RUNS,
    );
  });

  it('inverts s(t): s(t(s)) = s to the tolerance', () => {
    fc.assert(
      fc.property(geometry3, parameter, (g, a) => {
        const table = arcLengthTable(bezier3(g));
        const s = a * table.length;
        expectLengthClose(lengthAt(table, parameterAt(table, s)), s, table.length, 2);
      }),
      RUNS,
    );
  });

  it('moves at constant speed: equal steps in s cover equal arcs, and |dQ/ds| = 1', () => {
    fc.assert(
      fc.property(geometry3, fc.double({ min: 0.05, max: 0.95, noNaN: true }), (g, a) => {
        const curve = bezier3(g);
        const table = arcLengthTable(curve);
        const L = table.length;
        const step = L / 50;
        const s = a * (L - step);
        const [t0, t1] = [parameterAt(table, s), parameterAt(table, s + step)];
        expectLengthClose(arcLength(curve, t0, t1), step, L, 3);
        // The speed of Q(t(s)) is |Q'(t)|·dt/ds: 1, by differences of t(s).
        const { velocity: v, acceleration: acc } = curve.jet(t0);
        const speed = length3(v);
        fc.pre(speed > 1e-2 * curve.scale && length3(cross3(v, acc)) < 1e3 * speed ** 2);
        const d = 1e-5 * L;
        const rate = (parameterAt(table, s + d) - parameterAt(table, s - d)) / (2 * d);
        // (The quotient itself is only good to O(d²): near a turn of the speed, about 10⁻⁵.)
        expect(Math.abs(speed * rate - 1)).toBeLessThan(1e-4);
      }),
      RUNS,
    );
  });

  it('refuses a table of no intervals', () => {
    const c = helix(1, 1, 0, 1);
    expect(() => arcLengthTable(c, 0)).toThrow(RangeError);
    expect(() => arcLengthTable(c, 1.5)).toThrow(RangeError);
    expect(arcLengthTable(c, 1).length).toBeCloseTo(Math.SQRT2, 14);
  });
});

describe("a cubic's breaks: where its speed has a minimum or maximum", () => {
  it('are where Q′·Q″ changes sign, in order, inside (0, 1)', () => {
    fc.assert(
      fc.property(geometry3, (g) => {
        const curve = bezier3(g);
        const breaks = curve.breaks ?? [];
        expect(breaks.length).toBeLessThanOrEqual(3);
        breaks.forEach((t, i) => {
          expect(t).toBeGreaterThan(0);
          expect(t).toBeLessThan(1);
          if (i > 0) expect(t).toBeGreaterThan(breaks[i - 1]!);
          // The speed turns there: |Q'|² on either side is no smaller, or no larger, than at t.
          const sq = (u: number) => curve.speed(u) ** 2;
          const h = 1e-7;
          const [l, m, r] = [sq(t - h), sq(t), sq(t + h)];
          const slack = 1e-9 * curve.scale ** 2;
          expect((l >= m - slack && r >= m - slack) || (l <= m + slack && r <= m + slack)).toBe(
            true,
          );
        });
      }),
      RUNS,
    );
  });

  it('find the cusp and the turning point of a segment that goes back on itself', () => {
    const cusp = bezier3([
      [0, 0, 0],
      [1, 1, 0],
      [0, 1, 0],
      [1, 0, 0],
    ]);
    // Q' = 0 at t = 1/2 (to the rounding of Q'·Q'' there).
    expect(cusp.breaks?.some((t) => Math.abs(t - 0.5) < 1e-12)).toBe(true);
    const back = bezier3([
      [0, 0, 0],
      [0, 0, 0],
      [0, 0, 1],
      [0, 0, 0],
    ]);
    // z = 3t²(1 - t) turns back at t = 2/3, where the speed is 0.
    expect(back.breaks?.some((t) => Math.abs(t - 2 / 3) < 1e-12)).toBe(true);
    expectLengthClose(arcLength(back), 8 / 9, 8 / 9);
  });
});
