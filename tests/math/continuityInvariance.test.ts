/**
 * One continuity test, right by construction: its verdicts do not depend on where a chain sits,
 * how it is turned or how large it is. Translated by up to 10⁶, rotated, scaled by 10^±3, a
 * joint keeps every verdict; a level enforced is a level held; a gap ten times the tolerance
 * fails everywhere. And the audit's examples (issue "Truth at the edges") at the origin and a
 * million units away.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { BasisId, ContinuityLevel, GeometryVector, Segment, Vec2 } from '../../src/math';
import {
  BASIS_IDS,
  CONTINUITY_LEVELS,
  continuityAt,
  convertGeometry,
  enforceContinuity,
  impliedLevels,
  jointFrame,
  jointTolerances,
} from '../../src/math';
// The test's tolerance and the frame's parts are the modules' own, not the library's.
import { JOINT_TOLERANCE } from '../../src/math/continuity.js';
import { scaledSide, translationPattern } from '../../src/math/jointFrame.js';

const geometryOf = (rows: readonly Vec2[]): GeometryVector => rows as unknown as GeometryVector;
const bezier = (rows: readonly Vec2[]): Segment => ({
  basis: 'bezier',
  geometry: geometryOf(rows),
});

/** The segment moved rigidly and scaled: x ↦ k·R(θ)·x + v, tangent rows without the v. */
function transform(segment: Segment, k: number, theta: number, v: Vec2): Segment {
  const [c, s] = [Math.cos(theta), Math.sin(theta)];
  const u = translationPattern(segment.basis);
  const rows = segment.geometry.map(([x, y], r): Vec2 => {
    const shift = u[r] ?? 0;
    return [k * (c * x - s * y) + shift * v[0], k * (s * x + c * y) + shift * v[1]];
  });
  return { basis: segment.basis, geometry: geometryOf(rows) };
}

/** Coordinates in eighths, |x| ≤ 100: chains of a size between about 1 and 300. */
const coordinate = fc.integer({ min: -800, max: 800 }).map((n) => n / 8);
const point = fc.tuple(coordinate, coordinate).map(([x, y]): Vec2 => [x, y]);
const rows4 = fc.tuple(point, point, point, point);
const basisId = fc.constantFrom<BasisId>(...BASIS_IDS);
const level = fc.constantFrom<ContinuityLevel>(...CONTINUITY_LEVELS);
const placement = fc.record({
  k: fc.integer({ min: -3, max: 3 }).map((e) => 10 ** e),
  theta: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
  v: fc.tuple(
    fc.double({ min: -1e6, max: 1e6, noNaN: true }),
    fc.double({ min: -1e6, max: 1e6, noNaN: true }),
  ),
});

/** A pair a, b whose joint is the subject: b enforced to `held`, then nudged by `nudge`. */
interface Joint {
  readonly a: Segment;
  readonly b: Segment;
}

const largeEnough = ({ a, b }: Joint): boolean => jointFrame(a, b).size >= 1;

/** A chain placed: scaled and turned about the origin, then moved by v (translated last). */
function placed(joint: Joint, p: { k: number; theta: number; v: readonly number[] }): Joint {
  const v: Vec2 = [p.v[0] ?? 0, p.v[1] ?? 0];
  // Scaling down by 10^-3 and then a million away would put the chain 10⁹ sizes out: beyond
  // what the test promises (10⁶ sizes), so a scaled-down chain stays near the origin.
  const shift: Vec2 = p.k < 1 ? [v[0] * p.k, v[1] * p.k] : v;
  return {
    a: transform(joint.a, p.k, p.theta, shift),
    b: transform(joint.b, p.k, p.theta, shift),
  };
}

describe('continuity verdicts are invariant under translation, rotation and scaling', () => {
  it('a joint as generated keeps every verdict wherever it is placed', () => {
    fc.assert(
      fc.property(basisId, basisId, rows4, rows4, placement, (ba, bb, ga, gb, p) => {
        const joint = {
          a: { basis: ba, geometry: geometryOf(ga) },
          b: { basis: bb, geometry: geometryOf(gb) },
        };
        fc.pre(largeEnough(joint));
        const moved = placed(joint, p);
        expect(continuityAt(moved.a, moved.b).holds).toEqual(continuityAt(joint.a, joint.b).holds);
      }),
      { numRuns: 1000 },
    );
  });

  it('a level enforced holds (with all it implies), here and wherever the chain is placed', () => {
    fc.assert(
      fc.property(basisId, basisId, rows4, rows4, level, placement, (ba, bb, ga, gb, l, p) => {
        const a: Segment = { basis: ba, geometry: geometryOf(ga) };
        const b = enforceContinuity(l, a, { basis: bb, geometry: geometryOf(gb) });
        const joint = { a, b };
        fc.pre(largeEnough(joint));
        const here = continuityAt(a, b).holds;
        for (const implied of impliedLevels(l)) expect(here[implied]).toBe(true);
        const moved = placed(joint, p);
        expect(continuityAt(moved.a, moved.b).holds).toEqual(here);
        // Enforcing the placed chain holds too.
        const again = enforceContinuity(l, moved.a, moved.b);
        for (const implied of impliedLevels(l)) {
          expect(continuityAt(moved.a, again).holds[implied]).toBe(true);
        }
      }),
      { numRuns: 1000 },
    );
  });

  it('a gap ten times the tolerance fails, here and wherever the chain is placed', () => {
    const order = fc.constantFrom<0 | 1 | 2>(0, 1, 2);
    const unit = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
    fc.assert(
      fc.property(
        basisId,
        basisId,
        rows4,
        rows4,
        order,
        unit,
        placement,
        (ba, bb, ga, gb, k, phi, p) => {
          const a: Segment = { basis: ba, geometry: geometryOf(ga) };
          // b continues a with C2, in Bezier terms, where Q^(k)(0) is easy to nudge alone.
          const smooth = enforceContinuity('C2', a, { basis: 'bezier', geometry: geometryOf(gb) });
          fc.pre(largeEnough({ a, b: smooth }));
          const tolerance = jointTolerances(a, smooth)[k];
          const d: Vec2 = [10 * tolerance * Math.cos(phi), 10 * tolerance * Math.sin(phi)];
          // Q(0) = P1, Q'(0) = 3(P2 − P1), Q''(0) = 6(P1 − 2P2 + P3): move P_{k+1} by d/w_k.
          const w = [1, 3, 6][k]!;
          const rows = smooth.geometry.map((row): Vec2 => [row[0], row[1]]);
          const [x, y] = rows[k]!;
          rows[k] = [x + d[0] / w, y + d[1] / w];
          const b: Segment = {
            basis: bb,
            geometry: convertGeometry('bezier', bb, geometryOf(rows)),
          };
          const here = continuityAt(a, b);
          const failed: ContinuityLevel = k === 0 ? 'C0' : k === 1 ? 'C1' : 'C2';
          expect(here.holds[failed]).toBe(false);
          expect(here.coincide[k]).toBe(false);
          const moved = placed({ a, b }, p);
          expect(continuityAt(moved.a, moved.b).holds[failed]).toBe(false);
        },
      ),
      { numRuns: 1000 },
    );
  });

  it('a turn of ten times the direction tolerance fails G1, here and anywhere', () => {
    fc.assert(
      fc.property(basisId, rows4, rows4, placement, fc.boolean(), (ba, ga, gb, p, left) => {
        const a: Segment = { basis: ba, geometry: geometryOf(ga) };
        const smooth = enforceContinuity('G1', a, bezier(gb));
        const frame = jointFrame(a, smooth);
        fc.pre(frame.size >= 1);
        const [end, start] = [scaledSide(a, 1, frame), scaledSide(smooth, 0, frame)];
        const speed = (s: typeof end) => Math.hypot(...s.values[1]);
        // Both sides must move well clear of zero for a direction to mean anything.
        fc.pre(speed(end) > 1e-3 && speed(start) > 1e-3);
        const turn = (s: typeof end) => (JOINT_TOLERANCE * s.gain[1]) / speed(s);
        const theta = (left ? 10 : -10) * (JOINT_TOLERANCE + turn(end) + turn(start)) * 1.01;
        // Turn P2 about P1 (= the joint) by θ: the direction of Q'(0) turns by θ.
        const rows = smooth.geometry.map((row): Vec2 => [row[0], row[1]]);
        const [p1, p2] = [rows[0]!, rows[1]!];
        const [dx, dy] = [p2[0] - p1[0], p2[1] - p1[1]];
        const [c, s] = [Math.cos(theta), Math.sin(theta)];
        rows[1] = [p1[0] + c * dx - s * dy, p1[1] + s * dx + c * dy];
        const b = bezier(rows);
        expect(continuityAt(a, b).holds.G1).toBe(false);
        const moved = placed({ a, b }, p);
        expect(continuityAt(moved.a, moved.b).holds.G1).toBe(false);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('the audit’s examples, at the origin and a million units away', () => {
  const far = (joint: Joint, offset: number): Joint =>
    placed(joint, { k: 1, theta: 0, v: [offset, offset] });
  const at = (...rows: Vec2[][]): Joint => ({ a: bezier(rows[0]!), b: bezier(rows[1]!) });

  it('a velocity gap of 0.003 is a gap: G1 ✗ C1 ✗ at (0, 0) and at (999990, 999990)', () => {
    const joint = at(
      [
        [0, 0],
        [1, 2],
        [3, 2],
        [4, 0],
      ],
      [
        [4, 0],
        [5.001, -2],
        [7, -1],
        [8, 0],
      ],
    );
    for (const j of [joint, far(joint, 999990)]) {
      const report = continuityAt(j.a, j.b);
      expect(report.holds).toMatchObject({ C0: true, G1: false, C1: false });
      expect(report.velocityGap).toBeCloseTo(0.003, 6);
    }
  });

  it('holding G2 keeps segment 2 its own speed: C1 ✗ near and far', () => {
    const joint = at(
      [
        [0, 0],
        [1, 2],
        [3, 2],
        [4, 0],
      ],
      [
        [4.5, 0],
        [5, -2],
        [7, -1],
        [8, 0],
      ],
    );
    for (const j of [joint, far(joint, 999990)]) {
      const b = enforceContinuity('G2', j.a, j.b);
      expect(continuityAt(j.a, b).holds).toMatchObject({
        G1: true,
        G2: true,
        C1: false,
        C2: false,
      });
    }
  });

  it('velocities (3000, 0) and (−3, −3000) are both moving, so no note of zero velocity', () => {
    const joint = at(
      [
        [996000, 0],
        [997000, 500],
        [999000, 0],
        [1000000, 0],
      ],
      [
        [1000000, 0],
        [999999, -1000],
        [998000, -500],
        [996000, 0],
      ],
    );
    const report = continuityAt(joint.a, joint.b);
    expect(report.moving).toEqual([true, true]);
    expect(report.holds).toMatchObject({ C0: true, G1: false });
  });

  it('a velocity gap of 1.5e-8 gets the same verdict near and far', () => {
    const joint = at(
      [
        [0, 0],
        [1, 2],
        [3, 2],
        [4, 0],
      ],
      [
        [4, 0],
        [5.000000005, -2],
        [7, -1],
        [8, 0],
      ],
    );
    const here = continuityAt(joint.a, joint.b);
    expect(continuityAt(far(joint, 999990).a, far(joint, 999990).b).holds).toEqual(here.holds);
    // 1.5e-8 against a joint of size ≈ 4.5: 3e-9 of it, below τ·W₁ = 6e-8: no jump.
    expect(here.holds.C1).toBe(true);
    expect(here.coincide[1]).toBe(true);
  });

  it('G2 never holds for curvatures of opposite sign, however small', () => {
    // a ends along +x bending right (κ = −2e-11); b starts along +x bending left (κ = +2e-11),
    // and speeds up (a tangential acceleration of 3), so C2 fails and G2 alone is asked.
    const a = bezier([
      [-3, -9e-11],
      [-2, -3e-11],
      [-1, 0],
      [0, 0],
    ]);
    const b = bezier([
      [0, 0],
      [1, 0],
      [2.5, 3e-11],
      [4, 9e-11],
    ]);
    const report = continuityAt(a, b);
    expect(report.holds).toMatchObject({ C0: true, G1: true, C1: true, C2: false });
    expect(report.holds.G2).toBe(false);
    // The same with b bending right too: the curvatures agree, G2 holds.
    const same = bezier([
      [0, 0],
      [1, 0],
      [2.5, -3e-11],
      [4, -9e-11],
    ]);
    expect(continuityAt(a, same).holds).toMatchObject({ G2: true, C2: false });
  });
});
