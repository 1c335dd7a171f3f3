import type { Plugin } from 'vite';

/** KaTeX font families no TeX of the app can select. */
export declare const UNUSED_KATEX_FAMILIES: readonly string[];

/** `css` without the @font-face rules of `families`. */
export declare function dropFontFaces(css: string, families?: readonly string[]): string;

/** The plugin (the builds that inline KaTeX's fonts). */
export declare function katexUsedFacesOnly(): Plugin;
