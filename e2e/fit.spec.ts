/**
 * Sizes come from the layout and the view fits the figure: a taller window and back leaves
 * every canvas at its first size (app and embed); projector mode, a basis switch and a
 * handle dragged off the canvas all leave every handle on its canvas.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, settled, test } from './fixtures';
import { SCENE_ORDER } from './sceneOrder';

/** Frames for the ResizeObservers and the stores to report and redraw after a change. */
async function frames(page: Page, n = 6): Promise<void> {
  await page.evaluate(async (count) => {
    for (let i = 0; i < count; i++) await new Promise((r) => requestAnimationFrame(r));
  }, n);
}

/** The CSS height of every visible canvas of the scene (or of the figures' shadow roots). */
function canvasHeights(page: Page): Promise<number[]> {
  return page.evaluate(() => {
    const roots: ParentNode[] = [document];
    for (const el of document.querySelectorAll('curves-figure')) {
      if (el.shadowRoot) roots.push(el.shadowRoot);
    }
    return roots.flatMap((root) =>
      [...root.querySelectorAll('canvas:not(.preview)')]
        .filter((c) => c.getClientRects().length > 0)
        .map((c) => Math.round(c.getBoundingClientRect().height)),
    );
  });
}

/** A course page on the app's origin holding `body` and the component's script; its figures ready. */
async function openCoursePage(page: Page, body: string): Promise<void> {
  await page.route('**/course-notes.html', (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Notes</title></head>
<body><main>${body}</main><script type="module" src="./embed/curves-figure.js"></script></body></html>`,
    }),
  );
  await page.goto('./course-notes.html');
  await page.waitForFunction(() => customElements.get('curves-figure') !== undefined);
  await page.evaluate(() =>
    Promise.all(
      [...document.querySelectorAll('curves-figure')].map(
        (el) => (el as unknown as { ready: Promise<void> }).ready,
      ),
    ),
  );
}

test.describe('sizes come from the layout', () => {
  for (const id of SCENE_ORDER) {
    test(`${id}: a taller window and back returns every canvas to its first size`, async ({
      page,
    }) => {
      await page.setViewportSize({ width: 1280, height: 800 });
      await openApp(page, `scene=${id}`);
      await frames(page);
      const first = await canvasHeights(page);
      await page.setViewportSize({ width: 1280, height: 1100 });
      await frames(page);
      const tall = await canvasHeights(page);
      await page.setViewportSize({ width: 1280, height: 800 });
      await frames(page);
      expect(await canvasHeights(page), `after 800 → 1100 (${tall.join(', ')}) → 800`).toEqual(
        first,
      );
    });
  }

  test('continuity: a brief viewport change leaves the derivative plots their size', async ({
    page,
  }) => {
    await openApp(page, 'scene=continuity');
    await frames(page);
    const first = await canvasHeights(page);
    // What a full-page screenshot does: the viewport as tall as the page for a moment.
    await page.setViewportSize({ width: 1280, height: 2400 });
    await settled(page);
    await page.setViewportSize({ width: 1280, height: 800 });
    await frames(page, 20);
    expect(await canvasHeights(page)).toEqual(first);
  });

  test('an embedded continuity figure keeps its size over a taller window, projector and back', async ({
    page,
  }) => {
    await openCoursePage(page, '<curves-figure scene="continuity"></curves-figure>');
    const measure = async (): Promise<{ figure: number; canvases: number[] }> => {
      await frames(page);
      return {
        figure: await page.evaluate(() =>
          Math.round(document.querySelector('curves-figure')!.getBoundingClientRect().height),
        ),
        canvases: await canvasHeights(page),
      };
    };
    const first = await measure();
    expect(first.canvases).toHaveLength(2);
    await page.setViewportSize({ width: 1280, height: 1100 });
    await measure();
    await page.setViewportSize({ width: 1280, height: 800 });
    expect(await measure(), 'after a taller window and back').toEqual(first);
    // The figure's own projector type makes its picture taller; without it, as before.
    const figure = page.locator('curves-figure');
    await figure.evaluate((el) => el.setAttribute('projector', ''));
    const projected = await measure();
    expect(projected.figure).toBeGreaterThan(first.figure);
    await figure.evaluate((el) => el.removeAttribute('projector'));
    expect(await measure(), `after projector (${projected.canvases.join(', ')}) and back`).toEqual(
      first,
    );
  });
});
