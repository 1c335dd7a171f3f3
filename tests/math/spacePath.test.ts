import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  Rational,
  arcLength,
  basis,
  equalsExact,
  length3,
  multiplyExact,
  pathJet,
  pathLengthAt,
  pathLocal,
  pathParameterAt,
  pathSampleAt,
  pathSampleAtLength,
  rideAt,
  spacePath,
} from '../../src/math';
import type { RationalMatrix, Segment3, Vec3 } from '../../src/math';
import { RUNS, expectClose, parameter, point3 } from './support';
import { ARC_LENGTH_TOLERANCE } from '../../src/math/arcLength.js';
import { defaultFlightPath } from '../../src/math/spacePath.js';

const TOL = ARC_LENGTH_TOLERANCE;

/** Q(t) and Q'(t) of a segment, exactly: [T(t); T'(t)]·M·G over the rationals. */
function exactEnds(segment: Segment3, t: 0 | 1): RationalMatrix {
  const r = (x: number) => Rational.of(x);
  const rows =
    t === 0
      ? [[0, 0, 0, 1].map(r), [0, 0, 1, 0].map(r)]
      : [[1, 1, 1, 1].map(r), [3, 2, 1, 0].map(r)];
  const g = segment.geometry.map((row) => row.map((x) => Rational.fromNumber(x)));
  return multiplyExact(multiplyExact(rows, basis(segment.basis).exact), g);
}

/** C1 where a ends and b begins, decided exactly: Q_a(1) = Q_b(0) and Q_a'(1) = Q_b'(0). */
const c1Exactly = (a: Segment3, b: Segment3) => equalsExact(exactEnds(a, 1), exactEnds(b, 0));

/** A random C1 chain of Bezier segments: joints J_k and handles d_k, as the default is built. */
const c1Chain: fc.Arbitrary<Segment3[]> = fc
  .array(fc.tuple(point3, point3), { minLength: 2, maxLength: 6 })
  .map((joints) =>
    joints.slice(0, -1).map(([j, d], k) => {
      const [nj, nd] = joints[k + 1]!;
      const at = (p: Vec3, q: Vec3, s: number): Vec3 => [
        p[0] + s * q[0],
        p[1] + s * q[1],
        p[2] + s * q[2],
      ];
      return { basis: 'bezier' as const, geometry: [j, at(j, d, 1), at(nj, nd, -1), nj] as const };
    }),
  );

describe('the default flight path', () => {
  const segments = defaultFlightPath();
  const path = spacePath(segments);

  it('is four Bezier segments, C1 at every joint and from the last back to the first, exactly', () => {
    expect(segments).toHaveLength(4);
    expect(segments.every((s) => s.basis === 'bezier')).toBe(true);
    segments.forEach((s, k) => {
      expect(c1Exactly(s, segments[(k + 1) % 4]!)).toBe(true);
    });
    // The check itself tells a handle moved by 2^-40 (a gap no float comparison could see).
    const [first, second] = [segments[0]!, segments[1]!];
    const g = second.geometry;
    const nudged: Segment3 = {
      basis: 'bezier',
      geometry: [g[0], [g[1][0] + 2 ** -40, g[1][1], g[1][2]], g[2], g[3]],
    };
    expect(c1Exactly(first, nudged)).toBe(false);
  });

  it('flies above the ground grid z = 0 (its control points do: z ≥ 1)', () => {
    for (const s of segments) for (const p of s.geometry) expect(p[2]).toBeGreaterThanOrEqual(1);
    for (let i = 0; i <= 400; i++)
      expect(pathSampleAt(path, i / 100).point[2]).toBeGreaterThanOrEqual(1);
  });

  it('changes speed enough to feel: constant dt runs from under half to over twice its mean', () => {
    const rates = Array.from({ length: 401 }, (_, i) => rideAt(path, 'constant-dt', i / 400).rate);
    const [lo, hi] = [Math.min(...rates), Math.max(...rates)];
    expect(hi / lo).toBeGreaterThan(2.5);
    // Nowhere stopped and nowhere straight: the frame is defined all the way round.
    for (let i = 0; i <= 400; i++)
      expect(pathSampleAt(path, i / 100).frame.normal.defined).toBe(true);
  });

  it('is a fresh copy each time (a scene may edit its own)', () => {
    const a = defaultFlightPath();
    (a[0]!.geometry[0] as unknown as number[])[0] = 99;
    expect(defaultFlightPath()[0]!.geometry[0][0]).toBe(-4);
  });

  it('loops: the ride ends where and as it began', () => {
    for (const mode of ['constant-dt', 'constant-speed'] as const) {
      const [start, end] = [rideAt(path, mode, 0), rideAt(path, mode, 1)];
      expect(end.point).toEqual(start.point);
      expectClose(end.velocity, start.velocity, 1, 0);
    }
  });
});

describe('a path of segments with one global parameter u (segment k for u in [k, k + 1])', () => {
  const path = spacePath(defaultFlightPath());

  it('maps u to the segment and its own t, clamped to [0, n]', () => {
    expect(pathLocal(path, 0)).toEqual({ segment: 0, t: 0 });
    expect(pathLocal(path, 2.5)).toEqual({ segment: 2, t: 0.5 });
    expect(pathLocal(path, 1)).toEqual({ segment: 1, t: 0 });
    expect(pathLocal(path, 4)).toEqual({ segment: 3, t: 1 });
    expect(pathLocal(path, 7)).toEqual({ segment: 3, t: 1 });
    expect(pathLocal(path, -1)).toEqual({ segment: 0, t: 0 });
    expect(pathLocal(path, Number.NaN)).toEqual({ segment: 0, t: 0 });
    expect(pathJet(path, 2.25)).toEqual(path.curves[2]!.jet(0.25));
    expect(() => spacePath([])).toThrow(RangeError);
  });

  it('has the sum of its segments’ lengths, each to the tolerance', () => {
    const sum = path.curves.reduce((s, c) => s + arcLength(c), 0);
    expect(Math.abs(path.length - sum)).toBeLessThanOrEqual(4 * TOL * sum);
    expect(path.offsets[0]).toBe(0);
    expect(path.offsets[4]).toBe(path.length);
  });

  it('finds u at arc length s: monotone, exact at the ends and at the joints', () => {
    fc.assert(
      fc.property(c1Chain, parameter, parameter, (segments, a, b) => {
        const p = spacePath(segments, 8);
        const n = segments.length;
        expect(pathParameterAt(p, 0)).toBe(0);
        expect(pathParameterAt(p, p.length)).toBe(p.length > 0 ? n : 0);
        const [s1, s2] = [Math.min(a, b) * p.length, Math.max(a, b) * p.length];
        expect(pathParameterAt(p, s1)).toBeLessThanOrEqual(pathParameterAt(p, s2));
        const u = pathParameterAt(p, s1);
        expect(Math.abs(pathLengthAt(p, u) - s1)).toBeLessThanOrEqual(
          4 * TOL * p.length + 1e-12 * p.length,
        );
        for (let k = 1; k < n; k++) {
          if (p.offsets[k]! > p.offsets[k - 1]! && p.offsets[k + 1]! > p.offsets[k]!)
            expect(pathParameterAt(p, p.offsets[k]!)).toBe(k);
        }
      }),
      { numRuns: 200 },
    );
  });

  it('gives the position, tangent and frame s world units along', () => {
    fc.assert(
      fc.property(parameter, (a) => {
        const s = a * path.length;
        const at = pathSampleAtLength(path, s);
        expect(at.s).toBe(s);
        expect(at.u).toBe(pathParameterAt(path, s));
        expect(at.point).toEqual(pathJet(path, at.u).point);
        const speed = length3(at.velocity);
        if (!at.frame.tangent.defined) throw new Error('the default path never stops');
        expectClose(
          at.frame.tangent.value,
          at.velocity.map((x) => x / speed),
          1,
          1e-15,
        );
        expect(Math.abs(pathLengthAt(path, at.u) - s)).toBeLessThanOrEqual(4 * TOL * path.length);
      }),
      RUNS,
    );
  });
});

describe('riding the path: constant dt against constant speed', () => {
  const path = spacePath(defaultFlightPath());

  it('at constant dt moves u evenly, at ds/dφ = n·|Q′(u)|', () => {
    fc.assert(
      fc.property(parameter, (phi) => {
        const ride = rideAt(path, 'constant-dt', phi);
        expect(ride.u).toBe(phi * 4);
        expect(ride.rate).toBeCloseTo(4 * length3(pathJet(path, phi * 4).velocity), 12);
      }),
      RUNS,
    );
  });

  it('at constant speed covers equal arcs in equal times, at ds/dφ = length', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 0.99, noNaN: true }), (phi) => {
        const [a, b] = [
          rideAt(path, 'constant-speed', phi),
          rideAt(path, 'constant-speed', phi + 0.01),
        ];
        expect(a.rate).toBe(path.length);
        const arc = pathLengthAt(path, b.u) - pathLengthAt(path, a.u);
        expect(Math.abs(arc - 0.01 * path.length)).toBeLessThanOrEqual(8 * TOL * path.length);
      }),
      RUNS,
    );
  });

  it('clamps the fraction to [0, 1]', () => {
    expect(rideAt(path, 'constant-speed', -1).u).toBe(0);
    expect(rideAt(path, 'constant-speed', 2).u).toBe(4);
    expect(rideAt(path, 'constant-dt', Number.NaN).u).toBe(0);
  });
});
