// What a math user does, for the package tests (tests/lib/package.test.ts, e2e/math-library.spec.ts):
// `npm pack` of the project (its prepack builds lib/math) and `npm install` of the tarball into
// an empty folder. Offline: the package has no dependencies, so nothing is fetched (about 3 s).
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = fileURLToPath(new URL('..', import.meta.url));

function npm(args, cwd) {
  const run = spawnSync('npm', args, { cwd, encoding: 'utf8' });
  if (run.status !== 0)
    throw new Error(`npm ${args.join(' ')} failed (${run.status}):\n${run.stderr}${run.stdout}`);
  return run.stdout;
}

/** The README's example: the first ```js block after the heading "The math core as a library". */
export function readmeExample() {
  const readme = readFileSync(path.join(ROOT, 'README.md'), 'utf8');
  const section = readme.split(/^## The math core as a library$/m)[1] ?? '';
  const code = /^```js\n([\s\S]*?)^```$/m.exec(section)?.[1];
  if (code === undefined)
    throw new Error('README.md: no ```js block under "The math core as a library"');
  return code;
}

/**
 * Packs the project into a fresh temporary folder and installs the tarball into an empty
 * project there: { work, tarball, pack (npm pack --json's record), consumer, packageDir }.
 */
export function packAndInstall() {
  const work = mkdtempSync(path.join(tmpdir(), 'curves-lab-math-'));
  const [pack] = JSON.parse(npm(['pack', '--json', '--pack-destination', work], ROOT));
  const tarball = path.join(work, pack.filename);
  const consumer = path.join(work, 'consumer');
  mkdirSync(consumer);
  writeFileSync(
    path.join(consumer, 'package.json'),
    `${JSON.stringify({ name: 'consumer', private: true, type: 'module' }, null, 2)}\n`,
  );
  npm(['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', tarball], consumer);
  return {
    work,
    tarball,
    pack,
    consumer,
    packageDir: path.join(consumer, 'node_modules', 'curves-lab'),
  };
}
