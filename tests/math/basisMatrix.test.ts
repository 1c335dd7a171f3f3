import { describe, expect, it } from 'vitest';
import {
  BASIS_IDS,
  basis,
  equalsExact,
  hermiteBasis,
  identityExact,
  isBasisId,
  multiplyExact,
  toNumbers,
} from '../../src/math';
import { tryToMutate, writable } from './support';

describe('the basis registry', () => {
  it('names the bases when asked for one it does not know (plain JavaScript, a typo)', () => {
    const loose = basis as (id: string) => unknown;
    expect(() => loose('hermit')).toThrow(
      'no basis "hermit": the bases are hermite, bezier, catmull-rom, bspline',
    );
    expect(() => loose('toString')).toThrow(RangeError);
  });

  it('lists the four bases in picker order and recognises their ids', () => {
    expect(BASIS_IDS).toEqual(['hermite', 'bezier', 'catmull-rom', 'bspline']);
    expect(BASIS_IDS.every(isBasisId)).toBe(true);
    expect(isBasisId('Hermite')).toBe(false);
    expect(isBasisId('')).toBe(false);
  });

  it('describes each basis the way the lecture and the URL name it', () => {
    expect(BASIS_IDS.map((id) => [basis(id).name, basis(id).symbol])).toEqual([
      ['Hermite', 'h'],
      ['Bezier', 'b'],
      ['Catmull-Rom', 'cr'],
      ['Uniform B-spline', 'bs'],
    ]);
    expect(basis('hermite').labels).toEqual(['P1', 'P4', 'R1', 'R4']);
    expect(basis('hermite').roles).toEqual(['point', 'point', 'tangent', 'tangent']);
    for (const id of ['bezier', 'catmull-rom', 'bspline'] as const) {
      expect(basis(id).labels).toEqual(['P1', 'P2', 'P3', 'P4']);
      expect(basis(id).roles).toEqual(['point', 'point', 'point', 'point']);
    }
  });

  it('keeps M exact and as numbers, and M = M_h · toHermite for every basis', () => {
    expect(equalsExact(basis('hermite').exact, hermiteBasis())).toBe(true);
    expect(equalsExact(basis('hermite').toHermite, identityExact(4))).toBe(true);
    for (const id of BASIS_IDS) {
      const b = basis(id);
      expect(b.id).toBe(id);
      expect(b.matrix).toEqual(toNumbers(b.exact));
      expect(equalsExact(multiplyExact(hermiteBasis(), b.toHermite), b.exact)).toBe(true);
    }
  });

  it('is memoised and frozen: no caller can change what the next one sees', () => {
    for (const id of BASIS_IDS) {
      const b = basis(id);
      expect(basis(id)).toBe(b);
      const before = b.matrix.map((row) => [...row]);
      tryToMutate(() => {
        (writable(b.matrix)[0] ?? [])[0] = 42;
      });
      tryToMutate(() => {
        (b.labels as unknown as string[])[0] = 'X';
      });
      tryToMutate(() => {
        (b as { name: string }).name = 'X';
      });
      expect(basis(id).matrix).toEqual(before);
      expect(Object.isFrozen(b)).toBe(true);
    }
    tryToMutate(() => {
      (BASIS_IDS as string[]).push('x');
    });
    expect(BASIS_IDS).toHaveLength(4);
  });
});
