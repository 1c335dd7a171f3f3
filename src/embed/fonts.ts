/**
 * KaTeX's fonts for figures in shadow roots. Chromium ignores `@font-face`
 * inside a shadow root, so the faces are added once to the document's font
 * set with the FontFace API: nothing else of the host page is touched (no
 * stylesheet, no element), and a host that already has KaTeX loses nothing.
 * The woff2 files sit beside the script (`fonts/`), or are inlined as data
 * URLs in the iframe build; `?url` gives the right address for either.
 */
import katexCss from 'katex/dist/katex.min.css?raw';
import { fontFaceRules } from './shadowCss';

/**
 * Every woff2 face but those of the five families no TeX of the app can select
 * (scripts/vite-katex-faces.mjs; a glob takes no variable, so the list is spelled again here, and
 * tests/build/katexFaces.test.ts checks the two agree). The iframe build inlines each file found
 * here, used or not: the five families were 126 kB of its script (95 kB gzip).
 */
const FONT_URLS = import.meta.glob<string>(
  [
    '/node_modules/katex/dist/fonts/*.woff2',
    '!**/KaTeX_{Caligraphic,Fraktur,SansSerif,Script,Typewriter}-*',
  ],
  { query: '?url', import: 'default', eager: true },
);

const byFile = new Map<string, string>(
  Object.entries(FONT_URLS).map(([path, url]) => [path.slice(path.lastIndexOf('/') + 1), url]),
);

/** The woff2 files a figure can load (`KaTeX_Main-Regular.woff2`, …). */
export const embedFontFiles = (): string[] => [...byFile.keys()].sort();

/**
 * The faces every figure's matrices and legends use (upright and bold roman,
 * math italic, the bracket sizes): loaded before a figure is first laid out,
 * because KaTeX's layout with a fallback font is wider and would reflow — a
 * layout shift — when the real one arrives. The rest load on demand.
 */
const ESSENTIAL = new Set([
  'KaTeX_Main-Regular.woff2',
  'KaTeX_Main-Bold.woff2',
  'KaTeX_Main-Italic.woff2',
  'KaTeX_Math-Italic.woff2',
  'KaTeX_AMS-Regular.woff2',
  'KaTeX_Size1-Regular.woff2',
  'KaTeX_Size2-Regular.woff2',
  'KaTeX_Size3-Regular.woff2',
  'KaTeX_Size4-Regular.woff2',
]);

/** Longest wait for the essential faces before a figure is shown anyway (KaTeX's own block period). */
const FONT_WAIT_MS = 3000;

const registered = new WeakMap<Document, FontFace[]>();

/** Registers KaTeX's faces on `doc` once; later calls do nothing. */
export function registerKatexFonts(doc: Document = document): void {
  if (registered.has(doc)) return;
  const essential: FontFace[] = [];
  registered.set(doc, essential);
  if (typeof FontFace === 'undefined' || !doc.fonts) return;
  for (const rule of fontFaceRules(katexCss)) {
    const url = byFile.get(rule.file);
    if (!url) continue;
    const face = new FontFace(rule.family, `url(${JSON.stringify(url)}) format("woff2")`, {
      style: rule.style,
      weight: rule.weight,
      display: 'block',
    });
    doc.fonts.add(face);
    if (ESSENTIAL.has(rule.file)) essential.push(face);
  }
}

/** True when the essential faces have loaded (or failed: then nothing is gained by waiting). */
export function essentialFontsSettled(doc: Document = document): boolean {
  return (registered.get(doc) ?? []).every((f) => f.status === 'loaded' || f.status === 'error');
}

const waits = new WeakMap<Document, Promise<void>>();

/**
 * Loads the essential faces; resolves when they have settled, or after FONT_WAIT_MS. One wait
 * a document, whose timer goes as soon as the faces settle: a course page that adds and removes
 * figures keeps no timer behind them (e2e embed-cycles found two 3 s timers left).
 */
export function loadEssentialFonts(doc: Document = document): Promise<void> {
  registerKatexFonts(doc);
  let wait = waits.get(doc);
  if (!wait) {
    const faces = registered.get(doc) ?? [];
    wait = new Promise<void>((resolve) => {
      const timer = setTimeout(resolve, FONT_WAIT_MS);
      void Promise.allSettled(faces.map((f) => f.load())).then(() => {
        clearTimeout(timer);
        resolve();
      });
    });
    waits.set(doc, wait);
  }
  return wait;
}

/** Resolves when the faces a figure uses have loaded (or failed): for "ready" signals and tests. */
export function katexFontsReady(doc: Document = document): Promise<void> {
  return doc.fonts ? doc.fonts.ready.then(() => undefined) : Promise.resolve();
}
