import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { GeometryVector } from '../../src/math';
import { BASIS_IDS } from '../../src/math';
import type { MatchPart } from '../../src/practice';
import {
  MAX_SEED,
  checkExercise,
  matchHint,
  matchThreshold,
  sampleMatchCurve,
  scoreMatch,
} from '../../src/practice';
import { RUNS } from '../math/support';
import { exercise } from './support';

const seeds = fc.integer({ min: 0, max: MAX_SEED });
const partOf = (seed: number): MatchPart => {
  const part = exercise('matching', seed).parts[0];
  if (part?.kind !== 'match') throw new Error('match');
  return part;
};

/** The symmetric largest distance between two sampled curves, by brute force (every pair). */
function bruteForce(a: Float64Array, b: Float64Array): number {
  const oneWay = (from: Float64Array, to: Float64Array) => {
    let worst = 0;
    for (let i = 0; i < from.length; i += 2) {
      let nearest = Infinity;
      for (let j = 0; j + 3 < to.length; j += 2) {
        const [ax, ay, bx, by] = [to[j]!, to[j + 1]!, to[j + 2]!, to[j + 3]!];
        const [dx, dy] = [bx - ax, by - ay];
        const l = dx * dx + dy * dy;
        const s =
          l === 0
            ? 0
            : Math.max(0, Math.min(1, ((from[i]! - ax) * dx + (from[i + 1]! - ay) * dy) / l));
        nearest = Math.min(nearest, Math.hypot(from[i]! - ax - s * dx, from[i + 1]! - ay - s * dy));
      }
      worst = Math.max(worst, nearest);
    }
    return worst;
  };
  return Math.max(oneWay(a, b), oneWay(b, a));
}

const line = (dy: number): GeometryVector => [
  [0, dy],
  [1, dy],
  [2, dy],
  [3, dy],
];

describe('matching', () => {
  it('scores two parallel Bezier lines a unit apart as 1, and a line 3-4-5 long gets 3% of 5', () => {
    const part: MatchPart = {
      kind: 'match',
      id: 'match',
      prompt: '',
      basis: 'bezier',
      target: line(0),
      start: line(1),
      threshold: 0.09,
      hint: '',
      answerTex: '',
    };
    expect(scoreMatch(part, line(1)).distance).toBeCloseTo(1, 12);
    expect(scoreMatch(part, line(0)).distance).toBe(0);
    expect(scoreMatch(part, line(0.09)).passed).toBe(true);
    expect(scoreMatch(part, line(0.1)).passed).toBe(false);
    // The same line traced backwards is the same curve.
    expect(
      scoreMatch(part, [...line(0)].reverse() as unknown as GeometryVector).distance,
    ).toBeCloseTo(0, 12);
    const diagonal: GeometryVector = [
      [0, 0],
      [1, 4 / 3],
      [2, 8 / 3],
      [3, 4],
    ];
    expect(matchThreshold('bezier', diagonal)).toBeCloseTo(0.15, 12);
  });

  it('the target passes, the start is far off (1000 seeds, every basis)', () => {
    const bases = new Set<string>();
    fc.assert(
      fc.property(seeds, (seed) => {
        const e = exercise('matching', seed);
        const part = e.parts[0];
        if (part?.kind !== 'match') throw new Error('match');
        bases.add(part.basis);
        expect(checkExercise(e, { match: { kind: 'match', geometry: part.target } }).solved).toBe(
          true,
        );
        const start = scoreMatch(part, part.start);
        expect(start.passed).toBe(false);
        expect(start.distance).toBeGreaterThanOrEqual(5 * part.threshold);
        expect(part.threshold).toBeGreaterThan(0.05);
      }),
      RUNS,
    );
    expect([...bases].sort()).toEqual([...BASIS_IDS].sort());
  });

  it('the score is the brute-force distance over every pair of samples (150 seeds, near and far)', () => {
    for (let seed = 0; seed < 150; seed++) {
      const part = partOf(seed);
      const near = part.target.map(([x, y], j) => [
        x + 0.04 * j,
        y - 0.03,
      ]) as unknown as GeometryVector;
      for (const g of [part.start, near]) {
        const brute = bruteForce(
          sampleMatchCurve(part.basis, part.target),
          sampleMatchCurve(part.basis, g),
        );
        expect(scoreMatch(part, g).distance).toBeCloseTo(brute, 9);
      }
    }
  });

  it('the hint names where and what to move, and says when it matches', () => {
    for (let seed = 0; seed < 100; seed++) {
      const part = partOf(seed);
      expect(matchHint(part, part.start)).toMatch(
        /^The curves are furthest apart near t = [\d.]+ \([\d.]+ apart; within [\d.]+ passes\)\. Try moving (P1|P2|P3|P4|R1|R4)\.$/,
      );
      expect(matchHint(part, part.target)).toMatch(/^It matches: the curves are at most 0 apart/);
    }
  });

  it('the hint names the handle that is off', () => {
    for (let seed = 0; seed < 60; seed++) {
      const part = partOf(seed);
      for (let row = 0; row < 4; row++) {
        // Only this handle moved, by a lot: the hint must name it (or the distance is tiny).
        const g = part.target.map((p, j) =>
          j === row ? [p[0] + 3, p[1] - 2] : p,
        ) as unknown as GeometryVector;
        const score = scoreMatch(part, g);
        if (score.passed) continue;
        expect(matchHint(part, g)).toContain(
          `Try moving ${['P1', 'P2', 'P3', 'P4'][row]!.replace(/P(\d)/, (m) => (part.basis === 'hermite' ? ['P1', 'P4', 'R1', 'R4'][row]! : m))}.`,
        );
      }
    }
  });

  it('scores fast enough to run on every drag frame (median of 200 under 1 ms)', () => {
    const part = partOf(3);
    const times: number[] = [];
    for (let k = 0; k < 200; k++) {
      const g = part.target.map(([x, y]) => [
        x + 0.05 * Math.sin(k),
        y - 0.03,
      ]) as unknown as GeometryVector;
      const t0 = performance.now();
      scoreMatch(part, g);
      times.push(performance.now() - t0);
    }
    times.sort((a, b) => a - b);
    expect(times[100]).toBeLessThan(1);
  });
});
