import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Rational, continuityAt } from '../../src/math';
import type { GeometryVector, RationalMatrix } from '../../src/math';
import { MAX_SEED } from '../../src/practice';
import { RUNS } from '../math/support';
import { answersOf, exercise } from './support';

const seeds = fc.integer({ min: 0, max: MAX_SEED });
const floats = (g: RationalMatrix): GeometryVector =>
  g.map((row) => [row[0]!.toNumber(), row[1]!.toNumber()] as const) as unknown as GeometryVector;
const choiceAnswer = (seed: number) => {
  const part = exercise('continuity', seed).parts[0]!;
  return part.kind === 'choice' ? part.answer : undefined;
};
const LEVELS = ['C0', 'G1', 'C1', 'C2'] as const;

describe('continuity', () => {
  it('seed 2: P4 = P5 = (5,2), velocities 3(3,2) both sides, accelerations 6(3,6) both sides: all hold (by hand)', () => {
    expect(choiceAnswer(2)).toEqual(['C0', 'G1', 'C1', 'C2']);
  });

  it('seed 42: P4 = P5, but velocities (6,-6) and (12,6) point differently: only C0 (by hand)', () => {
    expect(choiceAnswer(42)).toEqual(['C0']);
  });

  it('seed 7: P4 = (6,3) but P5 = (7,2): none, and the answer is “none of them”', () => {
    expect(choiceAnswer(7)).toEqual(['none']);
    const e = exercise('continuity', 7);
    expect(e.live.params).toEqual({
      scene: 'continuity',
      level: 'none',
      basis: 'bezier',
      g: '2,2;2,4;4,0;6,3|7,2;6,2;8,5;12,3',
      t: '1',
    });
  });

  it('seed 1: P6 = 2P4 − P3 = (3,6) and P7 = P2 − 4P3 + 4P4 = (-3,4) make the joint C2 (by hand)', () => {
    expect(answersOf(exercise('continuity', 1), 'P')).toEqual([
      ['3', '6'],
      ['-3', '4'],
    ]);
  });

  it('the verdicts agree with the math core’s continuityAt and are never borderline (1000 seeds)', () => {
    const patterns = new Set<string>();
    const places = new Set<string>();
    fc.assert(
      fc.property(seeds, (seed) => {
        const e = exercise('continuity', seed);
        if (e.data.kind !== 'continuity') throw new Error('kind');
        const a = { basis: 'bezier' as const, geometry: floats(e.data.first) };
        const b = { basis: 'bezier' as const, geometry: floats(e.data.second) };
        const report = continuityAt(a, b);
        if (e.data.question === 'levels') {
          const holds = LEVELS.filter((level) => report.holds[level]);
          const expected = holds.length === 0 ? ['none'] : holds;
          expect(choiceAnswer(seed)).toEqual(expected);
          patterns.add(expected.join('+'));
          // Integer geometry: any gap that is not zero is at least a unit (a 3 or 6 for Q', Q'').
          if (!report.holds.C0) expect(report.positionGap).toBeGreaterThan(0.999);
          if (report.holds.C0 && !report.holds.C1)
            expect(report.velocityGap).toBeGreaterThan(2.999);
          if (report.holds.C1 && !report.holds.C2)
            expect(report.accelerationGap).toBeGreaterThan(5.999);
          if (report.holds.C0 && !report.holds.G1) expect(report.angle).toBeGreaterThan(0.01);
          // Both sides move at the joint: G1's "same direction" is always defined.
          expect(report.moving).toEqual([true, true]);
        } else {
          places.add(e.data.level);
          expect(report.holds[e.data.level]).toBe(true);
          const first = e.data.first;
          const [p2, p3, p4] = [first[1]!, first[2]!, first[3]!];
          const asked = answersOf(e, 'P');
          const [two, four] = [Rational.of(2), Rational.of(4)];
          // P6 = 2P4 - P3; P7 = P2 - 4P3 + 4P4 (by hand from Q' and Q'' of a Bezier segment).
          expect(asked[0]).toEqual([0, 1].map((j) => two.mul(p4[j]!).sub(p3[j]!).toString()));
          if (e.data.level === 'C2') {
            expect(asked[1]).toEqual(
              [0, 1].map((j) => p2[j]!.sub(four.mul(p3[j]!)).add(four.mul(p4[j]!)).toString()),
            );
          } else {
            expect(report.holds.C2).toBe(false);
          }
          // The second segment starts at the first's end, as the question says.
          expect(e.data.second[0]!.map(String)).toEqual(p4.map(String));
        }
      }),
      RUNS,
    );
    expect([...patterns].sort()).toEqual(['C0', 'C0+G1', 'C0+G1+C1', 'C0+G1+C1+C2', 'none']);
    expect([...places].sort()).toEqual(['C1', 'C2']);
  });
});
