import { defineConfig, type Plugin } from 'vite';

/**
 * KaTeX's stylesheet lists each font as woff2, woff and ttf. Every browser we
 * support reads woff2, so the other two only bloat the build: drop them.
 */
function katexWoff2Only(): Plugin {
  return {
    name: 'curves-lab:katex-woff2-only',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex(\.min)?\.css($|\?)/.test(id)) return null;
      return code.replace(/,\s*url\([^)]*\.(woff|ttf)\)\s*format\("(woff|truetype)"\)/g, '');
    },
  };
}

export default defineConfig({
  // Relative asset URLs, so the static build works from any path (and from disk).
  base: './',
  plugins: [katexWoff2Only()],
  build: {
    target: 'es2022',
    assetsInlineLimit: 0,
  },
  preview: { port: 4173, strictPort: true },
  server: { port: 5173 },
});
