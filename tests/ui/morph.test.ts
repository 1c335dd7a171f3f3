// @vitest-environment happy-dom
/**
 * A formula written into another in place (src/ui/kit/morph.ts, the basis switch of issue 20):
 * the result is the new formula exactly, the nodes both share stay where they are, and the
 * cached formula it was read from is left as it was.
 */
import './standardsMode';
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { KATEX_OPTIONS } from '../../src/ui/kit/katexView';
import { canMorph, morphNode } from '../../src/ui/kit/morph';

const typeset = (tex: string): Element => {
  const holder = document.createElement('span');
  katex.render(tex, holder, { ...KATEX_OPTIONS });
  return holder.firstElementChild!;
};

const BEZIER = String.raw`\begin{bmatrix}-1 & 3 & -3 & 1\\ 3 & -6 & 3 & 0\\ -3 & 3 & 0 & 0\\ 1 & 0 & 0 & 0\end{bmatrix}`;
const CATMULL_ROM = String.raw`\begin{bmatrix}-\frac{1}{2} & \frac{3}{2} & -\frac{3}{2} & \frac{1}{2}\\ 1 & -\frac{5}{2} & 2 & -\frac{1}{2}\\ -\frac{1}{2} & 0 & \frac{1}{2} & 0\\ 0 & 1 & 0 & 0\end{bmatrix}`;
const HERMITE = String.raw`\begin{bmatrix}2 & -2 & 1 & 1\\ -3 & 3 & -2 & -1\\ 0 & 0 & 1 & 0\\ 1 & 0 & 0 & 0\end{bmatrix}`;

describe('morphNode', () => {
  it.each([
    ['Bezier', 'Catmull–Rom', BEZIER, CATMULL_ROM],
    ['Catmull–Rom', 'Bezier', CATMULL_ROM, BEZIER],
    ['Bezier', 'Hermite', BEZIER, HERMITE],
    [
      'a label',
      'another',
      String.raw`\mathbf{M}_b`,
      String.raw`\mathbf{G}_h = \begin{bmatrix}P_1\\ R_4\end{bmatrix}`,
    ],
  ])(
    'turns %s into %s: equal to the fresh typeset, the cached one untouched',
    (_a, _b, from, to) => {
      const host = document.createElement('span');
      host.append(typeset(from));
      const next = typeset(to);
      const before = next.cloneNode(true);
      const shown = host.firstChild!;
      expect(canMorph(shown, next)).toBe(true);
      morphNode(shown, next);
      expect(host.firstChild).toBe(shown);
      expect(host.childNodes.length).toBe(1);
      expect(shown.isEqualNode(typeset(to))).toBe(true);
      expect(next.isEqualNode(before)).toBe(true);
    },
  );

  it('keeps the nodes the two formulas share and puts in only what differs', () => {
    const host = document.createElement('span');
    host.append(typeset(BEZIER));
    const old = new Set(host.querySelectorAll('*'));
    morphNode(host.firstChild!, typeset(HERMITE));
    const now = [...host.querySelectorAll('*')];
    const kept = now.filter((el) => old.has(el)).length;
    // Two integer matrices of one shape: the same boxes, their digits rewritten, and a cell
    // whose sign comes or goes made anew.
    expect(kept / now.length).toBeGreaterThan(0.9);
    expect(host.querySelector('annotation')?.textContent).toBe(HERMITE);
  });

  it('replaces an element whose classes differ rather than rewrite them', () => {
    const a = document.createElement('span');
    a.className = 'mord';
    const b = document.createElement('span');
    b.className = 'mfrac';
    expect(canMorph(a, b)).toBe(false);
    expect(canMorph(document.createTextNode('1'), document.createTextNode('2'))).toBe(true);
    expect(
      canMorph(a, document.createElementNS('http://www.w3.org/1998/Math/MathML', 'span')),
    ).toBe(false);
  });
});
