import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Rational, deCasteljau } from '../../src/math';
import type { RationalMatrix } from '../../src/math';
import { MAX_SEED } from '../../src/practice';
import { RUNS } from '../math/support';
import { answersOf, exercise } from './support';

const seeds = fc.integer({ min: 0, max: MAX_SEED });
const r = (n: number, d = 1) => Rational.of(n, d);
type P = readonly Rational[];
const at = (g: RationalMatrix, i: number): P => g[i]!;
const combine = (terms: readonly (readonly [Rational, P])[]): P =>
  [0, 1].map((j) => terms.reduce((s, [w, p]) => s.add(w.mul(p[j]!)), r(0)));

/** A Hermite curve's point: the ERRATA polynomials. */
function hermitePoint(g: RationalMatrix, t: Rational): P {
  const [t2, t3] = [t.mul(t), t.mul(t).mul(t)];
  const w = [
    r(2).mul(t3).sub(r(3).mul(t2)).add(r(1)),
    r(-2).mul(t3).add(r(3).mul(t2)),
    t3.sub(r(2).mul(t2)).add(t),
    t3.sub(t2),
  ];
  return combine(w.map((wi, i) => [wi, at(g, i)] as const));
}

/** A Bezier curve's point: the Bernstein weights (1-t)^3, 3t(1-t)^2, 3t^2(1-t), t^3. */
function bezierPoint(g: RationalMatrix, t: Rational): P {
  const s = r(1).sub(t);
  const w = [s.pow(3), r(3).mul(t).mul(s.pow(2)), r(3).mul(t.pow(2)).mul(s), t.pow(3)];
  return combine(w.map((wi, i) => [wi, at(g, i)] as const));
}

const text = (p: P) => p.map(String);
const PROBES = [r(0), r(1, 5), r(1, 2), r(5, 7), r(1)];

describe('bezier-hermite', () => {
  it('seed 2, to Hermite: P1 (0,1), P2 (1,2), P3 (1,6), P4 (6,4) (by hand: R1 = 3(1,1), R4 = 3(5,-2))', () => {
    expect(answersOf(exercise('bezier-hermite', 2), 'R')).toEqual([
      ['3', '3'],
      ['15', '-6'],
    ]);
  });

  it('seed 1, to Bezier: P1 (0,3), P4 (2,5), R1 (-6,1), R4 (3,1) (by hand: P2 = P1 + R1/3, P3 = P4 - R4/3)', () => {
    const e = exercise('bezier-hermite', 1);
    expect(answersOf(e, 'P')).toEqual([
      ['-2', '10/3'],
      ['1', '14/3'],
    ]);
    expect(e.live.params).toEqual({ scene: 'bezier', basis: 'hermite', g: '0,3;2,5;-6,1;3,1' });
  });

  it('the answer describes the same curve in the other basis (1000 seeds, both directions)', () => {
    const directions = new Set<string>();
    fc.assert(
      fc.property(seeds, (seed) => {
        const e = exercise('bezier-hermite', seed);
        if (e.data.kind !== 'bezier-hermite') throw new Error('kind');
        const { direction, g } = e.data;
        directions.add(direction);
        const parse = (rows: string[][]) => rows.map((row) => row.map((x) => Rational.parse(x)!));
        // Build the other basis's geometry from the answer and compare the curves pointwise.
        const [hermite, bezier] =
          direction === 'to-hermite'
            ? (() => {
                const [r1, r4] = parse(answersOf(e, 'R'));
                return [[at(g, 0), at(g, 3), r1!, r4!], g] as const;
              })()
            : (() => {
                const [p2, p3] = parse(answersOf(e, 'P'));
                return [g, [at(g, 0), p2!, p3!, at(g, 1)]] as const;
              })();
        for (const t of PROBES)
          expect(text(hermitePoint(hermite, t))).toEqual(text(bezierPoint(bezier, t)));
      }),
      RUNS,
    );
    expect([...directions].sort()).toEqual(['to-bezier', 'to-hermite']);
  });
});

describe('de-casteljau', () => {
  it('seed 2: (2,3), (3,3), (6,0), (6,2) at t = 2/3 (by hand)', () => {
    const e = exercise('de-casteljau', 2);
    expect(answersOf(e, 'level1')).toEqual([
      ['8/3', '3'],
      ['5', '1'],
      ['6', '4/3'],
    ]);
    expect(answersOf(e, 'level2')).toEqual([
      ['38/9', '5/3'],
      ['17/3', '11/9'],
    ]);
    expect(answersOf(e, 'level3')).toEqual([['140/27', '37/27']]);
  });

  it('Q(t) is the Bernstein sum, the tangent at t is 3(P234 − P123), level 1 lerps the polygon (1000 seeds)', () => {
    fc.assert(
      fc.property(seeds, (seed) => {
        const e = exercise('de-casteljau', seed);
        if (e.data.kind !== 'de-casteljau') throw new Error('kind');
        const { g, t } = e.data;
        const s = r(1).sub(t);
        const parse = (id: string) =>
          answersOf(e, id).map((row) => row.map((x) => Rational.parse(x)!));
        const [level1, level2, level3] = [parse('level1'), parse('level2'), parse('level3')];
        expect(text(level3[0]!)).toEqual(text(bezierPoint(g, t)));
        level1.forEach((p, i) =>
          expect(text(p)).toEqual(
            text(
              combine([
                [s, at(g, i)],
                [t, at(g, i + 1)],
              ]),
            ),
          ),
        );
        // Q'(t) = -3(1-t)^2 P1 + 3(1-t)(1-3t) P2 + 3t(2-3t) P3 + 3t^2 P4, against 3(P234 - P123).
        const velocity = combine([
          [r(-3).mul(s.pow(2)), at(g, 0)],
          [
            r(3)
              .mul(s)
              .mul(r(1).sub(r(3).mul(t))),
            at(g, 1),
          ],
          [
            r(3)
              .mul(t)
              .mul(r(2).sub(r(3).mul(t))),
            at(g, 2),
          ],
          [r(3).mul(t.pow(2)), at(g, 3)],
        ]);
        expect(
          text(
            combine([
              [r(3), level2[1]!],
              [r(-3), level2[0]!],
            ]),
          ),
        ).toEqual(text(velocity));
        // And the float construction of the math core agrees.
        const floats = deCasteljau(
          g.map((row) => [row[0]!.toNumber(), row[1]!.toNumber()] as const),
          t.toNumber(),
        );
        expect(floats[3]![0]![0]).toBeCloseTo(level3[0]![0]!.toNumber(), 12);
        expect(floats[3]![0]![1]).toBeCloseTo(level3[0]![1]!.toNumber(), 12);
      }),
      RUNS,
    );
  });
});
