/**
 * The lab's state in 3D (scenes/lab/labState.ts, labUrl.ts): every URL without dim=3 reads as
 * the 2D lab read it (a property over any query of the 2D keys), dim=3 round-trips G's three
 * columns, and a basis switch converts all three so the curve stays put in space.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { BasisId } from '../../src/math';
import { BASIS_IDS, basis, coefficients, evaluate } from '../../src/math';
import { parseCurveScene } from '../../src/ui/parts/curveScene';
import { curveParams } from '../../src/ui/kit/urlState';
import { FLAT, labGeometry3, withLabBasis } from '../../src/ui/scenes/lab/labState';
import { labParams, parseLabParams } from '../../src/ui/scenes/lab/labUrl';

const parse = (q: string) => parseLabParams(new URLSearchParams(q));
const num = fc.double({ min: -50, max: 50, noNaN: true }).map((x) => Math.round(x * 1000) / 1000);
const row3 = fc.tuple(num, num, num);

describe('the lab in 3D: its state and URL', () => {
  it('reads any URL without dim=3 exactly as the 2D lab did, and writes it back unchanged', () => {
    const part = fc.oneof(fc.constant(''), fc.string({ maxLength: 12 }), num.map(String));
    fc.assert(
      fc.property(
        fc.record({
          basis: fc.oneof(fc.constantFrom(...BASIS_IDS), fc.string({ maxLength: 6 })),
          g: fc.oneof(
            fc
              .array(fc.tuple(num, num), { minLength: 4, maxLength: 4 })
              .map((rows) => rows.map((r) => r.join(',')).join(';')),
            part,
          ),
          t: part,
          dim: fc.constantFrom(undefined, '2'),
        }),
        (q) => {
          const params = new URLSearchParams();
          for (const [k, v] of Object.entries(q)) if (v !== undefined) params.set(k, v);
          const plane = parseCurveScene('lab', params);
          const lab = parseLabParams(params);
          expect(lab.messages).toEqual(plane.messages);
          expect(lab.value).toEqual({ ...plane.value, dim: 2, z: FLAT });
          expect(labParams(lab.value)).toEqual(
            curveParams(plane.value.basis, plane.value.geometry, plane.value.t),
          );
        },
      ),
      { numRuns: 300 },
    );
  });

  it('round-trips dim=3 with g=x,y,z;… and reads x,y rows there as lifted to z = 0', () => {
    const r = parse('dim=3&basis=hermite&g=0,0,1;4,0,2;3,6,0;3,-6,-1&t=0.25');
    expect(r.messages).toEqual([]);
    expect(r.value.dim).toBe(3);
    expect(labGeometry3(r.value)).toEqual([
      [0, 0, 1],
      [4, 0, 2],
      [3, 6, 0],
      [3, -6, -1],
    ]);
    expect(labParams(r.value)).toEqual({
      basis: 'hermite',
      g: '0,0,1;4,0,2;3,6,0;3,-6,-1',
      t: '0.25',
      dim: '3',
    });
    expect(labGeometry3(parse('dim=3&g=0,0;1,3;5,4;6,1').value)).toEqual([
      [0, 0, 0],
      [1, 3, 0],
      [5, 4, 0],
      [6, 1, 0],
    ]);
  });

  it('refuses a bad dim or a bad 3D g politely, naming it, and keeps the rest', () => {
    const bad = parse('dim=4&t=0.5');
    expect(bad.value.dim).toBe(2);
    expect(bad.value.t).toBe(0.5);
    expect(bad.messages).toEqual([
      'dim=“4” was ignored: the lab shows the curve in 2 or 3 dimensions.',
    ]);
    const g = parse('dim=3&g=0,0,0;1,2;3,4,5;6,7,8&t=0.5');
    expect(g.value.dim).toBe(3);
    expect(g.value.t).toBe(0.5);
    expect(g.messages).toEqual([
      'The geometry g=“0,0,0;1,2;3,4,5;6,7,8” was ignored: point 2 needs three numbers, x,y,z.',
    ]);
  });

  it('keeps the curve in space across every basis switch (Q(t) the same at five t)', () => {
    fc.assert(
      fc.property(
        fc.array(row3, { minLength: 4, maxLength: 4 }),
        fc.constantFrom(...BASIS_IDS),
        fc.constantFrom(...BASIS_IDS),
        (rows, from, to) => {
          const g = rows.map((r) => r.join(',')).join(';');
          const s = parse(`dim=3&basis=${from}&g=${g}`).value;
          const next = withLabBasis(s, to as BasisId);
          const c0 = coefficients(basis(from).matrix, labGeometry3(s) as never);
          const c1 = coefficients(basis(to).matrix, labGeometry3(next) as never);
          for (const t of [0, 0.25, 0.5, 0.75, 1]) {
            const [a, b] = [evaluate(c0, t), evaluate(c1, t)];
            a.forEach((v, j) => expect(b[j]).toBeCloseTo(v, 6));
          }
          expect(next.geometry.map((p) => p.length)).toEqual([2, 2, 2, 2]);
        },
      ),
      { numRuns: 200 },
    );
  });
});
