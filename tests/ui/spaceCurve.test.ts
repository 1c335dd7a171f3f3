/** One curve in space (src/ui/parts/spaceCurveState.ts, spaceCurve.ts): handles, samples, words. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { GeometryVector3, Vec3 } from '../../src/math';
import { BASIS_IDS, basis, coefficients, evaluate, geometryMatrix3 } from '../../src/math';
import { describeSpaceCurve, spaceCurvePicture } from '../../src/ui/parts/spaceCurve';
import {
  SPACE_CURVE_SAMPLES,
  deriveSpaceCurve,
  moveSpaceHandle,
  spaceHandlesOf,
} from '../../src/ui/parts/spaceCurveState';

const small = fc.integer({ min: -50, max: 50 }).map((k) => k / 4);
const vec: fc.Arbitrary<Vec3> = fc.tuple(small, small, small);
const geometry = fc.tuple(vec, vec, vec, vec) as fc.Arbitrary<GeometryVector3>;

describe('one curve in space', () => {
  it('moving a handle to where it is leaves G as it was, in every basis', () => {
    fc.assert(
      fc.property(geometry, fc.constantFrom(...BASIS_IDS), (g, id) => {
        spaceHandlesOf(id, g).forEach((hd, i) => {
          const back = moveSpaceHandle(id, g, i, hd.position);
          back.forEach((row, r) => row.forEach((v, c) => expect(v).toBeCloseTo(g[r]![c]!, 9)));
        });
      }),
    );
  });

  it('puts Hermite’s tangent handles at a third of R1 and R4 (Bezier’s P2 and P3)', () => {
    const g: GeometryVector3 = [
      [0, 0, 0],
      [4, 0, 1],
      [3, 6, 3],
      [3, -6, 0],
    ];
    const [, , r1, r4] = spaceHandlesOf('hermite', g);
    expect(r1!.position).toEqual([1, 2, 1]);
    expect(r4!.position).toEqual([3, 2, 1]);
    const picture = spaceCurvePicture({ basis: 'hermite', geometry: g, t: 0.5 }, [
      'a',
      'b',
      'c',
      'd',
    ]);
    expect(picture.arrows).toEqual([
      { from: [0, 0, 0], to: [1, 2, 1], color: 'c' },
      { from: [3, 2, 1], to: [4, 0, 1], color: 'd' },
    ]);
  });

  it('samples Q(t) = T·M·G in three coordinates, cached by G', () => {
    const g: GeometryVector3 = [
      [0, 0, 0],
      [1, 3, 1],
      [4, 3, 2],
      [5, 0, 0],
    ];
    const d = deriveSpaceCurve({ basis: 'bezier', geometry: g });
    expect(d.samples).toHaveLength(3 * SPACE_CURVE_SAMPLES);
    const c = coefficients(basis('bezier').matrix, geometryMatrix3(g));
    const mid = evaluate(c, 0.5);
    const i = (SPACE_CURVE_SAMPLES - 1) / 2;
    expect([...d.samples.slice(3 * i, 3 * i + 3)]).toEqual(mid);
    expect(deriveSpaceCurve({ basis: 'bezier', geometry: g })).toBe(d);
  });

  it('says every point in three coordinates, and Q(t)', () => {
    const g: GeometryVector3 = [
      [0, 0, 0],
      [1, 3, 1],
      [4, 3, 2],
      [5, 0, 0],
    ];
    expect(describeSpaceCurve({ basis: 'bezier', geometry: g, t: 0.5 })).toBe(
      'Bezier curve in space with P1 = (0, 0, 0), P2 = (1, 3, 1), P3 = (4, 3, 2), P4 = (5, 0, 0). Q(0.5) = (2.5, 2.25, 1.125).',
    );
  });
});
