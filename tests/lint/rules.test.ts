/**
 * The lint rules that keep the layers pure, run through ESLint's Node API on fixture sources
 * placed (in name only) in each folder: KaTeX only in the page's code (eslint.config.js once let
 * src/tex import it, since its last block replaced the rule's options), and the library's
 * relative imports with their .js (eslint-import-extensions.js).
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

const KATEX = "import katex from 'katex';\nexport const k = katex;\n";
const KATEX_CSS = "import css from 'katex/dist/katex.min.css?raw';\nexport const c = css;\n";

describe('KaTeX stays in the page', () => {
  for (const folder of ['src/math', 'src/tex', 'src/render', 'src/practice']) {
    it(`is refused in ${folder}, as the package and as a file of it`, async () => {
      for (const code of [KATEX, KATEX_CSS]) {
        const messages = await lint(code, `${folder}/fixture.ts`);
        // (The app-wide no-restricted-imports may name katexView.ts as well, for 'katex' itself.)
        expect(messages.filter((m) => m.rule !== 'no-restricted-imports')).toEqual([
          {
            rule: 'curves-lab/packages',
            message: expect.stringMatching(/may not import 'katex'.*ui\/kit\/katexView\.ts/),
          },
        ]);
      }
    });
  }

  it('stays refused whatever a later config block sets for no-restricted-imports', async () => {
    // What broke src/tex: a later block's options replace an earlier one's for the same rule.
    const later = new ESLint({
      cwd: ROOT,
      overrideConfig: [
        {
          files: ['src/**/*.ts'],
          rules: { 'no-restricted-imports': ['error', { patterns: ['../nothing/*'] }] },
        },
      ],
    });
    const [result] = await later.lintText(KATEX, { filePath: `${ROOT}/src/tex/fixture.ts` });
    expect(result?.messages.map((m) => m.ruleId)).toEqual(['curves-lab/packages']);
  });

  it('keeps every package out of the math library, node: modules too', async () => {
    for (const spec of ['fast-check', 'node:fs', '@scope/thing/deep'])
      expect(
        await lint(`import x from '${spec}';\nexport const y = x;\n`, 'src/math/fixture.ts'),
      ).toEqual([
        {
          rule: 'curves-lab/packages',
          message: expect.stringMatching(
            /^src\/math may not import '.+': src\/math is the library/,
          ),
        },
      ]);
  });

  it('is imported by ui/kit/katexView.ts alone', async () => {
    expect(await lint(KATEX, 'src/ui/kit/katexView.ts')).toEqual([]);
    const elsewhere = await lint(KATEX, 'src/ui/parts/fixture.ts');
    expect(elsewhere.map((m) => m.rule)).toEqual(['no-restricted-imports']);
    expect(elsewhere[0]?.message).toMatch(/katexView/);
  });

  it('leaves the pure layers their other rules: no DOM in src/tex, no src/ui in src/render', async () => {
    const dom = await lint('export const w = window.innerWidth;\n', 'src/tex/fixture.ts');
    expect(dom.map((m) => m.rule)).toEqual(['no-restricted-globals']);
    const up = await lint(
      "import { h } from '../ui/kit/dom';\nexport const x = h;\n",
      'src/render/fixture.ts',
    );
    expect(up.map((m) => m.rule)).toEqual(['curves-lab/layers']);
  });
});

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
