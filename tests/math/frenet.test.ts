import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  acceleration,
  basis,
  coefficients,
  cross3,
  cubicCurve2,
  cubicCurve3,
  curvature2,
  curvature3,
  defineCurve2,
  definedOr,
  dot3,
  evaluate,
  frenetFrame2,
  frenetFrame3,
  geometryMatrix,
  geometryMatrix3,
  length3,
  liftGeometry,
  segmentCurve2,
  segmentCurve3,
  thirdDerivative,
  torsion3,
  uprightFrame,
  velocity,
} from '../../src/math';
import type {
  Defined,
  FrenetFrame3,
  GeometryVector3,
  ParametricCurve3,
  UndefinedReason,
  Vec3,
} from '../../src/math';
import { RUNS, expectClose, geometry, geometry3, parameter, point3, sizeOf } from './support';
import { helix, moveBezier, onGround, rotate, rotation, translation } from './space';
import { UNDEFINED_WHY } from '../../src/math/frenet.js';

const valueOf = <T>(d: Defined<T>): T => {
  if (!d.defined) throw new Error(`undefined here: ${d.reason}`);
  return d.value;
};

/**
 * A curve moved by `shift` is still a curve, not rounding: its size at least a millionth of its
 * distance from the origin (a curve 10⁻¹⁵ long at x = 1000 is made of rounding alone).
 */
function visible(g: GeometryVector3, shift: Vec3, scale: number): boolean {
  return scale > 1e-6 * (sizeOf(g) + length3(shift));
}

/** Where a cubic is comfortably regular: moving, and bending well above the rounding. */
function regular(curve: ParametricCurve3, t: number): boolean {
  const { velocity: v, acceleration: a } = curve.jet(t);
  const speed = length3(v);
  return speed > 1e-2 * curve.scale && length3(cross3(v, a)) / speed > 1e-2 * curve.scale;
}

const radius = fc.double({ min: 0.1, max: 100, noNaN: true });
const pitch = fc.double({ min: -100, max: 100, noNaN: true });
const helixT = fc.double({ min: -20, max: 20, noNaN: true });

describe('the Frenet frame on the general curve interface: a helix, exactly', () => {
  it('has κ = r/(r² + h²), τ = h/(r² + h²) and the frame of the closed form', () => {
    fc.assert(
      fc.property(radius, pitch, helixT, (r, h, t) => {
        const curve = helix(r, h);
        const f = frenetFrame3(curve, t);
        const w2 = r * r + h * h;
        const w = Math.sqrt(w2);
        expect(Math.abs(valueOf(f.curvature) - r / w2)).toBeLessThanOrEqual(1e-12 * (r / w2));
        expect(Math.abs(valueOf(f.torsion) - h / w2)).toBeLessThanOrEqual(1e-12 * (1 / w));
        expect(Math.abs(valueOf(curvature3(curve, t)) - r / w2)).toBeLessThanOrEqual(1e-12 / w);
        expect(Math.abs(valueOf(torsion3(curve, t)) - h / w2)).toBeLessThanOrEqual(1e-12 / w);
        const [c, s] = [Math.cos(t), Math.sin(t)];
        expectClose(valueOf(f.tangent), [(-r * s) / w, (r * c) / w, h / w], 1, 1e-12);
        expectClose(valueOf(f.normal), [-c, -s, 0], 1, 1e-12);
        expectClose(valueOf(f.binormal), [(h * s) / w, (-h * c) / w, r / w], 1, 1e-12);
        expect(f.speed).toBeCloseTo(w, 10);
      }),
      RUNS,
    );
  });

  it('tells a right-handed helix (τ > 0) from a left-handed one (τ < 0)', () => {
    expect(valueOf(torsion3(helix(1, 1), 0.3))).toBeCloseTo(0.5, 14);
    expect(valueOf(torsion3(helix(1, -1), 0.3))).toBeCloseTo(-0.5, 14);
    expect(valueOf(torsion3(helix(1, 0), 0.3))).toBe(0);
  });
});

describe('a cubic segment through the same interface', () => {
  it("has the jet of Q(t) = T·C: evaluate, velocity, acceleration and Q''' = 6a", () => {
    fc.assert(
      fc.property(geometry3, parameter, (g, t) => {
        const c = coefficients(basis('bezier').matrix, geometryMatrix3(g));
        const jet = cubicCurve3(c).jet(t);
        expect([...jet.point]).toEqual(evaluate(c, t));
        expect([...jet.velocity]).toEqual(velocity(c, t));
        expect([...jet.acceleration]).toEqual(acceleration(c, t));
        expect([...jet.jerk]).toEqual(thirdDerivative(c));
        const speed = length3(jet.velocity);
        expect(Math.abs(cubicCurve3(c).speed(t) - speed)).toBeLessThanOrEqual(4e-16 * speed);
      }),
      RUNS,
    );
  });

  it("has κ = |Q' × Q''|/|Q'|³ and τ = (Q' × Q'')·Q'''/|Q' × Q''|², the lecture's formulas", () => {
    fc.assert(
      fc.property(geometry3, parameter, (g, t) => {
        const c = coefficients(basis('bezier').matrix, geometryMatrix3(g));
        const curve = cubicCurve3(c);
        // The formulas as written under- and overflow for tiny curves; the frame does not
        // (see 'never yields NaN' below).
        fc.pre(curve.scale > 1e-50 && regular(curve, t));
        const vec = (x: number[]): Vec3 => [x[0]!, x[1]!, x[2]!];
        const [v, a, j] = [velocity(c, t), acceleration(c, t), thirdDerivative(c)].map(vec);
        const b = cross3(v!, a!);
        const kappa = length3(b) / length3(v!) ** 3;
        const tau = dot3(b, j!) / dot3(b, b);
        expect(Math.abs(valueOf(curvature3(curve, t)) - kappa)).toBeLessThanOrEqual(1e-9 * kappa);
        expect(Math.abs(valueOf(torsion3(curve, t)) - tau)).toBeLessThanOrEqual(
          1e-9 * (Math.abs(tau) + kappa),
        );
      }),
      RUNS,
    );
  });

  it('obeys Frenet–Serret: dT/dt = vκN, dB/dt = -vτN (by central differences)', () => {
    fc.assert(
      fc.property(geometry3, fc.double({ min: 0.01, max: 0.99, noNaN: true }), (g, t) => {
        const curve = segmentCurve3('bezier', g);
        const h = 1e-6;
        fc.pre(regular(curve, t) && regular(curve, t - h) && regular(curve, t + h));
        const [before, here, after] = [t - h, t, t + h].map((u) => frenetFrame3(curve, u));
        const f = here!;
        const v = f.speed;
        const [kappa, tau] = [valueOf(f.curvature), valueOf(f.torsion)];
        const derivative = (pick: (x: FrenetFrame3) => Vec3) => {
          const [p, q] = [pick(before!), pick(after!)];
          return [0, 1, 2].map((i) => (q[i]! - p[i]!) / (2 * h));
        };
        const n = valueOf(f.normal);
        const size = v * (kappa + Math.abs(tau));
        expectClose(
          derivative((x) => valueOf(x.tangent)),
          n.map((x) => v * kappa * x),
          size,
          1e-4,
        );
        expectClose(
          derivative((x) => valueOf(x.binormal)),
          n.map((x) => -v * tau * x),
          size,
          1e-4,
        );
      }),
      RUNS,
    );
  });

  it('approaches the helix: the Hermite cubic through a short arc has nearly its κ and τ', () => {
    const r = 2;
    const h = 1;
    const exact = helix(r, h);
    const errors = [0.4, 0.2, 0.1].map((theta) => {
      const at = (u: number) => exact.jet(u);
      const [p, q] = [at(-theta), at(theta)];
      const tangent = (v: Vec3): Vec3 => [2 * theta * v[0], 2 * theta * v[1], 2 * theta * v[2]];
      const g: GeometryVector3 = [p.point, q.point, tangent(p.velocity), tangent(q.velocity)];
      const cubic = segmentCurve3('hermite', g);
      const kappa = valueOf(curvature3(cubic, 0.5));
      const tau = valueOf(torsion3(cubic, 0.5));
      return [Math.abs(kappa / (r / 5) - 1), Math.abs(tau / (h / 5) - 1)] as const;
    });
    // Halving the arc shrinks both errors about fourfold, at least threefold (they are O(θ²)):
    // measured 2.6e-2, 6.6e-3, 1.7e-3 for κ and 1.1e-2, 2.7e-3, 6.7e-4 for τ.
    for (let i = 1; i < errors.length; i++) {
      expect(errors[i]![0]).toBeLessThan(errors[i - 1]![0] / 3);
      expect(errors[i]![1]).toBeLessThan(errors[i - 1]![1] / 3);
    }
    expect(errors[2]![0]).toBeLessThan(2e-3);
    expect(errors[2]![1]).toBeLessThan(1e-3);
  });
});

describe('planar curves have torsion 0', () => {
  it('exactly, for any cubic in the plane z = 0', () => {
    fc.assert(
      fc.property(geometry, parameter, (g, t) => {
        const f = frenetFrame3(segmentCurve3('bezier', onGround(g)), t);
        if (f.torsion.defined) expect(Math.abs(f.torsion.value)).toBe(0);
        if (f.binormal.defined) expect(Math.abs(valueOf(f.binormal)[2])).toBe(1);
      }),
      RUNS,
    );
  });

  it('to the rounding, for any plane G rotated and moved anywhere into space', () => {
    fc.assert(
      fc.property(geometry, rotation, translation, parameter, (g, r, shift, t) => {
        const curve = segmentCurve3('bezier', moveBezier(onGround(g), r, shift));
        fc.pre(visible(onGround(g), shift, curve.scale) && regular(curve, t));
        // τ is 1/length: measured against the curve's own scale, it is 0 to about 10⁻¹⁰.
        expect(Math.abs(valueOf(torsion3(curve, t))) * curve.scale).toBeLessThanOrEqual(1e-6);
        // And the binormal is the plane's normal, R·[0 0 1] (up to its sign).
        const b = valueOf(frenetFrame3(curve, t).binormal);
        expect(Math.abs(dot3(b, rotate(r, [0, 0, 1])))).toBeCloseTo(1, 9);
      }),
      RUNS,
    );
  });
});

describe('rigid motions', () => {
  it('leave curvature and torsion as they were, and turn the frame with the curve', () => {
    fc.assert(
      fc.property(geometry3, rotation, translation, parameter, (g, r, shift, t) => {
        const before = segmentCurve3('bezier', g);
        const after = segmentCurve3('bezier', moveBezier(g, r, shift));
        fc.pre(visible(g, shift, before.scale) && regular(before, t) && regular(after, t));
        const [f, m] = [frenetFrame3(before, t), frenetFrame3(after, t)];
        const s = before.scale;
        expect(after.scale).toBeCloseTo(s, 6);
        const [k1, k2] = [valueOf(f.curvature), valueOf(m.curvature)];
        expect(Math.abs(k1 - k2) * s).toBeLessThanOrEqual(1e-8 * (1 + k1 * s));
        const [t1, t2] = [valueOf(f.torsion), valueOf(m.torsion)];
        expect(Math.abs(t1 - t2) * s).toBeLessThanOrEqual(1e-6 * (1 + Math.abs(t1) * s));
        for (const pick of ['tangent', 'normal', 'binormal'] as const) {
          expectClose(valueOf(m[pick]), rotate(r, valueOf(f[pick])), 1, 1e-6);
        }
      }),
      RUNS,
    );
  });
});

describe('the frame', () => {
  it('stays orthonormal beside a straight stretch, where Q′ × Q″ cancels', () => {
    // Found by a search over 600,000 random cases: B straight from the cross product was
    // 1.6e-10 off T here (the property below asks for 1e-12 and met such cases by chance).
    const g: GeometryVector3 = [
      [-999.999999999999, -5.276521290126943e-123, 3.346820695787246e-195],
      [-1.6059860048786175e-305, -999.9999999999993, -999.9999999999986],
      [-999.9999999999991, 0.0007632463915310777, -4.0161409829981673e-150],
      [7.231438812670271e-241, 1.8407320084229712e-237, -1.2159014087638897e-256],
    ];
    const f = frenetFrame3(segmentCurve3('bezier', g), 6.690926734513279e-196);
    const [tt, n, b] = [valueOf(f.tangent), valueOf(f.normal), valueOf(f.binormal)];
    expect(Math.abs(dot3(tt, b))).toBeLessThan(1e-15);
    expect(Math.abs(dot3(tt, n))).toBeLessThan(1e-15);
    expect(Math.abs(dot3(n, b))).toBeLessThan(1e-15);
  });

  it('is orthonormal and right-handed (T × N = B) wherever it is defined', () => {
    fc.assert(
      fc.property(geometry3, parameter, (g, t) => {
        const f = frenetFrame3(segmentCurve3('bezier', g), t);
        fc.pre(f.binormal.defined);
        const [tt, n, b] = [valueOf(f.tangent), valueOf(f.normal), valueOf(f.binormal)];
        for (const v of [tt, n, b]) expect(length3(v)).toBeCloseTo(1, 12);
        expect(Math.abs(dot3(tt, n))).toBeLessThan(1e-12);
        expect(Math.abs(dot3(tt, b))).toBeLessThan(1e-12);
        expectClose(cross3(tt, n), b, 1, 1e-12);
        // N points to where the curve bends: Q'' has a positive part along it.
        expect(dot3(segmentCurve3('bezier', g).jet(t).acceleration, n)).toBeGreaterThan(0);
      }),
      RUNS,
    );
  });
});

/** Every number in a frame (or frame-like object), found recursively. */
function numbersIn(x: unknown): number[] {
  if (typeof x === 'number') return [x];
  if (x === null || typeof x !== 'object') return [];
  return Object.values(x).flatMap(numbersIn);
}

const reasonOf = (d: Defined<unknown>): UndefinedReason | undefined =>
  d.defined ? undefined : d.reason;

describe('degenerate points: undefined, with a reason, never NaN', () => {
  it('a straight segment has a tangent and κ = 0, but no normal, binormal or torsion', () => {
    const line = segmentCurve3('bezier', [
      [0, 0, 0],
      [1, 2, 3],
      [3, 6, 9],
      [4, 8, 12],
    ]);
    for (const t of [0, 0.3, 1]) {
      const f = frenetFrame3(line, t);
      expectClose(
        valueOf(f.tangent),
        [1, 2, 3].map((x) => x / Math.sqrt(14)),
        1,
        1e-15,
      );
      // Q' and Q'' are parallel up to the rounding of their coordinates.
      expect(valueOf(f.curvature)).toBeLessThan(1e-15);
      expect(reasonOf(f.normal)).toBe('zero-curvature');
      expect(reasonOf(f.binormal)).toBe('zero-curvature');
      expect(reasonOf(f.torsion)).toBe('zero-curvature');
    }
  });

  it('a cusp (Q\u2032 = 0 at t = 1/2) has no tangent, curvature or torsion there', () => {
    const cusp = segmentCurve3('bezier', [
      [0, 0, 0],
      [1, 1, 0],
      [0, 1, 0],
      [1, 0, 0],
    ]);
    const f = frenetFrame3(cusp, 0.5);
    expect(f.speed).toBe(0);
    for (const key of ['tangent', 'normal', 'binormal', 'curvature', 'torsion'] as const) {
      expect(reasonOf(f[key])).toBe('zero-speed');
    }
    // Nearby it is defined, and grows without bound towards the cusp.
    const near = valueOf(frenetFrame3(cusp, 0.49).curvature);
    expect(valueOf(frenetFrame3(cusp, 0.499).curvature)).toBeGreaterThan(10 * near);
  });

  it('a curve that does not move is stopped everywhere; a point and an empty C alike', () => {
    const p: Vec3 = [3, -1, 2];
    const still = segmentCurve3('hermite', [p, p, [0, 0, 0], [0, 0, 0]]);
    expect(still.scale).toBe(0);
    expect(reasonOf(frenetFrame3(still, 0.5).curvature)).toBe('zero-speed');
    expect(
      reasonOf(
        frenetFrame2(
          cubicCurve2(
            geometryMatrix([
              [0, 0],
              [0, 0],
              [0, 0],
              [0, 0],
            ]),
          ),
          0,
        ).tangent,
      ),
    ).toBe('zero-speed');
  });

  const degenerate3: fc.Arbitrary<GeometryVector3> = fc.oneof(
    geometry3,
    // Collinear control points: a line, maybe turning back on itself.
    fc
      .tuple(
        point3,
        point3,
        fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: 4, maxLength: 4 }),
      )
      .map(
        ([p, d, ls]) => ls.map((l) => p.map((x, i) => x + l * d[i]!)) as unknown as GeometryVector3,
      ),
    // All four points the same.
    point3.map((p) => [p, p, p, p] as const),
    // Two by two the same (cusps and stops at the ends).
    fc.tuple(point3, point3).map(([p, q]) => [p, p, q, q] as const),
    // Tiny and huge curves.
    geometry3.map((g) => g.map((p) => p.map((x) => x * 1e-150)) as unknown as GeometryVector3),
    geometry3.map((g) => g.map((p) => p.map((x) => x * 1e150)) as unknown as GeometryVector3),
  );

  it('never yields NaN or an infinity, for any cubic, however degenerate', () => {
    fc.assert(
      fc.property(
        degenerate3,
        parameter,
        fc.constantFrom(...(['bezier', 'hermite', 'bspline'] as const)),
        (g, t, id) => {
          const f3 = frenetFrame3(segmentCurve3(id, g), t);
          expect(numbersIn(f3).every(Number.isFinite)).toBe(true);
          const plane = [g[0], g[1], g[2], g[3]].map((p) => [p[0], p[1]] as const);
          const f2 = frenetFrame2(segmentCurve2(id, plane as never), t);
          expect(numbersIn(f2).every(Number.isFinite)).toBe(true);
          // Undefined only ever for a stated reason.
          for (const d of [f3.tangent, f3.normal, f3.binormal, f3.curvature, f3.torsion]) {
            if (!d.defined) expect(Object.keys(UNDEFINED_WHY)).toContain(d.reason);
          }
        },
      ),
      RUNS,
    );
  });

  it('says why in a sentence for each reason', () => {
    expect(UNDEFINED_WHY['zero-speed']).toMatch(/stops/);
    expect(UNDEFINED_WHY['zero-curvature']).toMatch(/straight/);
    expect(definedOr(frenetFrame3(helix(1, 1), 0).torsion, 0)).toBeCloseTo(0.5, 14);
    expect(definedOr({ defined: false, reason: 'zero-speed' }, -1)).toBe(-1);
  });
});

describe('in the plane: the signed frame', () => {
  const circle = (r: number, turn: 1 | -1) =>
    defineCurve2({
      start: 0,
      end: 2 * Math.PI,
      scale: r,
      jet: (t) => {
        const [c, s] = [Math.cos(turn * t), Math.sin(turn * t)];
        return {
          point: [r * c, r * s],
          velocity: [-turn * r * s, turn * r * c],
          acceleration: [-r * c, -r * s],
          jerk: [turn * r * s, -turn * r * c],
        };
      },
    });

  it('has κ = +1/r counter-clockwise and -1/r clockwise, N turned left from T', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.01, max: 100, noNaN: true }),
        fc.double({ min: 0, max: 6, noNaN: true }),
        (r, t) => {
          const left = frenetFrame2(circle(r, 1), t);
          expect(valueOf(left.curvature) * r).toBeCloseTo(1, 12);
          // Counter-clockwise, N points to the centre.
          expectClose(valueOf(left.normal), [-Math.cos(t), -Math.sin(t)], 1, 1e-12);
          const right = frenetFrame2(circle(r, -1), t);
          expect(valueOf(curvature2(circle(r, -1), t)) * r).toBeCloseTo(-1, 12);
          const [tx, ty] = valueOf(right.tangent);
          expectClose(valueOf(right.normal), [-ty, tx], 1, 0);
        },
      ),
      RUNS,
    );
  });

  it('agrees with the space frame of the same curve lifted to z = 0', () => {
    fc.assert(
      fc.property(geometry, parameter, (g, t) => {
        const plane = segmentCurve2('bezier', g);
        const space = segmentCurve3('bezier', liftGeometry(g));
        fc.pre(regular(space, t));
        const [f2, f3] = [frenetFrame2(plane, t), frenetFrame3(space, t)];
        const k2 = valueOf(f2.curvature);
        expect(Math.abs(Math.abs(k2) - valueOf(f3.curvature))).toBeLessThanOrEqual(
          1e-12 * Math.abs(k2),
        );
        // Turning left is the binormal up, +z.
        expect(Math.sign(k2)).toBe(Math.sign(valueOf(f3.binormal)[2]));
        expectClose([...valueOf(f2.tangent), 0], valueOf(f3.tangent), 1, 1e-15);
      }),
      RUNS,
    );
  });

  it('keeps N at an inflection, where κ changes sign', () => {
    const s = segmentCurve2('bezier', [
      [0, 0],
      [1, 1],
      [2, -1],
      [3, 0],
    ]);
    const at = (t: number) => frenetFrame2(s, t);
    expect(valueOf(at(0.25).curvature)).toBeLessThan(0);
    expect(valueOf(at(0.75).curvature)).toBeGreaterThan(0);
    expect(Math.abs(valueOf(at(0.5).curvature))).toBeLessThan(1e-15);
    expect(at(0.5).normal.defined).toBe(true);
  });
});

describe('uprightFrame: a glyph that stays level', () => {
  it('is orthonormal, right-handed and level, for any direction of flight', () => {
    fc.assert(
      fc.property(point3, (d) => {
        const f = uprightFrame(d);
        if (length3(d) === 0) return expect(f).toBeUndefined();
        const { forward, right, top } = f!;
        for (const v of [forward, right, top]) expect(length3(v)).toBeCloseTo(1, 12);
        expect(Math.abs(dot3(forward, right)) + Math.abs(dot3(forward, top))).toBeLessThan(1e-12);
        expectClose(cross3(right, forward), top, 1, 1e-12);
        if (Math.hypot(d[0], d[1]) > 1e-6 * length3(d)) {
          expect(Math.abs(right[2])).toBeLessThan(1e-12);
          expect(top[2]).toBeGreaterThanOrEqual(0);
        }
      }),
      RUNS,
    );
    // Straight up: the x axis stands in for up, so right is +y and top is +x.
    expect(uprightFrame([0, 0, 5])).toEqual({
      forward: [0, 0, 1],
      right: [0, 1, 0],
      top: [1, 0, 0],
    });
  });
});
