import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { fontFaceRules, toShadowCss, withoutFontFaces } from '../../src/embed/shadowCss';

describe('toShadowCss: the app stylesheet inside a figure’s shadow root', () => {
  it('turns :root and html, body into the figure’s root, keeping the theme classes', () => {
    expect(toShadowCss(':root { --ink: #000; }')).toBe('.cf-root { --ink: #000; }');
    expect(toShadowCss(':root.dark .x{color:red}')).toBe('.cf-root.dark .x{color:red}');
    expect(toShadowCss(':root.projector.dark{}')).toBe('.cf-root.projector.dark{}');
    expect(toShadowCss('html,\nbody {\n  margin: 0;\n}')).toBe('.cf-root {\n  margin: 0;\n}');
    expect(toShadowCss('a{}html,body{margin:0}')).toBe('a{}.cf-root{margin:0}');
  });

  it('makes rem the figure’s own and vh a virtual viewport, vw the figure’s width', () => {
    expect(toShadowCss('.a{font-size:0.85rem}')).toBe(
      '.a{font-size:calc(0.85 * var(--cf-rem, 15px))}',
    );
    expect(toShadowCss('.a{margin:-1rem .5rem}')).toBe(
      '.a{margin:calc(-1 * var(--cf-rem, 15px)) calc(.5 * var(--cf-rem, 15px))}',
    );
    expect(toShadowCss('--h: clamp(280px, calc(100vh - 400px), 760px);')).toBe(
      '--h: clamp(280px, calc(calc(100 * var(--cf-vh, 8px)) - 400px), 760px);',
    );
    expect(toShadowCss('width: clamp(120px, 18vw, 260px)')).toBe(
      'width: clamp(120px, 18cqw, 260px)',
    );
  });

  it('leaves identifiers and other units alone', () => {
    const css = '.theorem{width:12px}.item2rem{}.a{animation:x2vh 1s}';
    expect(toShadowCss(css)).toBe(css);
  });

  it('turns width media queries into container queries on the figure, and keeps the others', () => {
    expect(toShadowCss('@media (max-width: 900px) { .a{} }')).toBe(
      '@container cf-figure (max-width: 900px) { .a{} }',
    );
    expect(toShadowCss('@media (min-width:1100px){.a{}}')).toBe(
      '@container cf-figure (min-width: 1100px){.a{}}',
    );
    const other = '@media (pointer: coarse) { .h{} } @media (prefers-reduced-motion: reduce) {}';
    expect(toShadowCss(other)).toBe(other);
  });

  it('leaves no :root, html/body rule, rem, vh or width media query in the app stylesheet', () => {
    const out = toShadowCss(readFileSync('src/styles.css', 'utf8'));
    expect(out).not.toMatch(/:root|\bhtml\s*,\s*body|\d(rem|vh|vw)\b|@media\s*\((max|min)-width/);
    expect(out).toContain('.cf-root.projector');
  });
});

describe('KaTeX’s @font-face rules', () => {
  const css = readFileSync('node_modules/katex/dist/katex.min.css', 'utf8');

  it('are all removed for the shadow root, and the rest is kept', () => {
    const rest = withoutFontFaces(css);
    expect(rest).not.toContain('@font-face');
    expect(rest).toContain('.katex{');
    expect(rest.length).toBeGreaterThan(css.length / 3);
  });

  it('are read as family, style, weight and the woff2 file, one face per rule', () => {
    const faces = fontFaceRules(css);
    expect(faces).toHaveLength(20);
    expect(faces).toContainEqual({
      family: 'KaTeX_Main',
      style: 'normal',
      weight: '400',
      file: 'KaTeX_Main-Regular.woff2',
    });
    expect(faces).toContainEqual({
      family: 'KaTeX_Math',
      style: 'italic',
      weight: '400',
      file: 'KaTeX_Math-Italic.woff2',
    });
    expect(faces.every((f) => f.file.endsWith('.woff2'))).toBe(true);
  });
});
