/**
 * The lint rules that keep the layers pure, run through ESLint's Node API on fixture sources
 * placed (in name only) in each folder: the library's relative imports with their .js
 * (eslint-import-extensions.js).
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { ESLint } from 'eslint';
import { fileURLToPath } from 'node:url';
const ROOT = fileURLToPath(new URL('../..', import.meta.url)).replace(/\/$/, '');

let eslint: ESLint;

beforeAll(() => {
  eslint = new ESLint({ cwd: ROOT });
}, 60_000);

/** The messages ESLint gives `code` as if it were the file at `file` (relative to the root). */
async function lint(code: string, file: string) {
  const [result] = await eslint.lintText(code, { filePath: `${ROOT}/${file}` });
  return (result?.messages ?? []).map((m) => ({ rule: m.ruleId, message: m.message }));
}

describe("the math library's relative imports name their files", () => {
  it('refuses an import without .js in src/math, and --fix writes it', async () => {
    const code = [
      "import { multiply } from './matrix';",
      "import type { Vec2 } from './vector.ts';",
      "export * from './rational';",
      'export const m = multiply;',
      'export type V = Vec2;',
      '',
    ].join('\n');
    const messages = await lint(code, 'src/math/fixture.ts');
    expect(messages.map((m) => m.rule)).toEqual(Array(3).fill('curves-lab/import-extensions'));
    expect(messages[0]?.message).toMatch(/write '\.\/matrix\.js'.*add-import-extensions\.mjs/);
    const fixer = new ESLint({ cwd: ROOT, fix: true });
    const [fixed] = await fixer.lintText(code, { filePath: `${ROOT}/src/math/fixture.ts` });
    expect(fixed?.output).toBe(
      code
        .replace("'./matrix'", "'./matrix.js'")
        .replace("'./vector.ts'", "'./vector.js'")
        .replace("'./rational'", "'./rational.js'"),
    );
  });

  it('takes them with .js, and leaves the app (Vite resolves it) alone', async () => {
    const code = "import { multiply } from './matrix.js';\nexport const m = multiply;\n";
    expect(await lint(code, 'src/math/fixture.ts')).toEqual([]);
    const app = "import { basis } from '../math';\nexport const b = basis;\n";
    expect(await lint(app, 'src/tex/fixture.ts')).toEqual([]);
  });
});
