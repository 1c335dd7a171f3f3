/**
 * The math core as a library, as a user gets it: `npm pack` of the project, the tarball
 * installed into an empty folder (offline: it has no dependencies), then the README's example
 * run by plain Node, the types checked by tsc through `exports`, and every shipped module checked
 * to be an ES module a browser loads as it is (relative imports with their .js only). The
 * browser itself runs the example in e2e/math-library.spec.ts.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { ROOT, packAndInstall, readmeExample } from '../../scripts/pack-math.mjs';
import type { Installed } from '../../scripts/pack-math.mjs';

let installed: Installed;

beforeAll(() => {
  installed = packAndInstall();
}, 120_000);

afterAll(() => {
  if (installed) rmSync(installed.work, { recursive: true, force: true });
});

function node(args: string[], cwd: string) {
  return spawnSync(process.execPath, args, { cwd, encoding: 'utf8' });
}

/** The modules src/math/index.ts reaches, by its relative imports (what the library is). */
function reachableFromIndex(): string[] {
  const seen = new Set<string>();
  const visit = (file: string): void => {
    if (seen.has(file)) return;
    seen.add(file);
    const source = readFileSync(path.join(ROOT, 'src/math', file), 'utf8');
    for (const [, spec] of source.matchAll(/from '\.\/([^']+)\.js'/g)) visit(`${spec}.ts`);
  };
  visit('index.ts');
  return [...seen].sort();
}

describe('the packed math library (npm pack; npm install of the tarball)', () => {
  it('holds the compiled math with its declarations, and nothing of the app', () => {
    const files = installed.pack.files.map((f) => f.path).sort();
    const modules = reachableFromIndex().map((f) => f.replace(/\.ts$/, ''));
    const expected = [
      'README.md',
      'package.json',
      ...modules.flatMap((m) => [`lib/math/${m}.d.ts`, `lib/math/${m}.js`]),
    ].sort();
    expect(files).toEqual(expected);
    // Small: 43 kB packed on this branch, 61 kB with the space curves (the README is 12 kB).
    expect(installed.pack.size).toBeLessThan(100_000);
  });

  it('brings no dependency to a math user: the install adds curves-lab alone', () => {
    const manifest = JSON.parse(
      readFileSync(path.join(installed.packageDir, 'package.json'), 'utf8'),
    );
    expect(manifest.name).toBe('curves-lab');
    expect(manifest.dependencies ?? {}).toEqual({});
    const modules = readdirSync(path.join(installed.consumer, 'node_modules'));
    expect(modules.filter((name) => !name.startsWith('.'))).toEqual(['curves-lab']);
  });

  it("runs the README's example in plain Node, printing what the README says", () => {
    const example = readmeExample();
    expect(example).toMatch(/from 'curves-lab\/math'/);
    expect(example.trim().split('\n')).toHaveLength(3);
    const said = /console\.log\(.*\);\s*\/\/\s*(.+)$/m.exec(example)?.[1];
    writeFileSync(path.join(installed.consumer, 'example.mjs'), example);
    const run = node(['example.mjs'], installed.consumer);
    expect(run.stderr).toBe('');
    expect(run.status).toBe(0);
    const squeeze = (s: string | undefined) => (s ?? '').replace(/\s+/g, '');
    expect(squeeze(run.stdout)).toBe(squeeze(said));
    expect(squeeze(run.stdout)).toBe('[[-2,0],[3,-6],[3,6],[0,0]][2,1.5]');
  });

  it('opens only curves-lab/math: the app and the modules inside are not exported', () => {
    const probe = `
      const codes = [];
      for (const spec of ['curves-lab', 'curves-lab/lib/math/hermite.js', 'curves-lab/src/math/index.ts'])
        await import(spec).then(() => codes.push('loaded ' + spec), (e) => codes.push(e.code));
      const math = await import('curves-lab/math');
      codes.push(typeof math.curve, typeof math.basis);
      console.log(codes.join(' '));`;
    writeFileSync(path.join(installed.consumer, 'probe.mjs'), probe);
    const run = node(['probe.mjs'], installed.consumer);
    expect(run.stderr).toBe('');
    expect(run.stdout.trim()).toBe(
      'ERR_PACKAGE_PATH_NOT_EXPORTED ERR_PACKAGE_PATH_NOT_EXPORTED ERR_PACKAGE_PATH_NOT_EXPORTED function function',
    );
  });

  it('is browser-safe ESM: every import is relative, names its .js, and ships', () => {
    const dir = path.join(installed.packageDir, 'lib', 'math');
    const problems: string[] = [];
    for (const file of readdirSync(dir).filter((f) => f.endsWith('.js'))) {
      const source = readFileSync(path.join(dir, file), 'utf8');
      const specs = [
        ...source.matchAll(/(?:\bfrom\s*|\bimport\s*\(\s*|\bimport\s+)['"]([^'"]+)['"]/g),
      ];
      for (const [, spec = ''] of specs) {
        if (!/^\.\/[\w-]+\.js$/.test(spec)) problems.push(`${file}: '${spec}'`);
        else if (!existsSync(path.join(dir, spec))) problems.push(`${file}: '${spec}' not shipped`);
      }
      // Node's own globals and CommonJS do not exist in a browser module.
      if (/\brequire\(|\bprocess\.|\bBuffer\b|__dirname|import\.meta/.test(source))
        problems.push(`${file}: uses something only Node has`);
    }
    expect(problems).toEqual([]);
  });

  it('type-checks through exports, and its types catch the easy mistakes', () => {
    const check = `
      import { basis, coefficients, curve, evaluate, hermiteBasis, invertExact, rationalMatrix } from 'curves-lab/math';
      import type { Curve, Matrix, RationalMatrix } from 'curves-lab/math';
      const G = [[0, 0], [4, 0], [3, 6], [3, -6]];
      const C: Matrix = coefficients(hermiteBasis(), G);
      const q: Curve = curve(basis('hermite'), G);
      const point: number[] = evaluate(C, 0.5);
      const M: RationalMatrix = basis('bezier').exact;
      invertExact(rationalMatrix([[1, 0], [0, 1]]));
      coefficients(basis('bezier'), G);
      curve('catmull-rom', G);
      // @ts-expect-error exact inversion takes exact entries, rationalMatrix([[…]])
      invertExact([[1, 0], [0, 1]]);
      // @ts-expect-error the bases have names
      basis('hermit');
      // @ts-expect-error G is numbers
      curve('bezier', M);
      // @ts-expect-error C is numbers
      evaluate(M, 0.5);
      export { q, point };
    `;
    writeFileSync(path.join(installed.consumer, 'check.ts'), check);
    const tsc = path.join(ROOT, 'node_modules/typescript-7/bin/tsc');
    for (const resolution of ['NodeNext', 'Bundler']) {
      const options = {
        compilerOptions: {
          strict: true,
          noEmit: true,
          target: 'ES2022',
          lib: ['ES2022'],
          types: [],
          module: resolution === 'Bundler' ? 'ESNext' : 'NodeNext',
          moduleResolution: resolution,
        },
        files: ['check.ts'],
      };
      writeFileSync(path.join(installed.consumer, 'tsconfig.json'), JSON.stringify(options));
      const run = node([tsc, '-p', 'tsconfig.json'], installed.consumer);
      expect(`${run.stdout}${run.stderr}`, resolution).toBe('');
      expect(run.status, resolution).toBe(0);
    }
  });
});
