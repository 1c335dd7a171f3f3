/**
 * The header's exports on every scene: PNG and SVG hold every canvas the scene shows,
 * composed into one picture; TeX holds every matrix once, with the lecture's names, and
 * compiles in LaTeX (pdflatex, in colour with amsmath + xcolor, plain with amsmath alone);
 * an action that cannot act says why; on a phone the actions are in one menu that works
 * by touch and from the keyboard.
 */
import { readFileSync } from 'node:fs';
import type { Download, Page } from '@playwright/test';
import { LIGHT_THEME } from '../src/render/palette';
import { expect, openApp, parseBmatrix, test, texNumber } from './fixtures';
import { compileLatex, latexMissing } from './latex';
import type { SceneId } from './sceneOrder';

/** Every scene with a figure, and how many canvases it shows on a 1280 × 800 screen. */
const CANVASES: Partial<Record<SceneId, number>> = {
  spline: 1,
  representations: 3,
  cubic: 1,
  constraints: 2,
  hermite: 2,
  blending: 4,
  continuity: 2,
  bezier: 1,
  bernstein: 1,
  lab: 2,
};

/** The TeX names of a curve's matrix panel, in basis `sub` (`t` is the scene's t). */
const panelNames = (sub: string, t: string): Record<string, string> => ({
  T: `\\mathbf{T}(${t})`,
  M: `\\mathbf{M}_${sub.length > 1 ? `{${sub}}` : sub}`,
  G: `\\mathbf{G}_${sub.length > 1 ? `{${sub}}` : sub}`,
  C: '\\mathbf{C}',
  Q: `\\mathbf{Q}(${t})`,
});

/**
 * Every scene with matrices (and two states with fractions and a third coordinate): each
 * `[data-matrix]` it shows and its name in the TeX (`t` is the scene's t).
 */
const TEX_CASES: readonly {
  scene: SceneId;
  query: string;
  names: (t: string) => Record<string, string>;
}[] = [
  {
    scene: 'cubic',
    query: 'scene=cubic',
    names: (t) => ({
      T: `\\mathbf{T}(${t})`,
      C: '\\mathbf{C}',
      Q: `\\mathbf{Q}(${t})`,
      "T'": `\\mathbf{T}'(${t})`,
      "Q'": `\\mathbf{Q}'(${t})`,
    }),
  },
  { scene: 'constraints', query: 'scene=constraints', names: () => CONSTRAINT_NAMES },
  // Thirds: fractions in A and M, set with a stretched row height.
  {
    scene: 'constraints',
    query: 'scene=constraints&c=v0,v1/3,v2/3,v1',
    names: () => CONSTRAINT_NAMES,
  },
  { scene: 'hermite', query: 'scene=hermite', names: (t) => panelNames('h', t) },
  // The blending scene shows no T: its t is given.
  { scene: 'blending', query: 'scene=blending&t=0.3', names: () => ({ Q: '\\mathbf{Q}(0.3)' }) },
  {
    scene: 'bezier',
    query: 'scene=bezier',
    names: (t) => ({
      Gh: '\\mathbf{G}_h',
      Mhb: '\\mathbf{M}_{hb}',
      G: '\\mathbf{G}_b',
      Mh: '\\mathbf{M}_h',
      M: '\\mathbf{M}_b',
      T: `\\mathbf{T}(${t})`,
      C: '\\mathbf{C}',
      Q: `\\mathbf{Q}(${t})`,
    }),
  },
  { scene: 'lab', query: 'scene=lab', names: (t) => panelNames('b', t) },
  { scene: 'lab', query: 'scene=lab&basis=catmull-rom&dim=3', names: (t) => panelNames('cr', t) },
];
const CONSTRAINT_NAMES = { A: '\\mathbf{A}', M: '\\mathbf{M}' };

const NO_MATRICES: readonly SceneId[] = [
  'spline',
  'representations',
  'continuity',
  'bernstein',
  'summary',
];

const action = (page: Page, name: string) => page.locator(`[data-export="${name}"]`);

async function downloaded(page: Page, click: () => Promise<void>): Promise<Download> {
  const [download] = await Promise.all([page.waitForEvent('download'), click()]);
  return download;
}

const bytesOf = async (d: Download): Promise<Buffer> => readFileSync((await d.path())!);

/** The SVG's parts: each group's box, and its longest run of stroked line segments. */
async function svgFacts(page: Page, svg: string) {
  return page.evaluate(
    ([text, gridColors]) => {
      const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
      const root = doc.documentElement;
      const parts = [...doc.querySelectorAll('g.figure-part')].map((g) => {
        const [x, y] = (/translate\(([-\d.]+) ([-\d.]+)\)/.exec(g.getAttribute('transform')!) ?? [])
          .slice(1)
          .map(Number);
        const clip = doc.getElementById(/url\(#(.+)\)/.exec(g.getAttribute('clip-path')!)![1]!);
        const rect = clip!.querySelector('rect')!;
        // The drawing: stroked line segments that are not the grid (a curve, a plot line,
        // a level set), counted over its paths.
        let segments = 0;
        for (const p of g.querySelectorAll('path[fill="none"]')) {
          if (gridColors.includes(p.getAttribute('stroke') ?? '')) continue;
          segments = Math.max(segments, (p.getAttribute('d')?.match(/L/g) ?? []).length);
        }
        return {
          x: x!,
          y: y!,
          width: Number(rect.getAttribute('width')),
          height: Number(rect.getAttribute('height')),
          segments,
        };
      });
      return {
        errors: doc.getElementsByTagName('parsererror').length,
        width: Number(root.getAttribute('width')),
        height: Number(root.getAttribute('height')),
        title: doc.querySelector('title')?.textContent,
        parts,
      };
    },
    [svg, [LIGHT_THEME.gridMinor, LIGHT_THEME.gridMajor, LIGHT_THEME.axis]] as const,
  );
}

/** The PNG decoded: its size, and per box (CSS px, drawn at 2×) the pixels of real ink. */
async function pngFacts(
  page: Page,
  png: Buffer,
  boxes: readonly { x: number; y: number; width: number; height: number }[],
) {
  return page.evaluate(
    async ([base64, parts]) => {
      const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const ctx = canvas.getContext('2d')!;
      ctx.drawImage(bitmap, 0, 0);
      // Ink: dark or saturated pixels (curves, points, labels), not the light grey grid.
      const ink = parts.map((b) => {
        const data = ctx.getImageData(b.x * 2, b.y * 2, b.width * 2, b.height * 2).data;
        let n = 0;
        for (let i = 0; i < data.length; i += 4) {
          const [r, g, bl] = [data[i]!, data[i + 1]!, data[i + 2]!];
          if (Math.max(r, g, bl) < 110 || Math.max(r, g, bl) - Math.min(r, g, bl) > 60) n++;
        }
        return n;
      });
      return { width: bitmap.width, height: bitmap.height, head: [...bytes.slice(0, 8)], ink };
    },
    [png.toString('base64'), boxes] as const,
  );
}

/** The canvases the scene shows, as boxes on the page. */
const shownCanvases = (page: Page) =>
  page.locator('.scene-host canvas').evaluateAll((cs) =>
    cs
      .filter((c) => c.getClientRects().length > 0)
      .map((c) => c.getBoundingClientRect())
      .map((r) => ({ left: r.left, top: r.top, width: r.width, height: r.height })),
  );

test.describe('PNG and SVG: every canvas of the scene in one picture', () => {
  for (const [scene, count] of Object.entries(CANVASES)) {
    test(`${scene}: the SVG holds the drawings of its ${count} canvas(es), the PNG the same at 2×`, async ({
      page,
    }) => {
      await openApp(page, `scene=${scene}`);
      const canvases = await shownCanvases(page);
      expect(canvases).toHaveLength(count);
      await expect(action(page, 'png')).not.toHaveAttribute('aria-disabled', /.*/);

      const svgDownload = await downloaded(page, () => action(page, 'svg').click());
      expect(svgDownload.suggestedFilename()).toBe(`curves-lab-${scene}.svg`);
      const svg = (await bytesOf(svgDownload)).toString('utf8');
      const facts = await svgFacts(page, svg);
      expect(facts.errors).toBe(0);
      expect(facts.title).toMatch(/^Curves Lab — /);
      expect(facts.parts).toHaveLength(count);
      // Each canvas at its size on the page, and each holds a drawing of 40 segments or more.
      const sizes = (list: readonly { width: number; height: number }[]) =>
        list.map((b) => `${Math.round(b.width)}×${Math.round(b.height)}`).sort();
      expect(sizes(facts.parts)).toEqual(sizes(canvases));
      for (const part of facts.parts) expect(part.segments).toBeGreaterThanOrEqual(40);
      // As wide as the canvases stand on the page; rows of canvases one under the other.
      const left = Math.min(...canvases.map((c) => c.left));
      const right = Math.max(...canvases.map((c) => c.left + c.width));
      expect(Math.abs(facts.width - (right - left))).toBeLessThanOrEqual(1);
      expect(facts.height).toBeGreaterThanOrEqual(
        Math.round(Math.max(...canvases.map((c) => c.height))),
      );

      const pngDownload = await downloaded(page, () => action(page, 'png').click());
      expect(pngDownload.suggestedFilename()).toBe(`curves-lab-${scene}.png`);
      const png = await pngFacts(page, await bytesOf(pngDownload), facts.parts);
      expect(png.head).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
      expect({ width: png.width, height: png.height }).toEqual({
        width: facts.width * 2,
        height: facts.height * 2,
      });
      // Not blank anywhere: every canvas's box in the PNG has its curves' ink.
      for (const ink of png.ink) expect(ink).toBeGreaterThan(400);
    });
  }
});

/** The entries of the snippet's align*: symbol, what it equals, and its bmatrix. */
function entries(tex: string): { symbol: string; lines: string[]; value: string }[] {
  const body = /\\begin\{align\*\}\n([\s\S]*?)\n\\end\{align\*\}/.exec(tex)?.[1];
  if (body === undefined) throw new Error(`no align* in:\n${tex}`);
  const out: { symbol: string; lines: string[]; value: string }[] = [];
  for (const line of body.split(/\s*\\\\(?:\[[^\]]*\])?\n/)) {
    const at = line.indexOf('&=');
    const head = line.slice(0, at).trim();
    if (head) out.push({ symbol: head, lines: [line], value: '' });
    else out[out.length - 1]!.lines.push(line);
  }
  for (const e of out) {
    const all = e.lines.join(' ');
    e.value = all.slice(all.lastIndexOf('\\begin{bmatrix}'));
  }
  return out;
}

async function copyTex(page: Page, which: 'tex-color' | 'tex-plain'): Promise<string> {
  await page.evaluate(() => navigator.clipboard.writeText(''));
  await page.locator('.tex-toggle').click();
  await action(page, which).click();
  const notice = which === 'tex-plain' ? 'as LaTeX, plain' : 'as LaTeX in colour';
  await expect(page.locator('.notice').last()).toContainText(`on the clipboard ${notice}`);
  await expect.poll(() => page.evaluate(() => navigator.clipboard.readText())).not.toBe('');
  return page.evaluate(() => navigator.clipboard.readText());
}

test.describe('TeX: every matrix once, with its name, compiled by pdflatex', () => {
  test.use({ permissions: ['clipboard-read', 'clipboard-write'] });

  for (const { query, names } of TEX_CASES) {
    test(`${query}: colour and plain compile; each matrix once, as the page shows it`, async ({
      page,
    }) => {
      await openApp(page, query);
      const shown = await page.locator('[data-matrix]').evaluateAll((els) =>
        els.map((el) => ({
          name: (el as HTMLElement).dataset.matrix!,
          tex: el.querySelector('annotation')!.textContent!,
        })),
      );
      const tMatrix = shown.find((m) => m.name === 'T');
      const t = tMatrix ? parseBmatrix(tMatrix.tex)[0]![2]! : '';
      const symbolOf = names(t);

      const color = await copyTex(page, 'tex-color');
      const plain = await copyTex(page, 'tex-plain');
      expect(color).toContain('\\textcolor[HTML]{');
      expect(color).not.toMatch(/\\textcolor\{#|\\mathbf\{(Gh|Mh|Mhb)\}/);
      expect(plain).not.toMatch(/\\textcolor|\\color/);
      expect(plain).not.toMatch(/\\mathbf\{(Gh|Mh|Mhb)\}/);

      // Each matrix once: one entry per name, in the order the page first shows them.
      const list = entries(plain);
      const expected = [...new Set(shown.map((m) => symbolOf[m.name]))];
      expect(list.map((e) => e.symbol)).toEqual(expected);
      expect(entries(color).map((e) => e.symbol)).toEqual(expected);
      // And each as the page typesets it.
      for (const m of shown) {
        const entry = list.find((e) => e.symbol === symbolOf[m.name]);
        const numbers = (tex: string) => parseBmatrix(tex).map((row) => row.map(texNumber));
        expect(numbers(entry!.value), `${m.name}`).toEqual(numbers(m.tex));
      }

      const missing = latexMissing();
      test.skip(missing !== undefined, missing);
      const inColour = compileLatex(color, ['amsmath', 'xcolor']);
      expect(inColour.ok, inColour.errors).toBe(true);
      // The plain snippet needs no xcolor at all.
      const alone = compileLatex(plain, ['amsmath']);
      expect(alone.ok, alone.errors).toBe(true);
    });
  }

  test('blending: one Q(t), as the Hermite sum and as the Bernstein sum', async ({ page }) => {
    await openApp(page, 'scene=blending&t=0.3');
    const list = entries(await copyTex(page, 'tex-plain'));
    expect(list).toHaveLength(1);
    expect(list[0]!.symbol).toBe('\\mathbf{Q}(0.3)');
    // Q(0.3) &= 0.784 P1 + … \\ &= 0.343 P1 + … \\ &= [2.548  3.106]
    expect(list[0]!.lines).toHaveLength(3);
    expect(list[0]!.lines[0]).toContain('0.784\\,\\mathbf{P}_{1}');
    expect(list[0]!.lines[1]).toContain('0.343\\,\\mathbf{P}_{1}');
    expect(parseBmatrix(list[0]!.value).map((r) => r.map(texNumber))).toEqual([[2.548, 3.106]]);
  });
});

test.describe('an action that cannot act says why', () => {
  const reason = async (page: Page, name: string): Promise<string> => {
    const button = action(page, name);
    await expect(button).toHaveAttribute('aria-disabled', 'true');
    const title = (await button.getAttribute('title')) ?? '';
    const described = await button.getAttribute('aria-describedby');
    expect(title.length).toBeGreaterThan(10);
    // The same words as its accessible description.
    await expect(button).toHaveAccessibleDescription(title);
    expect(await page.locator(`[id="${described}"]`).textContent()).toBe(title);
    return title;
  };

  test('TeX on the scenes without matrices, PNG and SVG on the summary', async ({ page }) => {
    for (const scene of NO_MATRICES) {
      await openApp(page, `scene=${scene}`);
      expect(await reason(page, 'tex')).toMatch(/shows no matrices/);
      if (scene === 'summary') {
        expect(await reason(page, 'png')).toBe('This scene has no figure to export as a picture.');
        expect(await reason(page, 'svg')).toBe('This scene has no figure to export as a picture.');
      } else {
        await expect(action(page, 'png')).not.toHaveAttribute('aria-disabled', /.*/);
      }
    }
    // Pressed anyway (a touch screen has no tooltips): the reason as a notice, no menu.
    // (force: Playwright waits for an aria-disabled button to be enabled; a hand does not.)
    await action(page, 'tex').click({ force: true });
    await expect(page.locator('.notice').last()).toHaveText(
      /This scene shows no matrices, so there is no TeX to export\./,
    );
    await expect(page.locator('.tex-menu')).not.toHaveClass(/open/);
  });

  test('the contents: nothing to embed or export, each action says so', async ({ page }) => {
    await openApp(page);
    expect(await reason(page, 'embed')).toMatch(/open a scene first/);
    expect(await reason(page, 'png')).toMatch(/no figure to export: open a scene first/);
    expect(await reason(page, 'tex')).toMatch(/no matrices: open a scene first/);
    // The actions come alive with a scene.
    await page.locator('.scene-select').selectOption('hermite');
    await page.waitForSelector('html[data-ready="true"]');
    for (const name of ['embed', 'png', 'svg', 'tex'])
      await expect(action(page, name)).not.toHaveAttribute('aria-disabled', /.*/);
  });
});

test.describe('on a phone: one Export menu', () => {
  test.use({
    viewport: { width: 390, height: 844 },
    isMobile: true,
    hasTouch: true,
    permissions: ['clipboard-read', 'clipboard-write'],
  });

  test('by touch: the menu opens, PNG downloads, the menu closes', async ({ page }) => {
    await openApp(page, 'scene=bezier');
    const toggle = page.locator('.export-toggle');
    await expect(toggle).toBeVisible();
    await expect(toggle).toHaveAccessibleName('Export');
    await expect(action(page, 'png')).toBeHidden();
    await toggle.tap();
    await expect(toggle).toHaveAttribute('aria-expanded', 'true');
    for (const [name, text] of [
      ['embed', 'Embed in a course page…'],
      ['png', 'Download PNG image'],
      ['svg', 'Download SVG drawing'],
      ['tex-color', 'Copy TeX in colour'],
      ['tex-plain', 'Copy TeX, plain'],
    ] as const) {
      await expect(action(page, name)).toBeVisible();
      expect(await action(page, name).innerText()).toBe(text);
      // Large enough for a finger.
      expect((await action(page, name).boundingBox())!.height).toBeGreaterThanOrEqual(44);
    }
    const download = await downloaded(page, () => action(page, 'png').tap());
    expect(download.suggestedFilename()).toBe('curves-lab-bezier.png');
    const png = await pngFacts(page, await bytesOf(download), []);
    const [canvas] = await shownCanvases(page);
    expect(png.width).toBe(Math.round(canvas!.width) * 2);
    await expect(toggle).toHaveAttribute('aria-expanded', 'false');
    await expect(action(page, 'png')).toBeHidden();
    // A tap elsewhere closes an open menu.
    await toggle.tap();
    const intro = page.locator('.scene-intro p').first();
    const box = (await intro.boundingBox())!;
    // A tap on the page to the right of the menu.
    await page.touchscreen.tap(box.x + box.width - 8, box.y + 8);
    await expect(toggle).toHaveAttribute('aria-expanded', 'false');
  });

  test('an item that cannot act says why under its name (no tooltips on a touch screen)', async ({
    page,
  }) => {
    await openApp(page, 'scene=summary');
    await page.locator('.export-toggle').tap();
    const png = action(page, 'png');
    await expect(png).toHaveAttribute('aria-disabled', 'true');
    expect(await png.innerText()).toBe(
      'Download PNG image\nThis scene has no figure to export as a picture.',
    );
    await expect(png).toHaveAccessibleName('Download PNG image of the figure');
    await expect(png).toHaveAccessibleDescription(
      'This scene has no figure to export as a picture.',
    );
    // A tap on it downloads nothing and leaves the menu open, its reason in view.
    let downloads = 0;
    page.on('download', () => downloads++);
    await png.tap({ force: true });
    await expect(page.locator('.export-toggle')).toHaveAttribute('aria-expanded', 'true');
    expect(downloads).toBe(0);
    // Embed still acts: the dialog opens.
    await action(page, 'embed').tap();
    await expect(page.locator('dialog[open]')).toBeVisible();
  });

  test('the figure stacked as the page stacks it', async ({ page }) => {
    await openApp(page, 'scene=hermite');
    const canvases = await shownCanvases(page);
    expect(canvases).toHaveLength(2);
    await page.locator('.export-toggle').tap();
    const download = await downloaded(page, () => action(page, 'svg').tap());
    const facts = await svgFacts(page, (await bytesOf(download)).toString('utf8'));
    // One above the other, 16 px apart (the page's text between them is left out).
    const [a, b] = facts.parts;
    // Each at its own indent on the page (the plot sits inside its panel's padding).
    const left = Math.min(...canvases.map((c) => c.left));
    expect([a!.x, b!.x]).toEqual(canvases.map((c) => Math.round(c.left - left)));
    expect(b!.y - (a!.y + a!.height)).toBeGreaterThanOrEqual(16);
    expect(b!.y - (a!.y + a!.height)).toBeLessThan(60);
    expect(facts.width).toBe(Math.round(Math.max(...canvases.map((c) => c.left + c.width)) - left));
  });

  test('from the keyboard: Enter opens, arrows move, Enter acts, Escape closes', async ({
    page,
  }) => {
    await openApp(page, 'scene=hermite');
    const toggle = page.locator('.export-toggle');
    await toggle.focus();
    await page.keyboard.press('Enter');
    await expect(action(page, 'embed')).toBeFocused();
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press('ArrowDown');
    await expect(action(page, 'svg')).toBeFocused();
    // In the open menu, ← and → do not leave the scene.
    await page.keyboard.press('ArrowRight');
    await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'hermite');
    await expect(action(page, 'svg')).toBeFocused();
    const download = await downloaded(page, () => page.keyboard.press('Enter'));
    expect(download.suggestedFilename()).toBe('curves-lab-hermite.svg');
    await expect(toggle).toBeFocused();
    await expect(toggle).toHaveAttribute('aria-expanded', 'false');
    // TeX from the menu, plain, compiled.
    await page.keyboard.press('Enter');
    // ↑ wraps to the last action, Print; one more is TeX, plain.
    await page.keyboard.press('ArrowUp');
    await expect(action(page, 'print')).toBeFocused();
    await page.keyboard.press('ArrowUp');
    await expect(action(page, 'tex-plain')).toBeFocused();
    await page.keyboard.press('Enter');
    await expect(page.locator('.notice').last()).toContainText('on the clipboard as LaTeX, plain');
    const plain = await page.evaluate(() => navigator.clipboard.readText());
    expect(entries(plain).map((e) => e.symbol)).toEqual([
      '\\mathbf{T}(0.3)',
      '\\mathbf{M}_h',
      '\\mathbf{G}_h',
      '\\mathbf{C}',
      '\\mathbf{Q}(0.3)',
    ]);
    // Escape closes, and focus returns to the menu's button.
    await page.keyboard.press('Enter');
    await expect(toggle).toHaveAttribute('aria-expanded', 'true');
    await page.keyboard.press('Escape');
    await expect(toggle).toHaveAttribute('aria-expanded', 'false');
    await expect(toggle).toBeFocused();
    const missing = latexMissing();
    test.skip(missing !== undefined, missing);
    const compiled = compileLatex(plain, ['amsmath']);
    expect(compiled.ok, compiled.errors).toBe(true);
  });
});
