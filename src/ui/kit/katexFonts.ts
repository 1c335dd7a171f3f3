/**
 * Asks for KaTeX's everyday faces as soon as the app knows it will open a
 * scene. Left to itself the browser finds out it needs them only when the
 * first matrix is typeset and laid out — after the scene's chunk and KaTeX
 * have arrived and run — so the fonts' download would start last and decide
 * the first complete render. The @font-face rules come with the app's CSS.
 */
const EVERYDAY_FACES = [
  '1em KaTeX_Main', // digits, brackets, operators
  'bold 1em KaTeX_Main', // the bold matrix names
  'italic 1em KaTeX_Math', // t, x, y
  '1em KaTeX_Size1', // the tall brackets of a 4-row bmatrix
];

let asked = false;

export function loadKatexFonts(): void {
  if (asked || typeof document === 'undefined' || !document.fonts) return;
  asked = true;
  // A face that fails to load only means fallback glyphs: KaTeX still typesets.
  for (const face of EVERYDAY_FACES) void document.fonts.load(face).catch(() => undefined);
}
