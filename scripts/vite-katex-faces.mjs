/**
 * The single file inlines every KaTeX face it keeps as a base64 data URL (≈ 260 kB of its
 * 510 kB gzip), whether a page ever uses it or not. Five of KaTeX's families are chosen only by
 * font commands the app never writes (\mathcal, \mathfrak, \mathscr, \mathsf / \textsf,
 * \mathtt / \texttt): their @font-face rules are dropped from KaTeX's stylesheet in the single
 * file, so their files are not inlined; the embeds leave their files out of the faces they
 * register (src/embed/fonts.ts, which spells the list again). tests/build/katexFaces.test.ts proves
 * that no TeX the app's sources can write selects one of them; should a source ever write such
 * a command, that test names it, and the family comes off this list.
 *
 * Kept, every face: Main, Math, AMS (KaTeX's symbol table puts many relations and arrows in it)
 * and Size1–4 (brackets and big operators, by height).
 */

/** KaTeX font families no TeX of the app can select. */
export const UNUSED_KATEX_FAMILIES = [
  'KaTeX_Caligraphic',
  'KaTeX_Fraktur',
  'KaTeX_SansSerif',
  'KaTeX_Script',
  'KaTeX_Typewriter',
];

/** `css` without the @font-face rules of `families`. */
export function dropFontFaces(css, families = UNUSED_KATEX_FAMILIES) {
  return css.replace(/@font-face\s*\{[^}]*\}/g, (rule) => {
    const family = /font-family:\s*["']?([\w-]+)/.exec(rule)?.[1];
    return family && families.includes(family) ? '' : rule;
  });
}

/** @returns {import('vite').Plugin} for the single file, which inlines KaTeX's stylesheet's fonts. */
export function katexUsedFacesOnly() {
  return {
    name: 'curves-lab:katex-used-faces-only',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex(\.min)?\.css($|\?)/.test(id)) return null;
      const out = dropFontFaces(code);
      if (out === code) throw new Error(`katex faces: no @font-face of ${id} was dropped`);
      return out;
    },
  };
}
