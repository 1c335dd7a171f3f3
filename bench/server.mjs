// Builds the app into the bench's own folder and serves it with `vite preview`, so the bench
// never touches dist/ or another engineer's server.
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

const require = createRequire(import.meta.url);
const viteBin = join(dirname(require.resolve('vite/package.json')), 'bin', 'vite.js');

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
 * Starts `vite preview` of outDir on 127.0.0.1:port, cross-origin isolated
 * (bench/vite.preview.config.mjs); resolves when it answers.
 */
export async function startPreview(root, outDir, port) {
  // Long URLs (1000 segments in `g`) need more than Node's default 16 kB of request header.
  const args = [
    '--max-http-header-size=262144',
    viteBin,
    'preview',
    '--outDir',
    outDir,
    '--port',
    String(port),
    '--strictPort',
    '--config',
    join(dirname(fileURLToPath(import.meta.url)), 'vite.preview.config.mjs'),
  ];
  args.push('--host', '127.0.0.1', '--bypass-lock', '--logLevel', 'warn');
  const child = spawn(process.execPath, args, { cwd: root, stdio: ['ignore', 'ignore', 'pipe'] });
  let stderr = '';
  child.stderr.on('data', (d) => (stderr += d));
  const base = `http://127.0.0.1:${port}/`;
  const stop = () => {
    if (child.exitCode === null && child.signalCode === null) child.kill('SIGTERM');
  };
  process.once('exit', stop);
  for (let i = 0; i < 150; i++) {
    if (child.exitCode !== null) break;
    try {
      if ((await fetch(base)).ok) return { base, stop };
    } catch {
      // Not listening yet.
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  stop();
  throw new Error(`vite preview did not start on port ${port}: ${stderr.trim() || 'no answer'}`);
}
