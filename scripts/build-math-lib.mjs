// Builds the library curves-lab/math into lib/math: src/math/index.ts and every module it
// imports, as ES modules with their .d.ts (tsconfig.lib.json), nothing else of the app. npm pack
// runs it (prepack), and so does the package test. The folder is emptied first, so a module
// removed from src/math never ships from an earlier build. About a second with the native tsc.
import { spawnSync } from 'node:child_process';
import { rmSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const TSC = fileURLToPath(new URL('../node_modules/typescript-7/bin/tsc', import.meta.url));

rmSync(new URL('../lib', import.meta.url), { recursive: true, force: true });
const run = spawnSync(process.execPath, [TSC, '-p', 'tsconfig.lib.json'], {
  cwd: root,
  stdio: 'inherit',
});
if (run.status !== 0) {
  console.error('build-math-lib: tsc -p tsconfig.lib.json failed (its errors are above)');
  process.exit(run.status ?? 1);
}
