/**
 * Sizes come from the layout and the view fits the figure: a taller window and back leaves
 * every canvas at its first size (app and embed); projector mode, a basis switch and a
 * handle dragged off the canvas all leave every handle on its canvas.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, readNumbers, settled, test } from './fixtures';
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

/** Where a scene shows its canvas only in some states: the practice scene's matching exercise. */
const PLANE_QUERY: Readonly<Partial<Record<string, string>>> = {
  practice: 'scene=practice&kind=matching&seed=7',
};

test.describe('sizes come from the layout', () => {
  for (const id of SCENE_ORDER) {
    test(`${id}: a taller window and back returns every canvas to its first size`, async ({
      page,
    }) => {
      await page.setViewportSize({ width: 1280, height: 800 });
      await openApp(page, PLANE_QUERY[id] ?? `scene=${id}`);
      await frames(page);
      const first = await canvasHeights(page);
      // Every canvas fills a stage out of the flow: its own backing size never props it open.
      const inFlow = await page.evaluate(() =>
        [...document.querySelectorAll('.scene-host canvas:not(.preview)')]
          .filter((c) => getComputedStyle(c).position !== 'absolute')
          .map((c) => c.className),
      );
      expect(inFlow).toEqual([]);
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

interface HandleSpot {
  readonly name: string;
  /** The handle's centre, relative to its canvas's top-left (CSS px). */
  readonly x: number;
  readonly y: number;
  /** Its canvas's size. */
  readonly width: number;
  readonly height: number;
}

/** Every handle of every visible plane and 3D view (app and figures), where it is on its canvas. */
function handleSpots(page: Page): Promise<HandleSpot[]> {
  return page.evaluate(() => {
    const roots: ParentNode[] = [document];
    for (const el of document.querySelectorAll('curves-figure')) {
      if (el.shadowRoot) roots.push(el.shadowRoot);
    }
    return roots.flatMap((root) =>
      // The planes, and each view of a 3D view (its stage holds a canvas and handle buttons).
      [...root.querySelectorAll<HTMLElement>('.plane, .space-stage')]
        .filter((plane) => plane.getClientRects().length > 0)
        .flatMap((plane) => {
          const canvas = plane.querySelector('canvas')!.getBoundingClientRect();
          return [...plane.querySelectorAll<HTMLElement>('.handle')].map((b) => {
            const r = b.getBoundingClientRect();
            return {
              name: b.dataset.handle ?? '?',
              x: Math.round(r.left + r.width / 2 - canvas.left),
              y: Math.round(r.top + r.height / 2 - canvas.top),
              width: Math.round(canvas.width),
              height: Math.round(canvas.height),
            };
          });
        }),
    );
  });
}

/** The handles that are not at least `margin` px inside their canvas, as readable lines. */
function outside(spots: readonly HandleSpot[], margin = 8): string[] {
  return spots
    .filter(
      (s) => s.x < margin || s.y < margin || s.x > s.width - margin || s.y > s.height - margin,
    )
    .map((s) => `${s.name} at (${s.x}, ${s.y}) on ${s.width}×${s.height}`);
}

/** Presses every visible "Fit view" button (app and figures). */
async function fitAll(page: Page): Promise<void> {
  await page.evaluate(() => {
    const roots: ParentNode[] = [document];
    for (const el of document.querySelectorAll('curves-figure')) {
      if (el.shadowRoot) roots.push(el.shadowRoot);
    }
    for (const root of roots) {
      for (const b of root.querySelectorAll<HTMLButtonElement>('.plane .fit-button, .space-fit')) {
        if (b.getClientRects().length > 0) b.click();
      }
    }
  });
  await frames(page);
}

/** The scenes with planes (handles on a world canvas). */
const PLANE_SCENES = SCENE_ORDER.filter((s) => s !== 'summary' && s !== 'bernstein');

test.describe('projector mode refits the view', () => {
  test.use({ viewport: { width: 1920, height: 1080 } });
  for (const id of PLANE_SCENES) {
    test(`${id}: P at 1920×1080 keeps every handle on its canvas, framed as "Fit view" would`, async ({
      page,
    }) => {
      await openApp(page, PLANE_QUERY[id] ?? `scene=${id}`);
      await frames(page);
      expect(outside(await handleSpots(page)), 'before P').toEqual([]);
      for (const mode of ['on', 'off']) {
        await page.keyboard.press('p');
        await expect(page.locator('html')).toHaveClass(
          mode === 'on' ? /projector/ : /^(?!.*projector)/,
        );
        await frames(page);
        const toggled = await handleSpots(page);
        expect(toggled.length).toBeGreaterThan(0);
        expect(outside(toggled), `projector ${mode}`).toEqual([]);
        await fitAll(page);
        expect(toggled, `projector ${mode}: as fitted`).toEqual(await handleSpots(page));
      }
    });
  }

  test('an embedded figure refits when its projector attribute is set', async ({ page }) => {
    await openCoursePage(
      page,
      '<curves-figure scene="hermite" g="0,0;4,0;3,6;3,-6" t="0.3"></curves-figure>',
    );
    await frames(page);
    await page.locator('curves-figure').evaluate((el) => el.setAttribute('projector', ''));
    await frames(page);
    const toggled = await handleSpots(page);
    expect(outside(toggled)).toEqual([]);
    await page.locator('curves-figure').evaluate((el) => {
      const fresh = el.cloneNode() as HTMLElement;
      el.replaceWith(fresh);
    });
    await page.evaluate(
      () => (document.querySelector('curves-figure') as unknown as { ready: Promise<void> }).ready,
    );
    await frames(page);
    expect(toggled).toEqual(await handleSpots(page));
  });
});

test.describe('a basis switch frames the new handles', () => {
  for (const viewport of [
    { width: 1280, height: 800 },
    { width: 390, height: 844 },
  ]) {
    test(`the lab at ${viewport.width}×${viewport.height}: every basis shows all four handles`, async ({
      page,
    }) => {
      await page.setViewportSize(viewport);
      await openApp(page, 'scene=lab');
      const select = page.getByLabel('Basis');
      const seen: Record<string, string[]> = {};
      for (const id of ['catmull-rom', 'bspline', 'hermite', 'bezier', 'bspline', 'catmull-rom']) {
        await select.selectOption(id);
        await frames(page);
        const spots = await handleSpots(page);
        expect(spots.map((s) => s.name)).toHaveLength(4);
        const off = outside(spots);
        if (off.length) seen[id] = off;
      }
      expect(seen).toEqual({});
    });
  }

  test('an embedded lab frames the handles of the basis its attribute asks for', async ({
    page,
  }) => {
    await openCoursePage(page, '<curves-figure scene="lab"></curves-figure>');
    const figure = page.locator('curves-figure');
    for (const id of ['catmull-rom', 'bspline', 'hermite', 'bezier']) {
      await figure.evaluate((el, basis) => el.setAttribute('basis', basis), id);
      await frames(page);
      expect(outside(await handleSpots(page)), id).toEqual([]);
    }
  });
});

test.describe('a dragged handle stays within reach', () => {
  /** The lab's arch: P1 (0, 0) and P4 (5, 0) on one line, P3 at (4, 3). */
  const ARCH = 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25';

  async function centreOf(page: Page, name: string): Promise<{ x: number; y: number }> {
    const box = (await page.locator(`[data-handle="${name}"]`).boundingBox())!;
    return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  }

  /** P3's row of the G matrix on the page. */
  async function p3(page: Page): Promise<number[]> {
    return (await readNumbers(page, 'G'))[2]!;
  }

  test('P3 dragged far above the page and past the right edge stops on the visible canvas', async ({
    page,
  }) => {
    await openApp(page, ARCH);
    const [a, b] = [await centreOf(page, 'P1'), await centreOf(page, 'P4')];
    const scale = (b.x - a.x) / 5;
    const origin = a;
    const canvas = (await page.locator('.curve-view .plane-canvas').first().boundingBox())!;
    const start = await centreOf(page, 'P3');
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    // 166 px above the page's top and far past the canvas's right edge.
    await page.mouse.move(canvas.x + canvas.width + 400, -166, { steps: 10 });
    await page.mouse.up();
    await settled(page);

    const end = await centreOf(page, 'P3');
    const top = Math.max(canvas.y, 0);
    const right = canvas.x + canvas.width;
    // On the canvas, 12 px inside its edges, and stopped at the top or right edge it was
    // pushed against (beside or under the "Fit view" chip in that corner, not beneath it).
    expect(end.y, 'below the canvas top').toBeGreaterThanOrEqual(top + 10);
    expect(end.x, 'left of the canvas edge').toBeLessThanOrEqual(right - 10);
    expect(Math.min(end.y - top, right - end.x), 'at an edge').toBeLessThanOrEqual(14);
    const hit = await page.evaluate(
      ([x, y]) => (document.elementFromPoint(x!, y!) as HTMLElement | null)?.dataset.handle,
      [end.x, end.y],
    );
    expect(hit, 'what is under the pointer at its centre').toBe('P3');
    // G says where it ended: the world point under the handle.
    const [gx, gy] = await p3(page);
    expect(Math.abs(gx! - (end.x - origin.x) / scale)).toBeLessThan(2 / scale);
    expect(Math.abs(gy! - (origin.y - end.y) / scale)).toBeLessThan(2 / scale);

    // Reachable: picked up where it is, it follows the pointer back into the picture.
    await page.mouse.move(end.x, end.y);
    await page.mouse.down();
    await page.mouse.move(start.x, start.y, { steps: 6 });
    await page.mouse.up();
    await settled(page);
    const [bx, by] = await p3(page);
    expect(Math.abs(bx! - 4)).toBeLessThan(2 / scale);
    expect(Math.abs(by! - 3)).toBeLessThan(2 / scale);
  });

  test('with the canvas scrolled half off the window, P1 stops at the window top', async ({
    page,
  }) => {
    await page.setViewportSize({ width: 1280, height: 600 });
    await openApp(page, ARCH);
    const before = (await page.locator('.curve-view .plane-canvas').first().boundingBox())!;
    // The canvas's top above the window (as far as the page scrolls, up to 150 px); P1, at the
    // bottom of the picture, on screen.
    await page.evaluate((dy) => window.scrollBy(0, dy), Math.round(before.y + 150));
    await settled(page);
    const canvas = (await page.locator('.curve-view .plane-canvas').first().boundingBox())!;
    expect(canvas.y).toBeLessThan(-30);
    const start = await centreOf(page, 'P1');
    expect(start.y).toBeGreaterThan(20);
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    await page.mouse.move(start.x, -300, { steps: 8 });
    await page.mouse.up();
    await settled(page);
    const end = await centreOf(page, 'P1');
    expect(end.y).toBeGreaterThanOrEqual(10);
    expect(end.y).toBeLessThanOrEqual(14);
    expect(Math.abs(end.x - start.x)).toBeLessThan(2);
    // Still inside the canvas, below its hidden top, and G says it went up.
    const [gx, gy] = (await readNumbers(page, 'G'))[0]!;
    expect(Math.abs(gx!)).toBeLessThan(0.05);
    expect(gy).toBeGreaterThan(0);
  });

  test('a handle walked off the canvas with the arrow keys is followed', async ({ page }) => {
    await openApp(page, ARCH);
    const p3Button = page.locator('[data-handle="P3"]');
    await p3Button.focus();
    for (let i = 0; i < 30; i++) await page.keyboard.press('Shift+ArrowUp');
    await settled(page);
    expect(outside(await handleSpots(page)).filter((s) => s.startsWith('P3 '))).toEqual([]);
    const [gx, gy] = await p3(page);
    expect(gx).toBe(4);
    expect(gy).toBeGreaterThan(10);
  });
});

test('a view the student zoomed keeps its scale through projector mode and a new window size', async ({
  page,
}) => {
  await openApp(page, 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.25');
  const span = async (): Promise<number> => {
    const [a, b] = [
      (await page.locator('[data-handle="P1"]').boundingBox())!,
      (await page.locator('[data-handle="P4"]').boundingBox())!,
    ];
    return b.x - a.x;
  };
  const fittedSpan = await span();
  const canvas = (await page.locator('.curve-view .plane-canvas').boundingBox())!;
  await page.mouse.move(canvas.x + canvas.width / 2, canvas.y + canvas.height / 2);
  await page.mouse.wheel(0, 200);
  await frames(page);
  const zoomed = await span();
  expect(Math.abs(zoomed - fittedSpan)).toBeGreaterThan(20);
  await page.keyboard.press('p');
  await frames(page);
  await page.setViewportSize({ width: 1100, height: 760 });
  await frames(page);
  expect(Math.abs((await span()) - zoomed)).toBeLessThan(1);
  // "Fit view" frames it again, and from then on it follows the window.
  await page.locator('.curve-view .fit-button').click();
  await frames(page);
  const refitted = await span();
  await page.setViewportSize({ width: 1280, height: 800 });
  await frames(page);
  expect(Math.abs((await span()) - refitted)).toBeGreaterThan(1);
  expect(outside(await handleSpots(page))).toEqual([]);
});
