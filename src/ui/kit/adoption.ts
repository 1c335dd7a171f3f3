/**
 * A prerendered scene taken over in place (issue 20): the build's page of a scene
 * (scripts/prerender-scenes.mjs) is shown in the scene host before the scene's code has come
 * (ui/shell/prerendered.ts), and the scene's own code then *adopts* its elements instead of
 * building a second copy, so the browser lays the scene out once. A copy laid out beside the
 * page (or after it) was measured: twice the style and layout of ~1,500 elements, and a later
 * first render than no page at all.
 *
 * It works because the page was made by the same code: at build time every element `h()` makes
 * in a numbered scope (the first scene, from its mount until it is ready) carries its number
 * (`data-h="s17"`); in the browser the n-th `h()` of that scope takes the page's element n if it
 * has the same tag, sets exactly the attributes asked for, and keeps the children the caller
 * places where they already are. What the page held that the app did not place again (another
 * state's text, a control it no longer builds) goes when the adoption ends. So the result is
 * the DOM the app would have built, whatever differs (e2e/adoption.spec.ts compares the two).
 *
 * Only `h()`, `appendChildren` and `renderTex` know about it; any other DOM write on an adopted
 * element still does what it says (at the cost of laying that part out again).
 */

import { typesetSource } from './texCache';

/** What a page's element is numbered by: the scope's letter and its place in the scope. */
const STAMP = 'data-h';

type Mode = 'off' | 'stamp' | 'adopt';

/** A numbered scope: its letter and the number of its next element. */
export interface Scope {
  readonly letter: string;
  next: number;
}

let mode: Mode = 'off';
/** The scope `h()` counts in now; none outside scopes (nothing is numbered or adopted then). */
let scope: Scope | undefined;
/** The page's numbered elements not adopted yet (adopt mode). */
let unclaimed = new Map<string, Element>();
/** Each adopted element → the children the page gave it (what may have to go at the end). */
let originals = new Map<Element, readonly ChildNode[]>();
/** Adopted elements → the last child placed in them (null: none yet). */
let cursors = new Map<Element, ChildNode | null>();
/** Children of the page kept where they are (placed, or kept typeset). */
let kept = new WeakSet<Node>();
/** Children an element's new setting did not place again: they go, adopted or not. */
let released = new WeakSet<Node>();

/** Build time: number the elements of every scope (the prerender calls it once). */
export function stampElements(): void {
  mode = 'stamp';
}

/**
 * The browser: `root` holds a prerendered page now; the scopes that follow take over its
 * elements until `finishAdoption`.
 */
export function adoptPage(root: Element): void {
  mode = 'adopt';
  unclaimed = new Map();
  for (const el of root.querySelectorAll(`[${STAMP}]`)) unclaimed.set(el.getAttribute(STAMP)!, el);
  originals = new Map();
  cursors = new Map();
  kept = new WeakSet();
  released = new WeakSet();
  track(root);
  cursors.set(root, null);
}

/** Whether a page is being adopted now. */
export function adopting(): boolean {
  return mode === 'adopt';
}

/**
 * Opens a numbered scope (`letter`: one per kind of scope, the same at build time and in the
 * browser): the first scene, from its mount past its first frame until it is ready.
 * `finishAdoption` closes it. Outside stamp and adopt mode there is none.
 */
export function beginScope(letter: string): Scope | undefined {
  if (mode === 'off') return undefined;
  scope = { letter, next: 0 };
  return scope;
}

/** Counts in what was adopted when it ended. */
export interface AdoptionReport {
  readonly adopted: number;
  /** Nodes of the page removed because the app did not place them again. */
  readonly dropped: number;
}

/**
 * Closes `opened` (if it is still the scope) and ends the adoption: the page's children that
 * nobody placed again go.
 */
export function finishAdoption(opened?: Scope): AdoptionReport {
  if (opened && scope === opened) scope = undefined;
  if (mode !== 'adopt') return { adopted: 0, dropped: 0 };
  let dropped = 0;
  for (const [parent, children] of originals) {
    // An element nobody placed children in keeps the page's: the app either left them (they are
    // what it wrote at build time) or wrote its own over them (then they are gone already).
    if (!cursors.has(parent)) continue;
    for (const child of children) {
      if (child.parentNode !== parent || kept.has(child)) continue;
      // An adopted element left where the page had it is the app's to place later, unless a
      // new setting of its parent's children left it out.
      if (isAdopted(child) && !released.has(child)) continue;
      child.remove();
      dropped++;
    }
  }
  const report = { adopted: originals.size, dropped };
  mode = 'off';
  unclaimed = new Map();
  originals = new Map();
  cursors = new Map();
  return report;
}

function track(el: Element): void {
  originals.set(el, [...el.childNodes]);
}

const isAdopted = (node: Node): boolean => node instanceof Element && originals.has(node);

/** Whether `el` is one of the page's elements the app took over (so: place, don't append). */
export function isAdoptedElement(el: Element): boolean {
  return mode === 'adopt' && originals.has(el);
}

/** How far from its number `h()` looks for its element when that one does not fit. */
const NEAR = 16;

/** Whether the page's element `el` can be what `h(tag, { class: cls })` makes. */
function fits(el: Element, tag: string, cls: string | undefined): el is HTMLElement {
  if (el.localName !== tag || !(el instanceof HTMLElement)) return false;
  return (cls ?? '').split(/\s+/).every((token) => !token || el.classList.contains(token));
}

/**
 * `h()`'s next element of the scope: the page's element of that number, if it is one of `tag`
 * with the classes asked for (adopt mode); undefined means make a new one. In stamp mode the
 * new one is numbered by `stamp`.
 *
 * Each call takes the next number, as at build time. The browser's order can differ a little
 * from the build's (callbacks of the first frame under load), so a call whose element is there
 * but does not fit takes the nearest one not yet taken that has exactly its tag and classes, a
 * few numbers before or after; the numbering goes on from there, back in step.
 */
export function claimElement(tag: string, cls?: string): HTMLElement | undefined {
  if (mode !== 'adopt' || !scope) return undefined;
  const { letter } = scope;
  const at = scope.next++;
  const here = unclaimed.get(`${letter}${at}`);
  if (here && fits(here, tag, cls)) return claim(letter, at);
  // No element of that number: the build made one there and did not keep it (a part built
  // again in the first frame), or put it elsewhere in the page: a new one, in step.
  if (!here) return undefined;
  for (let d = 1; d <= NEAR; d++) {
    for (const k of [at + d, at - d]) {
      const el = unclaimed.get(`${letter}${k}`);
      if (!el || el.localName !== tag || (el.getAttribute('class') ?? '') !== (cls ?? '')) continue;
      scope.next = k + 1;
      return claim(letter, k);
    }
  }
  return undefined;
}

function claim(letter: string, n: number): HTMLElement {
  const key = `${letter}${n}`;
  const el = unclaimed.get(key) as HTMLElement;
  unclaimed.delete(key);
  el.removeAttribute(STAMP);
  track(el);
  return el;
}

/** Runs `make` outside the scope: what it builds is not numbered (build) or adopted (browser). */
export function outsideScope<T>(make: () => T): T {
  const inner = scope;
  scope = undefined;
  try {
    return make();
  } finally {
    scope = inner;
  }
}

/** Numbers a new element of the scope (stamp mode). */
export function stamp(el: Element): void {
  if (mode !== 'stamp' || !scope) return;
  el.setAttribute(STAMP, `${scope.letter}${scope.next++}`);
}

/**
 * Places `child` after the last child placed in the adopted `parent`: where it already is when
 * nothing but the page's unplaced nodes lie between (they go at the end), else moved there. A
 * string keeps the page's text node of the same text in that place.
 */
export function placeChild(parent: Element, child: Node | string): void {
  const last = cursors.get(parent) ?? null;
  const next = last ? last.nextSibling : parent.firstChild;
  if (typeof child === 'string') {
    const text = next && next.nodeType === Node.TEXT_NODE ? (next as Text) : undefined;
    const node =
      text && text.data === child && !kept.has(text)
        ? text
        : parent.ownerDocument.createTextNode(child);
    if (node !== text) parent.insertBefore(node, next);
    kept.add(node);
    cursors.set(parent, node);
    return;
  }
  if (child.parentNode !== parent || !onlyLeftoversBefore(next, child))
    parent.insertBefore(child, next);
  kept.add(child);
  cursors.set(parent, child as ChildNode);
}

/** Whether only the page's nodes that nobody placed lie from `from` up to `to`. */
function onlyLeftoversBefore(from: ChildNode | null, to: Node): boolean {
  for (let n = from; n; n = n.nextSibling) {
    if (n === to) return true;
    if (kept.has(n) || isAdopted(n)) return false;
  }
  return false;
}

/**
 * `renderTex` into an adopted element: when its first child is already `tex` typeset (the
 * page's formula, by the TeX its MathML annotation records), it is kept and nothing is typeset.
 */
export function keepTypeset(element: Element, tex: string, displayMode: boolean): boolean {
  if (!isAdoptedElement(element) || cursors.get(element)) return false;
  const first = element.firstElementChild;
  if (!first || first !== element.firstChild) return false;
  const katex = displayMode
    ? first.classList.contains('katex-display') && first.firstElementChild
    : first.classList.contains('katex') && first;
  if (!katex) return false;
  if (typesetSource(katex) !== tex) return false;
  kept.add(first);
  cursors.set(element, first);
  return true;
}

/** After a write that set all of an adopted element's children (a fresh typeset): they stay. */
export function placedAll(element: Element): void {
  if (!isAdoptedElement(element)) return;
  for (const child of element.childNodes) kept.add(child);
  cursors.set(element, element.lastChild);
}

/**
 * The adopted `element`'s children are about to be set anew (`setChildren`): whatever it holds
 * now goes at the end unless it is placed again.
 */
export function restartPlacing(element: Element): void {
  const before = originals.get(element) ?? [];
  const now = [...element.childNodes];
  for (const child of now) {
    kept.delete(child);
    released.add(child);
  }
  originals.set(element, [...new Set([...before, ...now])]);
  cursors.set(element, null);
}
