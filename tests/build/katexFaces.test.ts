/**
 * The single file drops the @font-face rules of KaTeX's families that no TeX of the app can
 * select (scripts/vite-katex-faces.mjs). The proof: KaTeX picks a family by a class its
 * stylesheet names (`.katex .mathcal{font-family:KaTeX_Caligraphic}`), and it writes such a class
 * only for a font command, or for a symbol its symbol table puts in that font (only Main and
 * AMS, both kept). So every control sequence any source of the app spells (`\\name` in a TS
 * string, as every TeX builder and scene text writes it), every environment and every character
 * in those sources, typeset by KaTeX in each way it takes arguments, in math and in text, must
 * carry no class that the stylesheet sets in a dropped family.
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { UNUSED_KATEX_FAMILIES, dropFontFaces } from '../../scripts/vite-katex-faces.mjs';
import { embedFontFiles } from '../../src/embed/fonts';

const KATEX_CSS = readFileSync('node_modules/katex/dist/katex.min.css', 'utf8');

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sourceFiles(path);
    return /\.(ts|json|md)$/.test(name) ? [path] : [];
  });
}

const SOURCES = sourceFiles('src').map((f) => readFileSync(f, 'utf8'));

/** Every `\\name` and `\\,`-style control sequence the sources spell, as TeX (`\name`). */
function controlSequences(): string[] {
  const found = new Set<string>();
  for (const text of SOURCES)
    for (const m of text.matchAll(/\\\\([a-zA-Z]+|[^a-zA-Z0-9\s\\'"`])/g)) found.add(`\\${m[1]}`);
  return [...found].sort();
}

function environments(): string[] {
  const found = new Set<string>();
  for (const text of SOURCES)
    for (const m of text.matchAll(/\\\\begin\{([a-zA-Z*]+)\}/g)) found.add(m[1]!);
  return [...found].sort();
}

/** Printable ASCII and every other character of the sources. */
function characters(): string[] {
  const found = new Set<string>();
  for (let c = 33; c < 127; c++) found.add(String.fromCharCode(c));
  for (const text of SOURCES) for (const ch of text) if (ch.codePointAt(0)! > 127) found.add(ch);
  return [...found];
}

/** The ways a command may take what follows it. */
const FORMS = [
  (c: string) => c,
  (c: string) => `${c}{x}`,
  (c: string) => `${c}{x}{y}`,
  (c: string) => `${c}{red}{x}`,
  (c: string) => `${c}[2]{x}`,
  (c: string) => `${c} x`,
  (c: string) => `\\left(${c}\\right)`,
  (c: string) => `\\text{${c}}`,
  (c: string) => `\\text{${c}{x}}`,
];

/** The HTML KaTeX writes for `tex`, or nothing where KaTeX refuses that form. */
function typeset(tex: string): string | undefined {
  try {
    return katex.renderToString(tex, {
      output: 'html',
      throwOnError: true,
      strict: 'ignore',
      trust: false,
    });
  } catch {
    return undefined;
  }
}

/** Every class the stylesheet sets in one of `families` (`mathcal`, `textsf`, …). */
function classesOf(families: readonly string[]): Set<string> {
  const out = new Set<string>();
  for (const m of KATEX_CSS.matchAll(/([^{}]+)\{([^{}]*)\}/g)) {
    const [, selectors, body] = m;
    if (selectors!.includes('@font-face')) continue;
    const family = /font-family:\s*([\w-]+)/.exec(body!)?.[1];
    if (!family || !families.includes(family)) continue;
    for (const c of selectors!.matchAll(/\.([\w-]+)/g)) if (c[1] !== 'katex') out.add(c[1]!);
  }
  return out;
}

const classesIn = (html: string): string[] =>
  [...html.matchAll(/class="([^"]*)"/g)].flatMap((m) => m[1]!.split(/\s+/));

describe('the KaTeX families the single file leaves out', () => {
  const dropped = classesOf(UNUSED_KATEX_FAMILIES);

  it('are selected by classes of their own, which the probe sees (\\mathcal{A}, \\texttt{x})', () => {
    expect([...dropped]).toEqual(expect.arrayContaining(['mathcal', 'mathfrak', 'texttt']));
    expect(classesIn(typeset('\\mathcal{A}')!)).toContain('mathcal');
    expect(classesIn(typeset('\\text{\\texttt{x}}')!)).toContain('texttt');
  });

  it('are used by no TeX the sources can write: no command, environment or character', () => {
    const commands = controlSequences();
    // The scan sees the app's TeX vocabulary.
    expect(commands).toEqual(
      expect.arrayContaining(['\\mathbf', '\\frac', '\\textcolor', '\\begin', '\\text', '\\,']),
    );
    const texts = [
      ...commands.flatMap((c) => FORMS.map((form) => form(c))),
      ...environments().map((env) => `\\begin{${env}}x & y \\\\ z & w\\end{${env}}`),
      ...characters().flatMap((ch) => [ch, `\\text{${ch}}`, `\\mathbf{${ch}}`]),
    ];
    let typeset_ = 0;
    const uses: string[] = [];
    for (const tex of texts) {
      const html = typeset(tex);
      if (html === undefined) continue;
      typeset_++;
      const hit = classesIn(html).filter((c) => dropped.has(c));
      if (hit.length) uses.push(`${tex} → ${hit.join(' ')}`);
    }
    expect(typeset_).toBeGreaterThan(300);
    expect(uses).toEqual([]);
  });

  it('lose their @font-face rules and nothing else', () => {
    const faces = (css: string) => [...css.matchAll(/@font-face\{[^}]*font-family:([\w-]+)/g)];
    const before = faces(KATEX_CSS).map((m) => m[1]);
    const after = faces(dropFontFaces(KATEX_CSS)).map((m) => m[1]);
    expect(after).toEqual(before.filter((f) => !UNUSED_KATEX_FAMILIES.includes(f!)));
    expect(after).toEqual(expect.arrayContaining(['KaTeX_Main', 'KaTeX_Math', 'KaTeX_AMS']));
    expect(after.filter((f) => /^KaTeX_Size[1-4]$/.test(f!))).toHaveLength(4);
    // The rest of the stylesheet, every class rule, as it was.
    const rules = (css: string) => css.replace(/@font-face\{[^}]*\}/g, '');
    expect(rules(dropFontFaces(KATEX_CSS))).toBe(rules(KATEX_CSS));
  });
});

describe('the embed’s KaTeX faces (src/embed/fonts.ts)', () => {
  it('are every woff2 of KaTeX but those of the families the single file leaves out', () => {
    const all = readdirSync('node_modules/katex/dist/fonts').filter((f) => f.endsWith('.woff2'));
    const family = (file: string) => file.slice(0, file.indexOf('-'));
    expect(all).toHaveLength(20);
    expect(embedFontFiles()).toEqual(
      all.filter((f) => !UNUSED_KATEX_FAMILIES.includes(family(f))).sort(),
    );
    // Kept: Main (4 faces), Math (2), AMS and Size1–4.
    expect(embedFontFiles()).toHaveLength(11);
  });
});
