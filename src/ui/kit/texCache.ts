/**
 * Typeset TeX kept as DOM, keyed by its source: what KaTeX (or the build's prerendered page)
 * made once is cloned, not typeset again. A scene that arrives prerendered (issue 20) fills it
 * from the page before it mounts, so its first render typesets nothing, and KaTeX itself can
 * wait. Nodes, not HTML strings: nothing here turns a string into markup.
 */

/** Enough for every scene's TeX and a few bases' worth; a drag's passing values age out. */
const MAX_ENTRIES = 800;

const entries = new Map<string, Element>();

const keyOf = (tex: string, displayMode: boolean): string =>
  `${displayMode ? 'display' : 'inline'}\n${tex}`;

/** Whether `tex` is in the cache (without counting as a use). */
export function hasTypeset(tex: string, displayMode: boolean): boolean {
  return entries.has(keyOf(tex, displayMode));
}

/** A fresh copy of what `tex` typeset to, or undefined when it never was. */
export function cachedTypeset(tex: string, displayMode: boolean): Element | undefined {
  const key = keyOf(tex, displayMode);
  const hit = entries.get(key);
  if (!hit) return undefined;
  // Most recently used last, so the oldest goes first when the cache is full.
  entries.delete(key);
  entries.set(key, hit);
  return hit.cloneNode(true) as Element;
}

/**
 * What `tex` typeset to, itself (never to be written into or put on a page: copy what is
 * needed of it), or undefined when it never was.
 */
export function peekTypeset(tex: string, displayMode: boolean): Element | undefined {
  const key = keyOf(tex, displayMode);
  const hit = entries.get(key);
  if (hit) {
    entries.delete(key);
    entries.set(key, hit);
  }
  return hit;
}

/** Keeps a copy of `typeset` (KaTeX's one root node for `tex`) before anyone writes into it. */
export function rememberTypeset(tex: string, displayMode: boolean, typeset: Element): void {
  const key = keyOf(tex, displayMode);
  entries.delete(key);
  entries.set(key, typeset.cloneNode(true) as Element);
  if (entries.size > MAX_ENTRIES) entries.delete(entries.keys().next().value!);
}

/**
 * Every typeset formula under `root`, remembered under the TeX its MathML annotation records
 * (KaTeX writes the source there verbatim). Returns how many were found.
 */
export function harvestTypesets(root: ParentNode): number {
  let found = 0;
  for (const katex of root.querySelectorAll('.katex')) {
    const tex = typesetSource(katex);
    if (tex === undefined) continue;
    const display = katex.parentElement?.classList.contains('katex-display') ?? false;
    rememberTypeset(tex, display, display ? katex.parentElement! : katex);
    found++;
  }
  return found;
}

/**
 * The TeX a formula KaTeX typeset (`.katex`) was typeset from, as its MathML annotation records
 * it — the one place that reads it back, to find typesets again (never to export TeX: that is
 * built from state).
 */
export function typesetSource(katex: Element): string | undefined {
  return katex.querySelector(':scope > .katex-mathml annotation')?.textContent ?? undefined;
}

/** Forgets everything (tests). */
export function clearTypesets(): void {
  entries.clear();
}
