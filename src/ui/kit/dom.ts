/** Small helpers to build DOM without innerHTML: user text is only ever textContent. */

import { claimElement, isAdoptedElement, placeChild, restartPlacing, stamp } from './adoption';

type Attrs = Record<string, string | number | boolean | undefined>;
type Child = Node | string | undefined | false;

/**
 * An element with these attributes and children. While a prerendered page is adopted
 * (kit/adoption.ts) it may be the page's own element, set to exactly what is asked here.
 */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Attrs = {},
  ...children: Child[]
): HTMLElementTagNameMap[K] {
  const cls = attrs.class;
  const adopted = claimElement(tag, typeof cls === 'string' ? cls : undefined) as
    HTMLElementTagNameMap[K] | undefined;
  const el = adopted ?? document.createElement(tag);
  if (adopted) adoptAttributes(adopted, attrs);
  else {
    for (const [key, value] of Object.entries(attrs)) {
      if (value === undefined || value === false) continue;
      if (key === 'class') el.className = String(value);
      else if (key === 'text') el.textContent = String(value);
      else el.setAttribute(key, value === true ? '' : String(value));
    }
    stamp(el);
  }
  appendChildren(el, ...children);
  return el;
}

/** The page's element given exactly `attrs`: what it has beyond them goes, the rest is kept if equal. */
function adoptAttributes(el: HTMLElement, attrs: Attrs): void {
  const wanted = new Map<string, string>();
  for (const [key, value] of Object.entries(attrs)) {
    if (value === undefined || value === false || key === 'text') continue;
    wanted.set(key, value === true ? '' : String(value));
  }
  for (const name of el.getAttributeNames()) if (!wanted.has(name)) el.removeAttribute(name);
  for (const [name, value] of wanted)
    if (el.getAttribute(name) !== value) el.setAttribute(name, value);
  const text = attrs.text;
  if (text !== undefined && text !== false && text !== '') appendChildren(el, String(text));
}

/**
 * `el.append(...children)`, but in an adopted element (kit/adoption.ts) a child already in its
 * place stays there (no new layout), and a string keeps the page's text node of that text.
 */
export function appendChildren(el: Element, ...children: Child[]): void {
  const adopted = isAdoptedElement(el);
  for (const child of children) {
    if (child === undefined || child === false) continue;
    if (adopted) placeChild(el, child);
    else el.append(child);
  }
}

/** `el.replaceChildren(...children)`; in an adopted element, the children placed as `appendChildren` does. */
export function setChildren(el: Element, ...children: Child[]): void {
  if (isAdoptedElement(el)) {
    restartPlacing(el);
    appendChildren(el, ...children);
  } else
    el.replaceChildren(
      ...children.filter((c): c is Node | string => c !== undefined && c !== false),
    );
}

/** `el.replaceChildren()`, before its children are appended anew (see `setChildren`). */
export function clearChildren(el: Element): void {
  if (isAdoptedElement(el)) restartPlacing(el);
  else el.replaceChildren();
}

/** Adds an event listener and returns the function that removes it. */
export function listen<K extends keyof HTMLElementEventMap>(
  target: HTMLElement | Document | Window | MediaQueryList,
  type: K | string,
  handler: (event: HTMLElementEventMap[K]) => void,
  options?: AddEventListenerOptions,
): () => void {
  const fn = handler as EventListener;
  target.addEventListener(type, fn, options);
  return () => target.removeEventListener(type, fn, options);
}

/** Collects clean-up functions so a part can release everything it holds at once. */
export class Disposer {
  private readonly tasks: (() => void)[] = [];
  add(task: () => void): void {
    this.tasks.push(task);
  }
  listen<K extends keyof HTMLElementEventMap>(
    target: HTMLElement | Document | Window | MediaQueryList,
    type: K | string,
    handler: (event: HTMLElementEventMap[K]) => void,
    options?: AddEventListenerOptions,
  ): void {
    this.tasks.push(listen(target, type, handler, options));
  }
  dispose(): void {
    while (this.tasks.length) this.tasks.pop()?.();
  }
}
