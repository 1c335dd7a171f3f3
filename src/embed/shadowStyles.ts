/**
 * The stylesheet every figure's shadow root adopts: a reset against the host
 * page, KaTeX (minus its fonts), the app's stylesheet and the scenes' own,
 * rewritten for the shadow root (shadowCss.ts), then the figure's layout.
 * One constructed sheet is shared by all figures on a page.
 */
import katexCss from 'katex/dist/katex.min.css?raw';
import appCss from '../styles.css?raw';
import figureCss from './figure.css?raw';
import { embedCssTexts, onEmbedCss } from './cssRegistry';
import { toShadowCss, withoutFontFaces } from './shadowCss';

/**
 * Inherited properties cross the shadow boundary: a host page's `font-size: 40px`
 * or `letter-spacing` must not reach the figure, so its root starts from `initial`.
 */
const RESET = `
:host { display: block; }
:host([hidden]) { display: none; }
.cf-root { all: initial; display: block; }
`;

/**
 * The dev server puts each module's stylesheet in the document (the embed
 * builds' rewrite does not run there): take the scenes' ones from it.
 */
function devSceneCss(): string[] {
  if (!import.meta.env.DEV) return [];
  return [...document.querySelectorAll<HTMLStyleElement>('style[data-vite-dev-id]')]
    .filter((el) => /\/src\/ui\/.+\.css$/.test(el.dataset.viteDevId ?? ''))
    .map((el) => el.textContent ?? '');
}

function cssText(): string {
  return [
    RESET,
    withoutFontFaces(katexCss),
    toShadowCss(appCss),
    ...[...embedCssTexts(), ...devSceneCss()].map(toShadowCss),
    toShadowCss(figureCss),
  ].join('\n');
}

let sheet: CSSStyleSheet | undefined;
let text: string | undefined;
const styleElements = new Set<HTMLStyleElement>();

function canAdopt(): boolean {
  try {
    return 'adoptedStyleSheets' in ShadowRoot.prototype && typeof CSSStyleSheet === 'function'
      ? (new CSSStyleSheet(), true)
      : false;
  } catch {
    return false;
  }
}

onEmbedCss(() => {
  text = cssText();
  sheet?.replaceSync(text);
  styleElements.forEach((el) => (el.textContent = text ?? ''));
});

/** Styles `root`; the returned function stops keeping it up to date. */
export function adoptFigureStyles(root: ShadowRoot): () => void {
  text ??= cssText();
  if (canAdopt()) {
    if (!sheet) {
      sheet = new CSSStyleSheet();
      sheet.replaceSync(text);
    }
    root.adoptedStyleSheets = [...root.adoptedStyleSheets, sheet];
    return () => undefined;
  }
  const style = document.createElement('style');
  style.textContent = text;
  root.prepend(style);
  styleElements.add(style);
  return () => styleElements.delete(style);
}
