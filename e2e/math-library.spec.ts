/**
 * The math library in a browser, as a course page without a bundler would use it: the project
 * packed and installed into an empty folder (scripts/pack-math.mjs), its files served as they
 * are, an import map naming curves-lab/math by the package's own `exports`, and the README's
 * three-line example as the page's module script. (Node runs it in tests/lib/package.test.ts.)
 */
import { existsSync, readFileSync, rmSync } from 'node:fs';
import path from 'node:path';
import type { ConsoleMessage } from '@playwright/test';
import { expect, test } from './fixtures';
import { packAndInstall, readmeExample } from '../scripts/pack-math.mjs';
import type { Installed } from '../scripts/pack-math.mjs';

const ORIGIN = 'http://curves-lab-math.test';
const PACKAGE = '/node_modules/curves-lab/';

let installed: Installed;

test.beforeAll(() => {
  installed = packAndInstall();
});

test.afterAll(() => {
  if (installed) rmSync(installed.work, { recursive: true, force: true });
});

test("the README's example runs as a browser module, through an import map", async ({ page }) => {
  const manifest = JSON.parse(
    readFileSync(path.join(installed.packageDir, 'package.json'), 'utf8'),
  );
  const entry: string = manifest.exports['./math'].default;
  const importMap = { imports: { 'curves-lab/math': PACKAGE + entry.replace(/^\.\//, '') } };
  const example = readmeExample();
  const html = [
    '<!doctype html><meta charset="utf-8"><title>curves-lab/math</title>',
    `<script type="importmap">${JSON.stringify(importMap)}</script>`,
    `<script type="module">\n${example}</script>`,
  ].join('\n');

  // The installed package's files, byte for byte, as a static server would send them.
  const served: string[] = [];
  await page.route(`${ORIGIN}/**`, async (route) => {
    const { pathname } = new URL(route.request().url());
    if (pathname === '/') return route.fulfill({ contentType: 'text/html', body: html });
    const file = path.join(installed.packageDir, pathname.slice(PACKAGE.length));
    if (!pathname.startsWith(PACKAGE) || !existsSync(file))
      return route.fulfill({ status: 404, contentType: 'text/plain', body: 'not found' });
    served.push(pathname.slice(PACKAGE.length));
    return route.fulfill({ contentType: 'text/javascript', body: readFileSync(file) });
  });

  const logged = new Promise<ConsoleMessage>((resolve) =>
    page.on('console', (m) => {
      if (m.type() === 'log') resolve(m);
    }),
  );
  await page.goto(`${ORIGIN}/`);
  const message = await logged;
  const printed = await Promise.all(message.args().map((arg) => arg.jsonValue()));
  expect(printed).toEqual([
    [
      [-2, 0],
      [3, -6],
      [3, 6],
      [0, 0],
    ],
    [2, 1.5],
  ]);
  // What the README says the example prints, in its comment.
  const said = /console\.log\(.*\);\s*\/\/\s*(.+)$/m.exec(example)?.[1] ?? '';
  expect(printed.map((v) => JSON.stringify(v)).join('')).toBe(said.replace(/\s+/g, ''));
  // The browser loaded the library's modules by their relative .js imports, and nothing else.
  expect(served).toContain('lib/math/index.js');
  expect(served.every((f) => /^lib\/math\/\w+\.js$/.test(f))).toBe(true);
  const shipped = installed.pack.files.filter((f) => f.path.endsWith('.js')).length;
  expect(served.length).toBe(shipped);
});
