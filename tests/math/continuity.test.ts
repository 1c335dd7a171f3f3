import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  BASIS_IDS,
  CONTINUITY_LEVELS,
  DEGENERATE_SPEED,
  MAX_G2_ACCELERATION_GROWTH,
  basis,
  coefficients,
  continuityAt,
  enforceContinuity,
  enforcedRows,
  geometryMatrix,
  impliedLevels,
  jointValues,
  length,
  velocity,
} from '../../src/math';
import type { BasisId, ContinuityLevel, GeometryVector, Segment } from '../../src/math';
import { RUNS, basisId, geometry } from './support';

const bezier = (geometry: GeometryVector): Segment => ({ basis: 'bezier', geometry });

/** Q'(t) of a segment as a length. */
function speedAt(segment: Segment, t: number): number {
  const [x = 0, y = 0] = velocity(
    coefficients(basis(segment.basis).matrix, geometryMatrix(segment.geometry)),
    t,
  );
  return length([x, y]);
}

const first = bezier([
  [0, 0],
  [1, 1],
  [2, 1],
  [3, 0],
]);

describe('continuityAt: what holds where Q_a(1) meets Q_b(0)', () => {
  it('lists the levels weakest first, and what each implies', () => {
    expect(CONTINUITY_LEVELS).toEqual(['C0', 'G1', 'C1', 'G2', 'C2']);
    expect(impliedLevels('C0')).toEqual(['C0']);
    expect(impliedLevels('G1')).toEqual(['C0', 'G1']);
    expect(impliedLevels('C1')).toEqual(['C0', 'G1', 'C1']);
    expect(impliedLevels('G2')).toEqual(['C0', 'G1', 'G2']);
    expect(impliedLevels('C2')).toEqual(CONTINUITY_LEVELS);
  });

  it('sees a gap: nothing holds', () => {
    const report = continuityAt(
      first,
      bezier([
        [4, 0],
        [5, -1],
        [6, -1],
        [7, 0],
      ]),
    );
    expect(report.holds).toEqual({ C0: false, G1: false, C1: false, G2: false, C2: false });
    expect(report.positionGap).toBe(1);
  });

  it('C0: points coincide, velocities do not', () => {
    const report = continuityAt(
      first,
      bezier([
        [3, 0],
        [3, 1],
        [4, 1],
        [5, 0],
      ]),
    );
    expect(report.holds).toMatchObject({ C0: true, G1: false, C1: false });
    expect(report.angle).toBeCloseTo((3 * Math.PI) / 4, 12);
  });

  it('G1: velocities share a direction but not a length', () => {
    const report = continuityAt(
      first,
      bezier([
        [3, 0],
        [5, -2],
        [6, -2],
        [7, 0],
      ]),
    );
    expect(report.holds).toMatchObject({ C0: true, G1: true, C1: false });
    expect(report.angle).toBe(0);
    expect(report.velocityGap).toBeCloseTo(3 * Math.SQRT2, 12);
  });

  it('C1 and C2: velocities and then accelerations coincide', () => {
    // The mirror image continues the curve's x(t), y(t) smoothly? Not in acceleration:
    const c1 = continuityAt(
      first,
      bezier([
        [3, 0],
        [4, -1],
        [5, -1],
        [6, 0],
      ]),
    );
    expect(c1.holds).toMatchObject({ C0: true, G1: true, C1: true, C2: false });
    // The same cubic, continued: Q_b(t) = Q_a(1 + t) shares every derivative at the joint.
    const line = bezier([
      [0, 0],
      [1, 0],
      [2, 0],
      [3, 0],
    ]);
    const c2 = continuityAt(
      line,
      bezier([
        [3, 0],
        [4, 0],
        [5, 0],
        [6, 0],
      ]),
    );
    expect(c2.holds).toEqual({ C0: true, G1: true, C1: true, G2: true, C2: true });
    expect([c2.positionGap, c2.velocityGap, c2.accelerationGap]).toEqual([0, 0, 0]);
  });

  it('G2 without C1: same direction and curvature, different speed', () => {
    const arc = bezier([
      [0, 0],
      [1, 0],
      [2, 0],
      [3, 0],
    ]);
    const faster = bezier([
      [3, 0],
      [5, 0],
      [7, 0],
      [9, 0],
    ]);
    expect(continuityAt(arc, faster).holds).toMatchObject({
      G1: true,
      C1: false,
      G2: true,
      C2: false,
    });
  });

  it('compares across bases (a Hermite end against a Bezier start)', () => {
    const hermite: Segment = {
      basis: 'hermite',
      geometry: [
        [0, 0],
        [3, 0],
        [3, 3],
        [3, -3],
      ],
    };
    const next = bezier([
      [3, 0],
      [4, -1],
      [5, -1],
      [6, 0],
    ]);
    expect(continuityAt(hermite, next).holds).toMatchObject({ C0: true, C1: true });
  });

  it('never reports NaN for zero tangents', () => {
    const still = bezier([
      [0, 0],
      [0, 0],
      [0, 0],
      [0, 0],
    ]);
    const report = continuityAt(still, still);
    expect(report.holds).toEqual({ C0: true, G1: true, C1: true, G2: true, C2: true });
    expect(report.angle).toBe(0);
    const fromRest = continuityAt(
      still,
      bezier([
        [0, 0],
        [1, 0],
        [2, 0],
        [3, 0],
      ]),
    );
    expect(fromRest.holds).toMatchObject({ C0: true, G1: false, C1: false });
    expect(Number.isNaN(fromRest.angle)).toBe(false);
  });

  it('reports the joint values with the sizes its tolerances scale by', () => {
    const end = jointValues(first, 1);
    expect(end.position).toEqual([3, 0]);
    expect(end.velocity).toEqual([3, -3]);
    expect(end.acceleration).toEqual([0, -6]);
    // Q'(1) = 3·P4 - 3·P3, so its size is 1 + 3·|P3| + 3·|P4| with |P| the largest coordinate.
    expect(end.sizes).toEqual([4, 16, 1 + 6 * 1 + 12 * 2 + 6 * 3]);
  });

  it('scales its tolerances with the geometry', () => {
    const far: Segment = bezier([
      [1e6, 0],
      [1e6 + 1, 0],
      [1e6 + 2, 0],
      [1e6 + 3, 0],
    ]);
    const next = bezier([
      [1e6 + 3 + 1e-6, 0],
      [1e6 + 4, 0],
      [1e6 + 5, 0],
      [1e6 + 6, 0],
    ]);
    expect(continuityAt(far, next).holds.C0).toBe(true); // 1e-6 in a million is float noise
    const tiny = bezier([
      [0, 0],
      [1e-3, 0],
      [2e-3, 0],
      [3e-3, 0],
    ]);
    const apart = bezier([
      [3e-3 + 1e-6, 0],
      [4e-3, 0],
      [5e-3, 0],
      [6e-3, 0],
    ]);
    expect(continuityAt(tiny, apart).holds.C0).toBe(false); // but not in a thousandth
  });
});

describe('enforceContinuity: move the fewest rows of b so the level holds', () => {
  it('moves the rows nearest the joint', () => {
    expect(enforcedRows('C0', 'bezier')).toEqual([0]);
    expect(enforcedRows('C1', 'bezier')).toEqual([0, 1]);
    expect(enforcedRows('C2', 'bezier')).toEqual([0, 1, 2]);
    expect(enforcedRows('G1', 'hermite')).toEqual([0, 2]); // P1, R1
    expect(enforcedRows('C2', 'hermite')).toEqual([0, 2, 3]); // P1, R1, R4: P4 stays
    expect(enforcedRows('C0', 'catmull-rom')).toEqual([1]); // Q(0) = P2
    expect(enforcedRows('C1', 'catmull-rom')).toEqual([1, 0]);
    expect(enforcedRows('C0', 'bspline')).toEqual([1]);
    expect(enforcedRows('G2', 'bspline')).toEqual([1, 0, 2]);
  });

  it('mirrors the handle for C1 Bezier: P2 = 2·P1 - P3 of the first segment', () => {
    const second = enforceContinuity(
      'C1',
      first,
      bezier([
        [9, 9],
        [9, 9],
        [6, -1],
        [7, 0],
      ]),
    );
    expect(second.basis).toBe('bezier');
    expect(second.geometry[0]).toEqual([3, 0]);
    expect(second.geometry[1][0]).toBeCloseTo(4, 12);
    expect(second.geometry[1][1]).toBeCloseTo(-1, 12);
    expect(second.geometry.slice(2)).toEqual([
      [6, -1],
      [7, 0],
    ]);
  });

  it("for G1 keeps b its own speed, along a's direction", () => {
    const b = bezier([
      [3, 0],
      [3, 2],
      [6, -1],
      [7, 0],
    ]); // |Q_b'(0)| = 6
    const second = enforceContinuity('G1', first, b);
    expect(speedAt(second, 0)).toBeCloseTo(6, 12);
    expect(continuityAt(first, second).holds).toMatchObject({ G1: true, C1: false });
  });

  it('handles a zero tangent without NaN: a segment ending at rest is followed from rest', () => {
    const resting = bezier([
      [0, 0],
      [1, 1],
      [3, 0],
      [3, 0],
    ]); // P3 = P4: Q_a'(1) = 0
    for (const level of CONTINUITY_LEVELS) {
      const second = enforceContinuity(
        level,
        resting,
        bezier([
          [5, 5],
          [6, 6],
          [7, 5],
          [8, 5],
        ]),
      );
      for (const row of second.geometry) expect(row.every(Number.isFinite)).toBe(true);
      for (const implied of impliedLevels(level)) {
        expect(continuityAt(resting, second).holds[implied]).toBe(true);
      }
    }
    const stillB = bezier([
      [3, 0],
      [3, 0],
      [5, 1],
      [6, 0],
    ]); // b starts at rest: borrow a's speed
    const second = enforceContinuity('G1', first, stillB);
    expect(speedAt(second, 0)).toBeCloseTo(speedAt(first, 1), 12);
    expect(DEGENERATE_SPEED).toBeGreaterThan(0);
  });

  it('for G2 keeps b its speed and matches the curvature with the normal acceleration', () => {
    const arc = bezier([
      [0, 0],
      [1, 1],
      [2, 1],
      [3, 0],
    ]);
    const second = enforceContinuity(
      'G2',
      arc,
      bezier([
        [3, 0],
        [5, -2],
        [6, -2],
        [7, -1],
      ]),
    );
    expect(speedAt(second, 0)).toBeCloseTo(6 * Math.SQRT2, 9); // |3(P2 - P1)| of b, kept
    expect(continuityAt(arc, second).holds).toMatchObject({ G1: true, C1: false, G2: true });
    expect(MAX_G2_ACCELERATION_GROWTH).toBeGreaterThan(1);
  });

  it('does nothing to a joint that already holds the level', () => {
    const line = bezier([
      [0, 0],
      [1, 0],
      [2, 0],
      [3, 0],
    ]);
    const next = bezier([
      [3, 0],
      [4, 0],
      [5, 0],
      [6, 0],
    ]);
    expect(enforceContinuity('C2', line, next)).toEqual(next);
  });

  const levels: readonly ContinuityLevel[] = CONTINUITY_LEVELS;
  for (const id of BASIS_IDS) {
    for (const level of levels) {
      it(`makes ${level} (and what it implies) hold for a ${id} second segment`, () => {
        fc.assert(
          fc.property(basisId, geometry, geometry, (firstBasis: BasisId, ga, gb) => {
            const a: Segment = { basis: firstBasis, geometry: ga };
            const b: Segment = { basis: id, geometry: gb };
            const enforced = enforceContinuity(level, a, b);
            const report = continuityAt(a, enforced);
            for (const implied of impliedLevels(level)) {
              if (!report.holds[implied]) {
                throw new Error(`${implied} fails: ${JSON.stringify(report)}`);
              }
            }
            const moved = new Set(enforcedRows(level, id));
            enforced.geometry.forEach((row, i) => {
              if (!moved.has(i)) expect(row).toEqual(gb[i]);
            });
            if (level === 'G1') {
              const [end, start] = [jointValues(a, 1), jointValues(b, 0)];
              const before = length(start.velocity);
              const keeps =
                before > DEGENERATE_SPEED * start.sizes[1] &&
                length(end.velocity) > DEGENERATE_SPEED * end.sizes[1];
              const after = jointValues(enforced, 0);
              if (keeps) {
                expect(Math.abs(length(after.velocity) - before)).toBeLessThan(
                  1e-9 * after.sizes[1],
                );
              }
            }
          }),
          RUNS,
        );
      });
    }
  }
});
