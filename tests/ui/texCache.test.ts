// @vitest-environment happy-dom
/**
 * The typeset cache and KaTeX's lazy arrival (src/ui/kit/texCache.ts, katexView.ts): formulas
 * from a prerendered page are found again by their TeX, copies are independent, and a formula
 * asked for before KaTeX has arrived waits for it (readiness waits with it).
 */
import './standardsMode';
import katex from 'katex';
import { beforeEach, describe, expect, it } from 'vitest';
import { KATEX_OPTIONS, loadKatex, renderTex, whenTexSettled } from '../../src/ui/kit/katexView';
import { appendTexText } from '../../src/ui/kit/texText';
import {
  cachedTypeset,
  clearTypesets,
  harvestTypesets,
  rememberTypeset,
} from '../../src/ui/kit/texCache';

/** A page as the build prerenders it: KaTeX's output in its containers. */
function page(parts: readonly { tex: string; display?: boolean; after?: string }[]): HTMLElement {
  const root = document.createElement('div');
  for (const { tex, display = false, after = '' } of parts) {
    const holder = document.createElement('span');
    katex.render(tex, holder, { ...KATEX_OPTIONS, displayMode: display });
    if (after) holder.append(after);
    root.append(holder);
  }
  return root;
}

const sourceOf = (el: Element | undefined): string | null | undefined =>
  el?.querySelector('annotation')?.textContent;

beforeEach(() => clearTypesets());

describe('harvestTypesets', () => {
  it('finds every formula of a page under its TeX, inline and display apart', () => {
    const root = page([
      { tex: String.raw`\mathbf{Q}(t) = \mathbf{T}\,\mathbf{M}\,\mathbf{G}`, after: ';' },
      { tex: String.raw`\begin{bmatrix}1 & -2\\ 3 & 0.5\end{bmatrix}`, display: true },
    ]);
    expect(harvestTypesets(root)).toBe(2);
    const inline = cachedTypeset(
      String.raw`\mathbf{Q}(t) = \mathbf{T}\,\mathbf{M}\,\mathbf{G}`,
      false,
    );
    expect(inline?.className).toBe('katex');
    // The punctuation glued after a formula (texText.ts) is not part of it.
    expect(inline?.textContent).not.toContain(';');
    const display = cachedTypeset(String.raw`\begin{bmatrix}1 & -2\\ 3 & 0.5\end{bmatrix}`, true);
    expect(display?.className).toBe('katex-display');
    expect(sourceOf(display)).toBe(String.raw`\begin{bmatrix}1 & -2\\ 3 & 0.5\end{bmatrix}`);
    expect(cachedTypeset(String.raw`\begin{bmatrix}1 & -2\\ 3 & 0.5\end{bmatrix}`, false)).toBe(
      undefined,
    );
  });

  it('hands out copies: writing into one (a live cell) leaves the next as typeset', () => {
    harvestTypesets(page([{ tex: 'x = 1.5' }]));
    const first = cachedTypeset('x = 1.5', false)!;
    for (const mn of first.querySelectorAll('mn')) mn.textContent = '99';
    expect(cachedTypeset('x = 1.5', false)?.querySelector('mn')?.textContent).toBe('1.5');
  });

  it('keeps the most recently used 800 and forgets the oldest first', () => {
    const node = page([{ tex: 'a' }]).querySelector('.katex')!;
    for (let i = 0; i < 800; i++) rememberTypeset(`t${i}`, false, node);
    expect(cachedTypeset('t0', false)).toBeDefined(); // used again: now the newest
    rememberTypeset('t800', false, node);
    expect(cachedTypeset('t1', false)).toBeUndefined();
    expect(cachedTypeset('t0', false)).toBeDefined();
    expect(cachedTypeset('t800', false)).toBeDefined();
  });
});

describe('renderTex', () => {
  it('copies a cached formula once, and moves one from another document into the page', () => {
    const tex = String.raw`\frac{1}{6}`;
    harvestTypesets(page([{ tex }]));
    const copies = { clone: 0, imported: 0 };
    const { cloneNode } = Node.prototype;
    const { importNode } = Document.prototype;
    // Copies of whole formulas: the DOM's own copy of each child inside one is not counted.
    let depth = 0;
    Node.prototype.cloneNode = function (this: Node, deep?: boolean) {
      if (depth === 0) copies.clone++;
      depth++;
      try {
        return cloneNode.call(this, deep);
      } finally {
        depth--;
      }
    };
    Document.prototype.importNode = function <T extends Node>(this: Document, n: T, d?: boolean) {
      copies.imported++;
      return importNode.call(this, n, d) as T;
    };
    try {
      const el = document.createElement('span');
      renderTex(el, tex);
      expect(copies).toEqual({ clone: 1, imported: 0 });
      expect(sourceOf(el)).toBe(tex);
    } finally {
      Node.prototype.cloneNode = cloneNode;
      Document.prototype.importNode = importNode;
    }
    // A page parsed apart (the prerendered one) hands its formulas over into this document.
    clearTypesets();
    const other = document.implementation.createHTMLDocument('prerendered');
    const holder = other.createElement('span');
    katex.render(tex, holder, KATEX_OPTIONS);
    other.body.append(holder);
    harvestTypesets(other.body);
    const el = document.createElement('span');
    renderTex(el, tex);
    expect(el.firstElementChild?.ownerDocument).toBe(document);
    expect(sourceOf(el)).toBe(tex);
  });

  it('puts a cached formula in place at once, KaTeX or not', () => {
    harvestTypesets(page([{ tex: String.raw`\frac{1}{2}` }]));
    const el = document.createElement('span');
    let done = 0;
    renderTex(el, String.raw`\frac{1}{2}`, false, () => done++);
    expect(done).toBe(1);
    expect(sourceOf(el.querySelector('.katex')!)).toBe(String.raw`\frac{1}{2}`);
  });

  it('makes a formula it has never seen wait for KaTeX, and shows the latest TeX asked for', async () => {
    const el = document.createElement('span');
    let done = 0;
    renderTex(el, 'y = 2', false, () => done++);
    renderTex(el, 'y = 3', false, () => done++);
    // Prose glues punctuation to a formula (kit/texText.ts): what came after it while it
    // waited stays after it.
    const glued = appendTexText(document.createElement('p'), 'Then $x$, and so on.');
    await whenTexSettled();
    await loadKatex();
    expect(sourceOf(el.querySelector('.katex')!)).toBe('y = 3');
    expect(done).toBe(1);
    expect(glued.querySelector('.inline-math')?.lastChild?.textContent).toBe(',');
    expect(sourceOf(glued.querySelector('.katex')!)).toBe('x');
    // Once typeset, it is cached: the same TeX again is a copy.
    expect(cachedTypeset('y = 3', false)).toBeDefined();
  });

  it('says it is settled only when nothing waits', async () => {
    await loadKatex();
    await expect(whenTexSettled()).resolves.toBeUndefined();
  });
});
