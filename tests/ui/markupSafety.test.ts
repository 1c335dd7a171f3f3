/**
 * No string becomes markup: KaTeX runs with trust: false from one module only,
 * TeX that asks for links, HTML or classes typesets as harmless text, and the
 * source has no HTML sinks nor eval (ESLint forbids them too; this test keeps
 * the promise if the lint config ever changes).
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { KATEX_OPTIONS } from '../../src/ui/kit/katexView';

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sourceFiles(path);
    return /\.(ts|mjs|js)$/.test(name) ? [path] : [];
  });
}

const SRC = join(__dirname, '../../src');
const files = sourceFiles(SRC).map((path) => ({
  path: relative(SRC, path),
  text: readFileSync(path, 'utf8'),
}));

describe('KaTeX', () => {
  it('is typeset with trust: false, errors as text, MathML kept', () => {
    expect(KATEX_OPTIONS.trust).toBe(false);
    expect(KATEX_OPTIONS.throwOnError).toBe(false);
    expect(KATEX_OPTIONS.output).toBe('htmlAndMathml');
  });

  it('is imported by ui/kit/katexView.ts only', () => {
    const importers = files
      .filter((f) => /from\s+['"]katex['"]|import\(\s*['"]katex['"]\s*\)/.test(f.text))
      .map((f) => f.path);
    expect(importers).toEqual([join('ui', 'kit', 'katexView.ts')]);
  });

  it('turns TeX that asks for links, HTML or scripts into inert output', () => {
    const hostile = [
      String.raw`\href{javascript:alert(1)}{click}`,
      String.raw`\url{javascript:alert(1)}`,
      String.raw`\htmlClass{x" onmouseover="alert(1)}{y}`,
      String.raw`\htmlData{foo=bar}{y}`,
      String.raw`\htmlStyle{background:url(javascript:alert(1))}{y}`,
      String.raw`\includegraphics{https://example.com/x.png}`,
      String.raw`\text{<img src=x onerror=alert(1)>}`,
      String.raw`"><script>alert(1)</script>`,
    ];
    for (const tex of hostile) {
      const html = katex.renderToString(tex, KATEX_OPTIONS);
      // No such element, and no such attribute on any element (text in between is escaped).
      expect(html, tex).not.toMatch(/<(a|img|script|iframe|object)[\s>]/i);
      expect(html, tex).not.toMatch(/<[^>]*\s(on\w+|href|src|data-[\w-]+)=/i);
      // The source may show as text (a KaTeX error), never as a URL in a style.
      expect(html, tex).not.toMatch(/style="[^"]*(javascript:|url\()/i);
    }
  });
});

describe('the source', () => {
  it('has no HTML sinks, document.write or eval', () => {
    const sinks =
      /\.(innerHTML|outerHTML|insertAdjacentHTML|createContextualFragment|srcdoc)\b|document\.write|\beval\(|new Function\(/;
    const found = files.filter((f) => sinks.test(f.text)).map((f) => f.path);
    expect(found).toEqual([]);
  });
});
