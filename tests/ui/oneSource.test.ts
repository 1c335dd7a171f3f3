/**
 * One rule for one idea (issue 16, items 3 and 4), read off the sources: TeX is built in
 * src/tex, a point is written by formatPoint, the slide's mistaken row is written once.
 */
import { readFileSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';

const SRC = path.resolve(__dirname, '../../src');

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const file = path.join(dir, name);
    if (statSync(file).isDirectory()) return sources(file);
    return file.endsWith('.ts') ? [file] : [];
  });
}

/** Files under `dir` (relative to src/) whose text matches `pattern`, as paths relative to src/. */
function matching(dir: string, pattern: RegExp, except: readonly string[] = []): string[] {
  return sources(path.join(SRC, dir))
    .map((file) => path.relative(SRC, file))
    .filter((rel) => !except.includes(rel))
    .filter((rel) => pattern.test(readFileSync(path.join(SRC, rel), 'utf8')));
}

describe('TeX is built in src/tex, from math values', () => {
  it('the page imports no TeX primitives (bmatrix, colorTex) but in the KaTeX view', () => {
    const primitives = /from '[./]*tex\/matrixTex'/;
    expect(matching('ui', primitives, ['ui/kit/katexView.ts'])).toEqual([]);
    expect(matching('embed', primitives)).toEqual([]);
  });

  it('the page writes no TeX environment of its own', () => {
    expect(matching('ui', /\\\\begin\{/)).toEqual([]);
    expect(matching('embed', /\\\\begin\{/)).toEqual([]);
  });
});

describe('the TeX export is built from state', () => {
  it('nothing reads typeset TeX back from the page (KaTeX’s MathML annotation)', () => {
    // Writing it (to keep it true after a cell is updated in place) is the KaTeX view's job.
    // The typeset cache reads it only to key a prerendered page's formulas by their source
    // (the same TeX then typesets to a copy); it gives no TeX to anyone.
    const readsAnnotation = /annotation\b[^\n;]*\.textContent(?!\s*=[^=])/;
    expect(matching('.', readsAnnotation, ['ui/kit/texCache.ts'])).toEqual([]);
  });
});

describe('one point formatter', () => {
  it('no place writes "(x, y)" from a point’s coordinates but formatPoint', () => {
    const inline = /\(\$\{[^}]*\[0\][^}]*\},(\\\\,)? ?\$\{[^}]*\[1\][^}]*\}\)/;
    expect(matching('.', inline)).toEqual([]);
  });
});

describe("the slide's row for Q'(0) (ERRATA 1) and the constraint matrix", () => {
  it('is written once, in src/math/slideErrata.ts', () => {
    // The same four numbers mean other things elsewhere (which rows shape a segment's end).
    const slideRow = /\[0, 0, 1, 1\][^]*slide|slide[^]*\[0, 0, 1, 1\]/i;
    expect(matching('.', slideRow)).toEqual(['math/slideErrata.ts']);
  });

  it('comes with a Hermite constraint matrix that is derived, never typed (nor the contents preview’s)', () => {
    const typedA = /\[0, 0, 0, 1\],\s*\[1, 1, 1, 1\],/;
    expect(matching('.', typedA)).toEqual([]);
  });
});
