/**
 * Asks for KaTeX's everyday faces as soon as the app knows it will open a
 * scene. Left to itself the browser finds out it needs them only when the
 * first matrix is typeset and laid out — after the scene's chunk and KaTeX
 * have arrived and run — so the fonts' download would start last and decide
 * the first complete render. The @font-face rules come with the app's CSS.
 */
// The faces and their woff2 files (KaTeX's names, before the build's hash) are a JSON file so
// that the build's scene preloads (scripts/vite-scene-preloads.mjs) read the same list: they
// ask for these files with the entry, before any script runs.
import EVERYDAY from './katexFaces.json';

let asked: Promise<void> | undefined;

/** Resolves once every everyday face has loaded or failed (never rejects). */
export function loadKatexFonts(): Promise<void> {
  if (typeof document === 'undefined' || !document.fonts) return Promise.resolve();
  // A face that fails to load only means fallback glyphs: KaTeX still typesets.
  asked ??= Promise.all(
    EVERYDAY.map(({ face }) => document.fonts.load(face).catch(() => undefined)),
  ).then(() => undefined);
  return asked;
}
