import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  BASIS_IDS,
  CONTINUITY_LEVELS,
  basis,
  coefficients,
  continuityAt,
  evaluate,
  geometryMatrix,
  impliedLevels,
  jointValues,
  length,
} from '../../src/math';
import type { BasisId, ContinuityLevel, GeometryVector, Segment } from '../../src/math';
import {
  enforceAlongChain,
  enforceContinuityBackward,
  enforcedEndRows,
  reverseSegment,
  reversedRow,
} from '../../src/math/segmentChain';
import { RUNS, basisId, expectClose, geometry, parameter, sizeOf } from './support';

const at = (segment: Segment, t: number): number[] =>
  evaluate(coefficients(basis(segment.basis).matrix, geometryMatrix(segment.geometry)), t);

/** Rows with -0 read as 0: toEqual tells them apart, geometry does not. */
const unsigned = (rows: readonly (readonly number[])[]): number[][] =>
  rows.map((row) => row.map((x) => x + 0));

const bezier = (geometry: GeometryVector): Segment => ({ basis: 'bezier', geometry });

/** Every level `level` implies holds where a ends and b begins. */
function expectHolds(level: ContinuityLevel, a: Segment, b: Segment): void {
  const report = continuityAt(a, b);
  for (const implied of impliedLevels(level)) {
    if (!report.holds[implied]) throw new Error(`${implied} fails: ${JSON.stringify(report)}`);
  }
}

/**
 * Each joint speed at rest, or clearly moving against the size of the geometry: G2 compares
 * curvatures Q' × Q'' / |Q'|^3, which turn float noise into misses when a speed is tiny beside
 * the accelerations (an edge the core's own continuityAt shares; see the scene's report).
 */
function clearOfDegenerate(a: Segment, b: Segment): boolean {
  const size = sizeOf([...a.geometry, ...b.geometry]);
  return [length(jointValues(a, 1).velocity), length(jointValues(b, 0).velocity)].every(
    (speed) => speed === 0 || speed > 1e-2 * size,
  );
}

describe('reverseSegment: Q_rev(t) = Q(1 - t)', () => {
  it('reads a Bezier polygon backwards and swaps and negates Hermite tangents', () => {
    expect(
      reverseSegment(
        bezier([
          [0, 0],
          [1, 3],
          [4, 3],
          [5, 0],
        ]),
      ).geometry,
    ).toEqual([
      [5, 0],
      [4, 3],
      [1, 3],
      [0, 0],
    ]);
    const hermite: Segment = {
      basis: 'hermite',
      geometry: [
        [0, 0],
        [4, 0],
        [3, 6],
        [3, -6],
      ],
    };
    expect(reverseSegment(hermite).geometry).toEqual([
      [4, 0],
      [0, 0],
      [-3, 6],
      [-3, -6],
    ]);
  });

  it('traces the same points backwards in every basis, and twice is the original', () => {
    fc.assert(
      fc.property(basisId, geometry, parameter, (id: BasisId, g, t) => {
        const segment: Segment = { basis: id, geometry: g };
        const reversed = reverseSegment(segment);
        expectClose(at(reversed, t), at(segment, 1 - t), sizeOf(g), 1e-9);
        expect(unsigned(reverseSegment(reversed).geometry)).toEqual(unsigned(g));
      }),
      RUNS,
    );
  });

  it('maps rows to their mirror, and the map is its own inverse', () => {
    for (const id of BASIS_IDS) {
      for (let r = 0; r < 4; r++) expect(reversedRow(id, reversedRow(id, r))).toBe(r);
    }
    expect([0, 1, 2, 3].map((r) => reversedRow('hermite', r))).toEqual([1, 0, 3, 2]);
  });
});

describe('enforceContinuityBackward: b is the reference, a adapts at its end', () => {
  it('mirrors the handle for C1 Bezier: P3 = 2·P4 - P6', () => {
    const b = bezier([
      [3, 0],
      [4, -1],
      [6, -1],
      [7, 0],
    ]);
    const a = enforceContinuityBackward(
      'C1',
      bezier([
        [0, 0],
        [1, 1],
        [9, 9],
        [9, 9],
      ]),
      b,
    );
    expect(a.geometry[0]).toEqual([0, 0]);
    expect(a.geometry[1]).toEqual([1, 1]);
    expect(a.geometry[2][0]).toBeCloseTo(2, 12);
    expect(a.geometry[2][1]).toBeCloseTo(1, 12);
    expect(a.geometry[3]).toEqual([3, 0]);
  });

  it('names the rows it moves: the end rows, nearest the joint first', () => {
    expect(enforcedEndRows('C0', 'bezier')).toEqual([3]);
    expect(enforcedEndRows('C1', 'bezier')).toEqual([3, 2]);
    expect(enforcedEndRows('C2', 'bezier')).toEqual([3, 2, 1]);
    expect(enforcedEndRows('C1', 'hermite')).toEqual([1, 3]); // P4, R4
    expect(enforcedEndRows('C2', 'hermite')).toEqual([1, 3, 2]); // P4, R4, R1: P1 stays
  });

  for (const id of BASIS_IDS) {
    for (const level of CONTINUITY_LEVELS) {
      it(`makes ${level} hold for a ${id} first segment, moving only its end rows`, () => {
        fc.assert(
          fc.property(geometry, geometry, (ga, gb) => {
            const a: Segment = { basis: id, geometry: ga };
            const b: Segment = { basis: id, geometry: gb };
            if (level === 'G2') fc.pre(clearOfDegenerate(a, b));
            const enforced = enforceContinuityBackward(level, a, b);
            expectHolds(level, enforced, b);
            const moved = new Set(enforcedEndRows(level, id));
            enforced.geometry.forEach((row, i) => {
              if (!moved.has(i)) expect(unsigned([row])).toEqual(unsigned([ga[i]!]));
            });
          }),
          RUNS,
        );
      });
    }
  }
});

describe('enforceAlongChain: the reshaped segments stay, every joint holds', () => {
  const chain = (n: number): GeometryVector[] =>
    Array.from({ length: n }, (_, k) => [
      [4 * k, 0],
      [4 * k + 1, 2 + k],
      [4 * k + 2, -1],
      [4 * k + 3 + (k % 2), 1],
    ]);

  it('carries C2 and G2 from the middle segment to both ends, leaving it alone', () => {
    for (const level of ['C2', 'G2'] as const) {
      for (const id of BASIS_IDS) {
        const start = chain(5);
        const out = enforceAlongChain(level, id, start, 2, 2, { heldBefore: false });
        expect(out[2]).toBe(start[2]);
        for (let j = 0; j < 4; j++) {
          expectHolds(
            level,
            { basis: id, geometry: out[j]! },
            { basis: id, geometry: out[j + 1]! },
          );
        }
      }
    }
  });

  it('stops as soon as the change stops spreading when the chain held before', () => {
    const held = enforceAlongChain('C1', 'bezier', chain(6), 0, 0, { heldBefore: false });
    const moved = held.slice();
    // P3 of the third segment: only the fourth segment's P2 (and P1) must follow.
    moved[2] = [held[2]![0], held[2]![1], [9, 9], held[2]![3]];
    const out = enforceAlongChain('C1', 'bezier', moved, 2, 2, { heldBefore: true });
    expect(out[3]).not.toBe(moved[3]);
    for (const k of [0, 1, 2, 4, 5]) expect(out[k]).toBe(moved[k]);
    for (let j = 0; j < 5; j++) expectHolds('C1', bezier(out[j]!), bezier(out[j + 1]!));
  });

  for (const id of BASIS_IDS) {
    it(`holds every level along a ${id} chain reshaped anywhere`, () => {
      fc.assert(
        fc.property(
          fc.array(geometry, { minLength: 2, maxLength: 6 }),
          fc.nat(),
          // G2 is left to the example above: with a speed at the edge of DEGENERATE_SPEED its
          // curvature test divides float noise by |Q'|^3, which the core's own G2 also meets.
          fc.constantFrom<ContinuityLevel>('C0', 'G1', 'C1', 'C2'),
          (gs, pick, level: ContinuityLevel) => {
            const k = pick % gs.length;
            const out = enforceAlongChain(level, id, gs, k, k, { heldBefore: false });
            expect(out[k]).toBe(gs[k]);
            for (let j = 0; j + 1 < out.length; j++) {
              // Joint by joint, as a walk would check it: G1 and G2 rescale speeds, so a far
              // joint can amplify the geometry; each joint still holds to its own tolerance.
              expectHolds(
                level,
                { basis: id, geometry: out[j]! },
                { basis: id, geometry: out[j + 1]! },
              );
            }
          },
        ),
        { numRuns: 300 },
      );
    });
  }
});
