// @vitest-environment happy-dom
/**
 * A prerendered page taken over in place (src/ui/kit/adoption.ts): the same building code run
 * once with stamps (the build) and once adopting their page (the browser) ends with the DOM a
 * plain build makes — keeping the page's nodes where they are right, and dropping what differs.
 */
import './standardsMode';
import { afterEach, describe, expect, it } from 'vitest';
import { adoptPage, beginScope, finishAdoption, stampElements } from '../../src/ui/kit/adoption';
import { appendChildren, clearChildren, h, setChildren } from '../../src/ui/kit/dom';
import { loadKatex } from '../../src/ui/kit/katexView';
import { appendTexText } from '../../src/ui/kit/texText';

/** A small scene: a title, prose with math, a list whose items depend on `n`. */
function build(n: number, title = 'Bezier curves'): HTMLElement {
  const list = h('ul', { class: 'items' });
  for (let i = 0; i < n; i++) appendChildren(list, h('li', { text: `item ${i}` }));
  const prose = appendTexText(h('p'), 'The curve $Q(t)$, then $T$; done.');
  return h('article', { class: 'scene', 'data-n': n }, h('h1', { text: title }), prose, list);
}

/** The page the build makes of `build(...)`, parsed into a fresh root. */
function prerendered(make: () => HTMLElement): HTMLElement {
  stampElements();
  const root = document.createElement('div');
  const scope = beginScope('s');
  root.append(make());
  finishAdoption(scope);
  const page = document.createElement('div');
  page.innerHTML = root.innerHTML;
  return page;
}

/** `make` run adopting `page`; returns the root and the page's nodes, to check which stayed. */
function adopt(page: HTMLElement, make: () => HTMLElement) {
  const root = document.createElement('div');
  root.replaceChildren(...page.childNodes);
  const before = [...root.querySelectorAll('*')];
  const texts = [...root.querySelectorAll('h1, li')].map((el) => el.firstChild);
  adoptPage(root);
  const scope = beginScope('s');
  setChildren(root, make());
  const report = finishAdoption(scope);
  return { root, before, texts, report };
}

const plain = (make: () => HTMLElement): string => {
  const root = document.createElement('div');
  root.append(make());
  return root.innerHTML;
};

afterEach(() => finishAdoption());

describe('adoption', () => {
  it('keeps every element and text of a page made by the same code, and the same formulas', async () => {
    await loadKatex();
    const page = prerendered(() => build(3));
    // ul, three li, p, its two formulas' spans, article, h1.
    expect(page.querySelectorAll('[data-h]').length).toBe(9);
    const { root, before, texts, report } = adopt(page, () => build(3));
    expect(root.innerHTML).toBe(plain(() => build(3)));
    expect(before.every((el) => root.contains(el))).toBe(true);
    expect(texts.every((t) => t && root.contains(t))).toBe(true);
    expect(report.dropped).toBe(0);
    expect(root.querySelector('[data-h]')).toBeNull();
  });

  it('ends with what the app builds when the state differs from the page', async () => {
    await loadKatex();
    const page = prerendered(() => build(3));
    const { root, report } = adopt(page, () => build(1, 'Hermite curves'));
    expect(root.innerHTML).toBe(plain(() => build(1, 'Hermite curves')));
    expect(report.dropped).toBeGreaterThan(0);
  });

  it('a list set anew, twice, holds only what the last setting placed', () => {
    const make = (items: string[]) => () => {
      const list = h('ol');
      setChildren(list, ...items.map((t) => h('li', { text: t })));
      clearChildren(list);
      setChildren(list, ...items.map((t) => h('li', { text: t })));
      return h('section', {}, list);
    };
    const page = prerendered(make(['a', 'b']));
    const { root } = adopt(page, make(['a', 'b']));
    expect(root.innerHTML).toBe(plain(make(['a', 'b'])));
  });

  it('an element built empty keeps what the page wrote into it, unless the app places its own', () => {
    const make = (placeOwn: boolean) => () => {
      const out = h('output');
      // What the app writes later (outside h()) is in the page: it is kept, not dropped.
      if (!adoptingNow()) out.textContent = '0.5';
      if (placeOwn) appendChildren(out, 'own');
      return h('div', {}, out);
    };
    let adoptingNow = (): boolean => false;
    const page = prerendered(make(false));
    adoptingNow = () => true;
    expect(adopt(page, make(false)).root.innerHTML).toBe('<div><output>0.5</output></div>');
    const again = prerendered(make(false));
    expect(adopt(again, make(true)).root.innerHTML).toBe('<div><output>own</output></div>');
  });
});

describe('adoption out of step', () => {
  it('finds its elements again when the browser makes one the build did not', async () => {
    await loadKatex();
    // At build time another part made an element between the scene's, kept elsewhere.
    const page = prerendered(() => {
      const scene = build(3);
      h('span', { class: 'elsewhere' });
      return h('div', {}, scene, h('p', { class: 'after', text: 'after' }));
    });
    // In the browser the scene makes one more element of its own first.
    const { root, before } = adopt(page, () => {
      const extra = h('em', { text: 'new' });
      const scene = build(3);
      h('span', { class: 'elsewhere' });
      const after = h('p', { class: 'after', text: 'after' });
      return h('div', {}, extra, scene, after);
    });
    expect(root.innerHTML).toBe(
      plain(() =>
        h('div', {}, h('em', { text: 'new' }), build(3), h('p', { class: 'after', text: 'after' })),
      ),
    );
    // Every element of the page is still the page's.
    expect(before.every((el) => root.contains(el))).toBe(true);
  });
});
