/** Small helpers to build DOM without innerHTML: user text is only ever textContent. */

type Attrs = Record<string, string | number | boolean | undefined>;

export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Attrs = {},
  ...children: (Node | string | undefined | false)[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (value === undefined || value === false) continue;
    if (key === 'class') el.className = String(value);
    else if (key === 'text') el.textContent = String(value);
    else el.setAttribute(key, value === true ? '' : String(value));
  }
  for (const child of children) {
    if (child === undefined || child === false) continue;
    el.append(child);
  }
  return el;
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
