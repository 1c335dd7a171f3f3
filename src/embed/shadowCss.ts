/**
 * The app's stylesheet, rewritten to work inside a figure's shadow root, where
 * there is no `:root` or `<html>` of ours and the viewport is the host page's:
 *
 * - `:root` (and `html, body`) become `.cf-root`, the figure's own root element,
 *   so `:root.dark` / `:root.projector` become classes the figure sets on itself;
 * - `rem` becomes the figure's own root size (`--cf-rem`), not the host page's;
 * - width media queries become container queries on the figure (`cf-figure`),
 *   because a figure in a narrow column must stack even on a wide screen;
 * - `vh` becomes a fixed virtual viewport height (`--cf-vh`) and `vw` the
 *   figure's width (`cqw`): an iframe sized to its content would otherwise feed
 *   its own height back into the layout.
 *
 * Pure string work, so it is tested in Node (tests/embed/shadowCss.test.ts).
 */
export function toShadowCss(css: string): string {
  return (
    css
      .replace(/(^|[\s,}])html\s*,\s*body(?=\s*[{,])/g, '$1.cf-root')
      .replace(/:root\b/g, '.cf-root')
      .replace(
        /@media\s*\(\s*(max|min)-width\s*:\s*([\d.]+)px\s*\)/g,
        '@container cf-figure ($1-width: $2px)',
      )
      // A number directly followed by the unit; never inside an identifier (e.g. "2rem" only).
      .replace(/(^|[^\w.-])(-?\d*\.?\d+)rem\b/g, '$1calc($2 * var(--cf-rem, 15px))')
      .replace(/(^|[^\w.-])(-?\d*\.?\d+)vh\b/g, '$1calc($2 * var(--cf-vh, 8px))')
      .replace(/(^|[^\w.-])(-?\d*\.?\d+)vw\b/g, '$1$2cqw')
  );
}

/** KaTeX's stylesheet without its `@font-face` rules (they are registered on the document instead). */
export function withoutFontFaces(css: string): string {
  return css.replace(/@font-face\s*\{[^}]*\}/g, '');
}

export interface FontFaceRule {
  readonly family: string;
  readonly style: string;
  readonly weight: string;
  /** The woff2 file's name, e.g. `KaTeX_Main-Regular.woff2`. */
  readonly file: string;
}

/** The woff2 face of each `@font-face` rule in KaTeX's stylesheet. */
export function fontFaceRules(css: string): FontFaceRule[] {
  const out: FontFaceRule[] = [];
  for (const match of css.matchAll(/@font-face\s*\{([^}]*)\}/g)) {
    const body = match[1] ?? '';
    const prop = (name: string): string | undefined =>
      new RegExp(`(?:^|;)\\s*${name}\\s*:\\s*([^;]+)`).exec(body)?.[1]?.trim();
    const family = prop('font-family')?.replace(/^["']|["']$/g, '');
    const file = /url\(\s*["']?(?:[^)"']*\/)?([^/)"']+\.woff2)["']?\s*\)/.exec(body)?.[1];
    if (!family || !file) continue;
    out.push({
      family,
      style: prop('font-style') ?? 'normal',
      weight: prop('font-weight') ?? '400',
      file,
    });
  }
  return out;
}
