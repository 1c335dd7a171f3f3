import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { curveParams, parseCurveParams, quote } from '../../src/ui/kit/urlState';

const parse = (q: string) => parseCurveParams(new URLSearchParams(q));

describe('parseCurveParams', () => {
  it('reads the contract of PRODUCT.md', () => {
    const r = parse('basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25');
    expect(r.messages).toEqual([]);
    expect(r.value).toEqual({
      basis: 'bezier',
      geometry: [
        [0, 0],
        [1, 3],
        [4, 3],
        [5, 0],
      ],
      t: 0.25,
    });
  });
  it('ignores each malformed part alone, with a message naming it', () => {
    const r = parse('basis=nope&g=1,2;3&t=7');
    expect(r.value).toEqual({});
    expect(r.messages).toHaveLength(3);
    expect(r.messages[0]).toContain('“nope”');
    expect(r.messages[1]).toContain('4 points');
    expect(r.messages[2]).toContain('0 to 1');
    const partial = parse('basis=hermite&g=NaN,1;2,3;4,5;6,7');
    expect(partial.value).toEqual({ basis: 'hermite' });
    expect(partial.messages[0]).toContain('point 1');
  });
  it('refuses empty, infinite and huge numbers', () => {
    expect(parse('t=').value.t).toBeUndefined();
    expect(parse('g=,;1,2;3,4;5,6').value.geometry).toBeUndefined();
    expect(parse('g=1e308,0;0,0;0,0;0,0').value.geometry).toBeUndefined();
    expect(parse('g=Infinity,0;0,0;0,0;0,0').value.geometry).toBeUndefined();
    expect(parse(`g=${'1'.repeat(10_000)}`).messages[0]).toContain('too long');
  });
  it('never throws and never returns a non-finite number, whatever the input', () => {
    fc.assert(
      fc.property(
        fc.string({ maxLength: 300 }),
        fc.string({ maxLength: 300 }),
        fc.string(),
        (g, t, b) => {
          const params = new URLSearchParams();
          params.set('g', g);
          params.set('t', t);
          params.set('basis', b);
          const r = parseCurveParams(params);
          for (const p of r.value.geometry ?? []) expect(p.every(Number.isFinite)).toBe(true);
          if (r.value.t !== undefined) expect(r.value.t >= 0 && r.value.t <= 1).toBe(true);
        },
      ),
      { numRuns: 1000 },
    );
  });
  it('round-trips through curveParams', () => {
    const g = [
      [0.125, -3],
      [1, 2],
      [3.5, 4],
      [-6, 0],
    ] as const;
    const back = parse(new URLSearchParams(curveParams('hermite', g, 0.3)).toString());
    expect(back.value).toEqual({ basis: 'hermite', geometry: g, t: 0.3 });
  });
});

describe('quote', () => {
  it('shortens and strips control characters', () => {
    expect(quote('abc')).toBe('“abc”');
    expect(quote('a\u0000b\nc')).toBe('“abc”');
    expect(quote('x'.repeat(40))).toBe(`“${'x'.repeat(24)}…”`);
  });
});
