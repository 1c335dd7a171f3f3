/**
 * Stylesheets for figures inside a shadow root. In the embed builds, each
 * `import './x.css'` of a scene module is rewritten (vite.config.ts) into a
 * call here, so a scene's own styles reach the shadow roots it is mounted in;
 * in the app build nothing calls it and the document's stylesheet serves.
 */
const registered: string[] = [];
const listeners = new Set<() => void>();

export function addEmbedCss(css: string): void {
  registered.push(css);
  listeners.forEach((fn) => fn());
}

export function embedCssTexts(): readonly string[] {
  return registered;
}

/** Called when a stylesheet is registered after the first figure was styled (lazy modules). */
export function onEmbedCss(fn: () => void): () => void {
  listeners.add(fn);
  return () => listeners.delete(fn);
}
