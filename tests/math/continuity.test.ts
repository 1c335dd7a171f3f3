import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  BASIS_IDS,
  CONTINUITY_LEVELS,
  basis,
  coefficients,
  continuityAt,
  enforceContinuity,
  enforcedRows,
  geometryMatrix,
  impliedLevels,
  jointFrame,
  jointValues,
  length,
  velocity,
} from '../../src/math';
import type { BasisId, ContinuityLevel, GeometryVector, Segment } from '../../src/math';
// The test's tuning constants and the frame's parts are the modules' own, not the library's.
import { JOINT_TOLERANCE } from '../../src/math/continuity.js';
import {
  DIRECTIONLESS_SPEED,
  MAX_G2_ACCELERATION_GROWTH,
} from '../../src/math/continuityEnforcement.js';
import { scaledSide } from '../../src/math/jointFrame.js';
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
    expect(report.positionGap).toBeCloseTo(1, 14);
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
    // Taken in the joint's frame (centred and divided by its size): 0 up to that rounding.
    expect(report.angle).toBeLessThan(1e-15);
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

  it('reports the joint values, and the size its tolerances are relative to', () => {
    const end = jointValues(first, 1);
    expect(end.position).toEqual([3, 0]);
    expect(end.velocity).toEqual([3, -3]);
    expect(end.acceleration).toEqual([0, -6]);
    // The control points (0,0) (1,1) (2,1) (3,0) twice: centroid (1.5, 0.5), farthest
    // distance |(1.5, 0.5)| = √2.5 from it.
    const frame = jointFrame(first, first);
    expect(frame.centre).toEqual([1.5, 0.5]);
    expect(frame.size).toBeCloseTo(Math.sqrt(2.5), 15);
    expect(continuityAt(first, first).size).toBeCloseTo(Math.sqrt(2.5), 15);
  });

  it('judges a gap against the segments’ own size, wherever they sit', () => {
    const line = (x0: number, y0: number, k: number, gap = 0): Segment =>
      bezier([
        [x0 + gap, y0],
        [x0 + k + gap, y0],
        [x0 + 2 * k + gap, y0],
        [x0 + 3 * k + gap, y0],
      ]);
    // A gap of 1e-6 between two segments of size 3 is a gap, at the origin and a million away
    // (the old rule called it float noise there: its tolerance grew with the coordinates).
    for (const x0 of [0, 1e6, -1e6]) {
      expect(continuityAt(line(x0, 0, 1), line(x0 + 3, 0, 1, 1e-6)).holds.C0).toBe(false);
      expect(continuityAt(line(x0, x0, 1), line(x0 + 3, x0, 1)).holds.C2).toBe(true);
    }
    // And the same gap is none for segments a thousand times larger, a gap for smaller ones.
    expect(continuityAt(line(0, 0, 1e3), line(3e3, 0, 1e3, 1e-6)).holds.C0).toBe(true);
    expect(continuityAt(line(0, 0, 1e-3), line(3e-3, 0, 1e-3, 1e-6)).holds.C0).toBe(false);
    expect(JOINT_TOLERANCE).toBe(1e-8);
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
    expect(DIRECTIONLESS_SPEED).toBeGreaterThan(1);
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
              // b keeps its own speed unless a side is too slow to have a direction.
              const frame = jointFrame(a, b);
              const [end, start] = [scaledSide(a, 1, frame), scaledSide(b, 0, frame)];
              const floor = (side: typeof end) =>
                DIRECTIONLESS_SPEED * JOINT_TOLERANCE * side.gain[1];
              const before = length(start.values[1]);
              const keeps = before > floor(start) && length(end.values[1]) > floor(end);
              if (keeps) {
                const after = scaledSide(enforced, 0, frame);
                expect(Math.abs(length(after.values[1]) - before)).toBeLessThan(
                  JOINT_TOLERANCE * after.gain[1],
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
