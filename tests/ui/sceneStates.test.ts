/** The URL state and pure helpers of the spline, representations and bernstein scenes. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bernstein, naturalSpline } from '../../src/math';
import type { Vec2 } from '../../src/math';
import {
  bernsteinParams,
  maximumAt,
  maximumValue,
  parseBernsteinParams,
  sumAt,
} from '../../src/ui/scenes/bernstein/state';
import {
  explicitValues,
  implicitValue,
  parameterOf,
  parametricPoint,
  parseRepresentationsParams,
  representationsParams,
} from '../../src/ui/scenes/representations/circle';
import {
  DEFAULT_DUCKS,
  defaultSplineState,
  insertDuck,
  parseSplineParams,
  removeDuck,
  splineParams,
} from '../../src/ui/scenes/spline/ducks';
import { duckSides } from '../../src/ui/scenes/spline/readout';

const q = (s: string): URLSearchParams => new URLSearchParams(s);

describe('spline ducks', () => {
  it('round-trips through the URL', () => {
    const s = {
      ducks: [
        [0, 1],
        [2.5, -1],
        [4, 0.125],
      ] as Vec2[],
      selected: 1,
      comb: true,
    };
    const r = parseSplineParams(q(new URLSearchParams(splineParams(s)).toString()));
    expect(r.messages).toEqual([]);
    expect(r.value).toEqual(s);
  });
  it('refuses garbled ducks politely and keeps the default bench', () => {
    for (const bad of ['1,2', '1,2;x,3', '1,2;3', '1,2;3,4,5', `1,2;${'3,4;'.repeat(1000)}5,6`]) {
      const r = parseSplineParams(q(`p=${bad}`));
      expect(r.value.ducks, bad).toBe(DEFAULT_DUCKS);
      expect(r.messages).toHaveLength(1);
    }
    expect(parseSplineParams(q('duck=0')).messages).toHaveLength(1);
    expect(parseSplineParams(q('comb=maybe')).value.comb).toBe(false);
  });
  it('adds a duck on the strip and removes the chosen one', () => {
    const s = defaultSplineState();
    const pieces = naturalSpline(s.ducks);
    const { state, index } = insertDuck(s, pieces);
    expect(index).toBe(s.selected + 1);
    expect(state.ducks).toHaveLength(s.ducks.length + 1);
    // Halfway along the piece after the chosen duck, to display precision.
    const c = pieces[s.selected]!;
    const mid = [0, 1].map((j) => c[0]![j]! / 8 + c[1]![j]! / 4 + c[2]![j]! / 2 + c[3]![j]!);
    expect(state.ducks[index]![0]).toBeCloseTo(mid[0]!, 3);
    expect(state.ducks[index]![1]).toBeCloseTo(mid[1]!, 3);
    expect(removeDuck(state).ducks).toEqual(s.ducks);
  });
  it('reads equal Q, Q′, Q″ on both sides of every inner duck, and Q″ = 0 at the ends', () => {
    const ducks = fc.array(
      fc.tuple(fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 })),
      {
        minLength: 3,
        maxLength: 30,
      },
    );
    fc.assert(
      fc.property(ducks, (ds) => {
        const pieces = naturalSpline(ds as Vec2[]);
        for (let i = 1; i < ds.length - 1; i++) {
          const { left, right } = duckSides(pieces, i);
          for (let order = 0; order < 3; order++)
            for (let j = 0; j < 2; j++)
              expect(left![order]![j]!).toBeCloseTo(right![order]![j]!, 6);
        }
        expect(duckSides(pieces, 0).left).toBeUndefined();
        for (const v of duckSides(pieces, 0).right![2]!) expect(v).toBeCloseTo(0, 6);
        for (const v of duckSides(pieces, ds.length - 1).left![2]!) expect(v).toBeCloseTo(0, 6);
      }),
      { numRuns: 100 },
    );
  });
});

describe('one circle, three forms', () => {
  it('meets a vertical line twice inside, once at the edge, never outside', () => {
    expect(explicitValues(1)).toEqual([Math.sqrt(3), -Math.sqrt(3)]);
    expect(explicitValues(-2)).toEqual([0]);
    expect(explicitValues(2.5)).toEqual([]);
  });
  it('agrees with itself: explicit and parametric points satisfy the implicit equation', () => {
    fc.assert(
      fc.property(fc.double({ min: -2, max: 2, noNaN: true }), (c) => {
        for (const y of explicitValues(c)) expect(implicitValue(c, y)).toBeCloseTo(0, 9);
      }),
    );
    fc.assert(
      fc.property(fc.double({ min: 0, max: 6.28, noNaN: true }), (u) => {
        const p = parametricPoint(u);
        expect(implicitValue(p[0], p[1])).toBeCloseTo(0, 9);
        expect(parameterOf(p)).toBeCloseTo(u, 9);
      }),
    );
  });
  it('round-trips its URL state and refuses garbage politely', () => {
    const s = { c: -1.25, u: 2.5, probe: [0.5, -3] as Vec2, playing: false };
    expect(
      parseRepresentationsParams(q(new URLSearchParams(representationsParams(s)).toString())).value,
    ).toEqual(s);
    const r = parseRepresentationsParams(q('c=9&u=-1&probe=a,b'));
    expect(r.messages).toHaveLength(3);
    expect(r.value.c).toBe(1);
  });
});

describe('Bernstein scene helpers', () => {
  it('finds each maximum exactly at t = i/n', () => {
    expect(maximumValue(4, 1).toString()).toBe('27/64');
    expect(maximumValue(3, 1).toString()).toBe('4/9');
    expect(maximumValue(5, 0).toString()).toBe('1');
    expect(maximumAt(4, 2).toString()).toBe('1/2');
    for (let n = 1; n <= 16; n++) {
      for (let i = 0; i <= n; i++) {
        const peak = maximumValue(n, i).toNumber();
        expect(peak).toBeCloseTo(bernstein(n, i, i / n), 12);
        for (let k = 0; k <= 50; k++)
          expect(bernstein(n, i, k / 50)).toBeLessThanOrEqual(peak + 1e-12);
      }
    }
  });
  it('sums to one at every t', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 16 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (n, t) => {
          expect(sumAt(n, t)).toBeCloseTo(1, 12);
        },
      ),
    );
  });
  it('round-trips its URL state and refuses garbage politely', () => {
    const s = { n: 7, t: 0.62, focus: 2, hover: undefined, stacked: true };
    expect(
      parseBernsteinParams(q(new URLSearchParams(bernsteinParams(s)).toString())).value,
    ).toEqual(s);
    const r = parseBernsteinParams(q('n=0&t=2&i=9&stack=on'));
    expect(r.messages).toHaveLength(4);
    expect(r.value).toEqual({ n: 4, t: 0.3, focus: 1, hover: undefined, stacked: false });
  });
});
