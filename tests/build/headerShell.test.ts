// @vitest-environment happy-dom
/**
 * index.html's header shell (scripts/header-shell.mjs): a copy of the app's header that names
 * no scene and no state, inert until the app replaces it.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { headerShell, withHeaderShell } from '../../scripts/header-shell.mjs';

/** A header as the app builds it on the last scene, in projector mode. */
function liveHeader(): HTMLElement {
  const header = document.createElement('header');
  header.className = 'app-header';
  header.dataset.h = 's246';
  header.innerHTML =
    '<a class="brand" href="./" data-h="s247">Curves Lab</a>' +
    '<nav class="lecture-nav"><button class="chip nav-prev">←</button>' +
    '<select class="scene-select"><option value="">Contents</option>' +
    '<option value="spline">1. Spline</option><option value="lab" selected>13. Lab</option></select>' +
    '<button class="chip nav-next" disabled>→</button></nav>' +
    '<div class="header-actions"><button class="chip" data-export="png">PNG</button>' +
    '<button class="chip" data-export="print" aria-disabled="true">Print</button>' +
    '<button class="chip" aria-pressed="true">Projector</button></div>';
  return header;
}

describe('headerShell', () => {
  it('is the header, inert and aria-disabled, naming no scene and no state', () => {
    const live = liveHeader();
    const holder = document.createElement('div');
    holder.innerHTML = headerShell(live);
    const shell = holder.firstElementChild!;
    expect(shell.tagName).toBe('HEADER');
    expect(shell.className).toBe('app-header');
    expect(shell.hasAttribute('data-shell')).toBe(true);
    expect(shell.hasAttribute('inert')).toBe(true);
    expect(shell.getAttribute('aria-disabled')).toBe('true');
    expect(shell.querySelector('.brand')!.textContent).toBe('Curves Lab');
    // Every option stays (the menu's width is its widest option's); none is chosen.
    // The first option, the one shown, is empty: it is not the widest.
    expect([...shell.querySelectorAll('option')].map((o) => o.textContent)).toEqual([
      '',
      '1. Spline',
      '13. Lab',
    ]);
    expect(shell.querySelectorAll('[selected]')).toHaveLength(0);
    expect(live.querySelector('option')!.textContent, 'the app’s own menu').toBe('Contents');
    expect(shell.querySelectorAll('[disabled]')).toHaveLength(0);
    expect(shell.hasAttribute('data-h') || shell.querySelector('[data-h]') !== null).toBe(false);
    expect(shell.querySelector('[aria-pressed]')!.getAttribute('aria-pressed')).toBe('false');
    // The exports as the live header shows them while a scene loads.
    expect(
      [...shell.querySelectorAll('[data-export]')].map((b) => b.getAttribute('aria-disabled')),
    ).toEqual(['true', 'true']);
  });

  it('leaves the app’s own header as it was', () => {
    const live = liveHeader();
    const before = live.outerHTML;
    headerShell(live);
    expect(live.outerHTML).toBe(before);
  });

  it('refuses a page without a header', () => {
    expect(() => headerShell(null)).toThrow(/no header/);
  });
});

describe('withHeaderShell', () => {
  const page = '<body>\n    <div id="app" class="app"></div>\n    <noscript>…</noscript>';

  it('puts the shell in the empty app element, and nowhere else', () => {
    expect(withHeaderShell(page, '<header data-shell></header>')).toBe(
      '<body>\n    <div id="app" class="app"><header data-shell></header></div>\n    <noscript>…</noscript>',
    );
  });

  it('refuses a page whose app element is missing or not empty', () => {
    expect(() => withHeaderShell('<body></body>', '<header></header>')).toThrow(/#app/);
    expect(() => withHeaderShell('<div id="app">x</div>', '<header></header>')).toThrow(/#app/);
  });
});

describe('the shell on a dark system (styles.css)', () => {
  /** The declarations of the first rule whose selector is exactly `selector`. */
  const declarations = (css: string, selector: string): Map<string, string> => {
    const at = css.indexOf(`${selector} {`);
    if (at < 0) throw new Error(`styles.css has no rule ${selector}`);
    const body = css.slice(css.indexOf('{', at) + 1, css.indexOf('}', at));
    return new Map(
      body
        .replace(/\/\*[\s\S]*?\*\//g, '')
        .split(';')
        .map((d) => d.trim())
        .filter(Boolean)
        .map((d) => [d.slice(0, d.indexOf(':')).trim(), d.slice(d.indexOf(':') + 1).trim()]),
    );
  };

  it('takes :root.dark’s colours, each as it is there', () => {
    const css = readFileSync(join(__dirname, '../../src/styles.css'), 'utf8');
    const dark = declarations(css, ':root.dark');
    const shell = declarations(
      css,
      ':root:where(:not(.paper-view):has(> body > #app > .app-header[data-shell]))',
    );
    expect(shell.size).toBeGreaterThan(8);
    for (const [name, value] of shell) expect([name, dark.get(name)]).toEqual([name, value]);
    // What the header paints with is among them.
    for (const name of ['--ink', '--panel', '--line', '--page', '--muted', 'color-scheme'])
      expect(shell.has(name), name).toBe(true);
  });
});
