/**
 * Continuity requests at degenerate joints: a tangent that is tiny (down to 1e-9 of the
 * geometry's size) or exactly zero where the segments meet. Enforcing never throws, never
 * yields a non-finite point, and the level it enforced is reported as holding right after.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { BasisId, ContinuityLevel, GeometryVector, Segment, Vec2 } from '../../src/math';
import {
  BASIS_IDS,
  continuityAt,
  enforceContinuity,
  impliedLevels,
  jointValues,
  length,
} from '../../src/math';

const LEVELS: readonly ContinuityLevel[] = ['G1', 'G2', 'C1', 'C2'];

/** a's geometry with its end velocity shrunk to `speed` × its size (zero for speed 0). */
function slowAtTheEnd(basisId: BasisId, g: Vec2[], speed: number): Vec2[] {
  const out = g.map((p) => [p[0], p[1]] as Vec2);
  const size = Math.max(1, ...g.flat().map(Math.abs));
  const offset: Vec2 = [speed * size, 0.5 * speed * size];
  if (basisId === 'bezier') out[2] = [out[3]![0] - offset[0], out[3]![1] - offset[1]];
  else if (basisId === 'hermite') out[3] = offset;
  // Catmull-Rom and B-spline: Q'(1) is (P4 − P2)/2, so P4 = P2 + 2·offset gives speed·size.
  else out[3] = [out[1]![0] + 2 * offset[0], out[1]![1] + 2 * offset[1]];
  return out;
}

const coordinate = fc.integer({ min: -1000, max: 1000 }).map((k) => k / 8);
const point = fc.tuple(coordinate, coordinate).map(([x, y]): Vec2 => [x, y]);
const geometry4 = fc.array(point, { minLength: 4, maxLength: 4 });
const scale = fc.constantFrom(1, 1e3, 1e6 / 200);
const speed = fc.constantFrom(0, 1e-12, 1e-9, 1e-6, 1e-4, 9e-4, 1e-3, 1.1e-3, 1e-2);

describe('continuity at a joint whose tangent is tiny or zero', () => {
  for (const level of LEVELS) {
    it(`${level}: enforced, finite, and reported as holding`, () => {
      fc.assert(
        fc.property(
          fc.constantFrom(...BASIS_IDS),
          fc.constantFrom(...BASIS_IDS),
          geometry4,
          geometry4,
          scale,
          speed,
          (basisA, basisB, ga, gb, k, s) => {
            const scaled = (g: Vec2[]) => g.map(([x, y]): Vec2 => [x * k, y * k]);
            const a: Segment = {
              basis: basisA,
              geometry: slowAtTheEnd(basisA, scaled(ga), s) as unknown as GeometryVector,
            };
            const b: Segment = { basis: basisB, geometry: scaled(gb) as unknown as GeometryVector };
            const enforced = enforceContinuity(level, a, b);
            for (const row of enforced.geometry) expect(row.every(Number.isFinite)).toBe(true);
            const report = continuityAt(a, enforced);
            for (const implied of impliedLevels(level)) {
              if (!report.holds[implied]) {
                throw new Error(
                  `${implied} fails after enforcing ${level} (speed ${s}, scale ${k}): ${JSON.stringify(report)}`,
                );
              }
            }
            expect(Number.isFinite(report.angle)).toBe(true);
          },
        ),
        { numRuns: 1500 },
      );
    });
  }

  it("G2 at a slow tangent into a sharp bend: b takes a's speed rather than outgrow a", () => {
    // Found by the property above (seed 1114889967): keeping the B-spline's own speed made its
    // control points 6000 times the joint's size, so a's tangent no longer counted as moving.
    const a: Segment = {
      basis: 'bezier',
      geometry: [
        [-113250, -111250],
        [63500, 110000],
        [48363.675, 101619.3375],
        [48375, 101625],
      ] as unknown as GeometryVector,
    };
    const b: Segment = {
      basis: 'bspline',
      geometry: [
        [0, -55125],
        [27875, 112125],
        [-18250, 23250],
        [21000, -250],
      ] as unknown as GeometryVector,
    };
    const report = continuityAt(a, enforceContinuity('G2', a, b));
    expect(report.moving).toEqual([true, true]);
    expect(report.holds.G1 && report.holds.G2).toBe(true);
  });

  it('G1 at a zero tangent: b stops at the joint too, so the velocities coincide (both zero)', () => {
    const a: Segment = {
      basis: 'bezier',
      geometry: [
        [0, 0],
        [1, 1],
        [2, 0],
        [2, 0],
      ],
    };
    const b: Segment = {
      basis: 'bezier',
      geometry: [
        [2, 0],
        [3, 1],
        [4, 1],
        [5, 0],
      ],
    };
    expect(length(jointValues(a, 1).velocity)).toBe(0);
    const enforced = enforceContinuity('G1', a, b);
    expect(enforced.geometry[1]).toEqual([2, 0]);
    expect(continuityAt(a, enforced).holds).toMatchObject({ C0: true, G1: true, C1: true });
  });
});
