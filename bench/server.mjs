// Builds the app into the bench's own folder and serves it with `vite preview`, so the bench
// never touches dist/ or another engineer's server.
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { startPreview as startVitePreview } from '../scripts/preview.mjs';

/** The production build of the app, as `npm run build` makes it, into outDir. */
export async function buildApp(root, outDir) {
  await build({ root, logLevel: 'warn', build: { outDir, emptyOutDir: true } });
}

/** The Node bench bundled (TypeScript math core included) into one file; returns its path. */
export async function buildNodeBench(root, entry, outDir) {
  await build({
    root,
    configFile: false,
    publicDir: false,
    logLevel: 'warn',
    build: {
      ssr: entry,
      outDir,
      emptyOutDir: true,
      target: 'node20',
      minify: false,
      // Module-level consts stay consts (Vite's SSR output otherwise turns them into vars, and
      // the JIT must then reload and re-check the curve data on every iteration of a loop).
      rollupOptions: { output: { entryFileNames: 'node-math.mjs', topLevelVar: false } },
    },
    ssr: { noExternal: true },
  });
  return join(outDir, 'node-math.mjs');
}

/**
 * Starts `vite preview` of outDir on 127.0.0.1:port (scripts/preview.mjs), cross-origin isolated
 * (bench/vite.preview.config.mjs); resolves when it answers.
 */
export function startPreview(root, outDir, port) {
  return startVitePreview(outDir, port, {
    cwd: root,
    config: join(dirname(fileURLToPath(import.meta.url)), 'vite.preview.config.mjs'),
    // Long URLs (1000 segments in `g`) need more than Node's default 16 kB of request header.
    nodeArgs: ['--max-http-header-size=262144'],
  });
}
