// Bytes the lab loads: the files of the build that the page requested on its first view, raw
// and gzip (vite preview serves them uncompressed, so the gzip figure is computed here, level 9).
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';

function sizes(files) {
  let raw = 0;
  let gzip = 0;
  for (const file of files) {
    const bytes = readFileSync(file);
    raw += bytes.length;
    gzip += gzipSync(bytes, { level: 9 }).length;
  }
  return { raw, gzip, files: files.length };
}

/** The build's file behind a request URL of the preview server, if there is one. */
function fileOf(outDir, base, url) {
  if (!url.startsWith(base)) return undefined;
  const path = decodeURIComponent(new URL(url).pathname);
  const file = join(outDir, path === '/' ? 'index.html' : path);
  return existsSync(file) ? file : undefined;
}

const KINDS = { script: 'js', stylesheet: 'css', font: 'fonts', document: 'html' };

/**
 * requests: [{ url, type }] of one first view. Each kind counts the distinct files requested;
 * fonts only the woff2 the page asked for (KaTeX's stylesheet names twenty, a view needs a few).
 */
export function bundleFigures(root, outDir, base, requests) {
  const byKind = { js: new Set(), css: new Set(), fonts: new Set(), html: new Set() };
  for (const { url, type } of requests) {
    // A scene's prerendered page comes by fetch (the preload script's): HTML of the first view.
    const kind = type === 'fetch' && url.endsWith('.html') ? 'html' : KINDS[type];
    const file = kind && fileOf(outDir, base, url);
    if (file && (kind !== 'fonts' || file.endsWith('.woff2'))) byKind[kind].add(file);
  }
  const assets = join(outDir, 'assets');
  const allFonts = existsSync(assets)
    ? readdirSync(assets)
        .filter((f) => f.endsWith('.woff2'))
        .map((f) => join(assets, f))
    : [];
  // A later issue builds a single-file lab; it may come from this build or from dist/.
  const single = [join(outDir, 'curves-lab.html'), join(root, 'dist', 'curves-lab.html')].find(
    (f) => existsSync(f),
  );
  const require = createRequire(join(root, 'package.json'));
  const katexDir = join(require.resolve('katex/package.json'), '..', 'dist');
  return {
    js: sizes([...byKind.js]),
    css: sizes([...byKind.css]),
    fonts: { ...sizes([...byKind.fonts]), names: [...byKind.fonts].map((f) => f.split('/').pop()) },
    html: sizes([...byKind.html]),
    allFontsInBuild: sizes(allFonts),
    curvesLabHtml: single ? { ...sizes([single]), path: single } : 'not built',
    // The floor the lab stands on: KaTeX's own minified script and stylesheet.
    katex: {
      js: sizes([join(katexDir, 'katex.min.js')]),
      css: sizes([join(katexDir, 'katex.min.css')]),
    },
  };
}
