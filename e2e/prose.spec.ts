/**
 * Prose with inline formulas (ui/texText.ts): a formula is never split across two lines, nor
 * parted from the punctuation after it — unless it is wider than its whole column.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, test } from './fixtures';

/** Every inline formula of the scene that wraps although its column could hold it whole. */
function brokenFormulas(page: Page): Promise<string[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('.scene-host .inline-math')].flatMap((math) => {
      // KaTeX's pieces (it may break between them), then the punctuation after the formula,
      // inside its span or right after it.
      const glued = math.lastChild?.nodeType === Node.TEXT_NODE ? [math.lastChild] : [];
      const next = math.nextSibling;
      const punctuation =
        next?.nodeType === Node.TEXT_NODE && /^[,.;:)]/.test(next.textContent!) ? next : null;
      const parts = [...math.querySelectorAll('.katex-html > .katex-base'), ...glued];
      const boxes = parts.map((p) => {
        const range = document.createRange();
        range.selectNode(p);
        return range.getBoundingClientRect();
      });
      if (punctuation) {
        const range = document.createRange();
        range.setStart(punctuation, 0);
        range.setEnd(punctuation, 1);
        boxes.push(range.getBoundingClientRect());
      }
      const wraps = boxes.some((b, i) => i > 0 && b.width > 0 && b.left < boxes[i - 1]!.right - 2);
      let column = math.parentElement!;
      while (getComputedStyle(column).display.startsWith('inline')) column = column.parentElement!;
      const width = boxes.reduce((w, b) => w + b.width, 0);
      return wraps && width < column.clientWidth - 4 ? [math.textContent!.slice(-40)] : [];
    }),
  );
}

const SIZES = [
  { name: '1280×800', viewport: { width: 1280, height: 800 }, projector: false },
  { name: '1920×1080 projector', viewport: { width: 1920, height: 1080 }, projector: true },
  { name: 'a 390 px phone', viewport: { width: 390, height: 844 }, projector: false },
] as const;

for (const size of SIZES) {
  test(`inline formulas stay whole, with their punctuation, at ${size.name}`, async ({ page }) => {
    await page.setViewportSize(size.viewport);
    if (size.projector)
      await page.addInitScript(() =>
        localStorage.setItem('curves-lab:settings', JSON.stringify({ projector: true })),
      );
    for (const scene of ['bezier', 'hermite', 'blending', 'continuity', 'constraints']) {
      await openApp(page, `scene=${scene}`);
      expect(await brokenFormulas(page), `${scene}: formulas split across lines`).toEqual([]);
    }
  });
}

test('on a phone no words are under 12 px: the constraints captions, the badges', async ({
  page,
}) => {
  await page.setViewportSize({ width: 390, height: 844 });
  for (const scene of ['constraints', 'continuity', 'lab']) {
    await openApp(page, `scene=${scene}`);
    const small = await page.evaluate(() => {
      const found: string[] = [];
      const walker = document.createTreeWalker(
        document.querySelector('.scene-host')!,
        NodeFilter.SHOW_TEXT,
      );
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        const el = n.parentElement!;
        // KaTeX sizes its own sub- and superscripts, as TeX does.
        if (!n.textContent!.trim() || el.closest('.katex') || el.getClientRects().length === 0)
          continue;
        const size = parseFloat(getComputedStyle(el).fontSize);
        if (size < 12) found.push(`${size}px “${n.textContent!.trim().slice(0, 30)}”`);
      }
      return found;
    });
    expect(small, `${scene}: text under 12 px`).toEqual([]);
  }
});
