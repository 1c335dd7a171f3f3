/**
 * `<curves-figure>` on a course page of another origin, with hostile CSS:
 * two figures render their own numbers, independently; the page's text is
 * untouched; attributes drive the figure and read back; removing a figure
 * leaves no listener, observer or animation frame behind. And the iframe
 * embed under `sandbox="allow-scripts"` renders and reports its height.
 */
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Locator, Page } from '@playwright/test';
import { expect, parseBmatrix, sharedPageTest, test, texNumber } from './fixtures';

const HOSTILE_CSS = '* { all: revert; font-size: 40px; } canvas { display: none }';

function appUrl(path: string): string {
  return new URL(path, test.info().project.use.baseURL).href;
}

/**
 * The course pages come from a second tiny server on another port: another
 * origin, on the same loopback address as the app (a page Playwright made up
 * would count as public, and Chromium keeps public pages from loopback ones).
 */
const pages = new Map<string, string>();
let server: Server | undefined;
let hostOrigin = '';

test.beforeAll(async () => {
  server = createServer((req, res) => {
    const path = (req.url ?? '').split('?')[0] ?? '';
    const body = pages.get(path);
    // The browser's own favicon request is no page's error.
    if (path === '/favicon.ico') res.writeHead(204).end();
    else if (body === undefined) res.writeHead(404).end();
    else res.writeHead(200, { 'content-type': 'text/html; charset=utf-8' }).end(body);
  });
  await new Promise<void>((resolve) => server!.listen(0, '127.0.0.1', resolve));
  hostOrigin = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
});
test.afterAll(async () => {
  await new Promise<void>((resolve) => (server ? server.close(() => resolve()) : resolve()));
});

/** Serves `html` as a course page and opens it. */
async function openPage(page: Page, html: string): Promise<void> {
  const path = `/course/${pages.size + 1}.html`;
  pages.set(path, html);
  await page.goto(`${hostOrigin}${path}`);
}

async function openHost(page: Page, body: string, head = ''): Promise<void> {
  await openPage(
    page,
    `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Course page</title>
<style>${HOSTILE_CSS}</style>${head}</head><body>${body}
<script type="module" src="${appUrl('embed/curves-figure.js')}"></script></body></html>`,
  );
  expect(new URL(hostOrigin).origin).not.toBe(new URL(appUrl('./')).origin);
  await page.waitForFunction(() => customElements.get('curves-figure') !== undefined);
}

/** Waits until every figure on the page has drawn with its fonts. */
async function figuresReady(page: Page): Promise<void> {
  await page.evaluate(() =>
    Promise.all(
      [...document.querySelectorAll('curves-figure')].map(
        (el) => (el as unknown as { ready: Promise<void> }).ready,
      ),
    ),
  );
}

/** A matrix of one figure, read from the TeX KaTeX keeps in its MathML (inside the shadow root). */
async function matrixOf(figure: Locator, name: string): Promise<number[][]> {
  const tex = await figure
    .locator(`[data-matrix="${name}"] annotation[encoding="application/x-tex"]`)
    .first()
    .textContent();
  if (tex === null) throw new Error(`no TeX in [data-matrix="${name}"]`);
  return parseBmatrix(tex).map((row) => row.map(texNumber));
}

type Mat = number[][];
const mul = (a: Mat, b: Mat): Mat =>
  a.map((row) => b[0]!.map((_, j) => row.reduce((sum, v, k) => sum + v * b[k]![j]!, 0)));
const M_H: Mat = [
  [2, -2, 1, 1],
  [-3, 3, -2, -1],
  [0, 0, 1, 0],
  [1, 0, 0, 0],
];
const M_B: Mat = [
  [-1, 3, -3, 1],
  [3, -6, 3, 0],
  [-3, 3, 0, 0],
  [1, 0, 0, 0],
];

function expectClose(actual: Mat, expected: Mat, what: string, tol = 0.0005 + 1e-9): void {
  expect(actual.length, `${what}: rows`).toBe(expected.length);
  actual.forEach((row, i) =>
    row.forEach((v, j) =>
      expect(
        Math.abs(v - expected[i]![j]!),
        `${what}[${i + 1}][${j + 1}] = ${v}`,
      ).toBeLessThanOrEqual(tol),
    ),
  );
}

async function drag(page: Page, handle: Locator, dx: number, dy: number): Promise<void> {
  const box = await handle.boundingBox();
  if (!box) throw new Error('handle not visible');
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 6 });
  await page.mouse.up();
}

const TWO_FIGURES = `<p id="host-text">Week 3 — Hermite and Bezier curves</p>
<curves-figure id="hermite" scene="hermite" g="0,0;4,0;3,6;3,-6" t="0.3"></curves-figure>
<p id="between">Between the figures.</p>
<curves-figure id="bezier" scene="bezier" g="0,0;1,3;4,3;5,0" t="0.5" parts="curve matrices"></curves-figure>`;

sharedPageTest(
  'two figures on a hostile page of another origin render their own numbers, independently',
  async ({ page }) => {
    await openHost(page, TWO_FIGURES);
    await figuresReady(page);
    const hermite = page.locator('#hermite');
    const bezier = page.locator('#bezier');

    // Each shows the state its attributes give, with C = M·G and Q = T·C.
    const gH = [
      [0, 0],
      [4, 0],
      [3, 6],
      [3, -6],
    ];
    const gB = [
      [0, 0],
      [1, 3],
      [4, 3],
      [5, 0],
    ];
    expect(await matrixOf(hermite, 'G')).toEqual(gH);
    expect(await matrixOf(hermite, 'M')).toEqual(M_H);
    expectClose(await matrixOf(hermite, 'C'), mul(M_H, gH), 'hermite C');
    expectClose(await matrixOf(hermite, 'Q'), [[1.116, 1.26]], 'hermite Q(0.3)');
    expect(await matrixOf(bezier, 'G')).toEqual(gB);
    expect(await matrixOf(bezier, 'M')).toEqual(M_B);
    expectClose(await matrixOf(bezier, 'Q'), [[2.5, 2.25]], 'bezier Q(0.5)');
    // parts="curve matrices": no plot, no controls in the second figure.
    await expect(bezier.locator('.blending-plot')).toHaveCount(0);
    await expect(bezier.locator('.toolbar')).toHaveCount(0);
    await expect(hermite.locator('.blending-plot')).toHaveCount(1);

    // The page's CSS does not reach in: canvases show, type is the figure's own size.
    for (const figure of [hermite, bezier]) {
      const canvas = figure.locator('canvas.plane-canvas');
      await expect(canvas).toBeVisible();
      const box = await canvas.boundingBox();
      expect(box!.width).toBeGreaterThan(300);
      expect(box!.height).toBeGreaterThan(200);
      const rootSize = await figure
        .locator('.cf-root')
        .evaluate((el) => getComputedStyle(el).fontSize);
      expect(rootSize).toBe('15px');
    }
    // …and the canvas is drawn: the curve's ink is there, not just the background.
    const inked = await page.evaluate(() => {
      const canvas = document
        .querySelector('#bezier')!
        .shadowRoot!.querySelector('canvas.plane-canvas') as HTMLCanvasElement;
      const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
      let dark = 0;
      for (let i = 0; i < data.length; i += 4) if (data[i]! < 80 && data[i + 1]! < 80) dark++;
      return dark;
    });
    expect(inked).toBeGreaterThan(500);
    // KaTeX's fonts are in the document's font set (the FontFace API), and loaded.
    expect(
      await page.evaluate(() =>
        [...document.fonts].some(
          (f) => f.family.replace(/"/g, '') === 'KaTeX_Main' && f.status === 'loaded',
        ),
      ),
    ).toBe(true);

    // The page itself is untouched: its text, its styles, its <head> and <html>.
    await expect(page.locator('#host-text')).toHaveText('Week 3 — Hermite and Bezier curves');
    expect(await page.locator('#host-text').evaluate((el) => getComputedStyle(el).fontSize)).toBe(
      '40px',
    );
    expect(await page.evaluate(() => document.head.querySelectorAll('style, link').length)).toBe(1);
    expect(await page.evaluate(() => document.documentElement.getAttribute('class'))).toBeNull();

    // Independent: dragging P4 of the Hermite figure changes its G only.
    await drag(page, hermite.locator('[data-handle="P4"]'), 40, -30);
    await expect.poll(async () => (await matrixOf(hermite, 'G'))[1]).not.toEqual([4, 0]);
    const moved = await matrixOf(hermite, 'G');
    expect(moved[1]![0]).toBeGreaterThan(4);
    expect(moved[1]![1]).toBeGreaterThan(0);
    expect(moved.filter((_, i) => i !== 1)).toEqual(gH.filter((_, i) => i !== 1));
    expectClose(await matrixOf(hermite, 'C'), mul(M_H, moved), 'hermite C after the drag');
    expect(await matrixOf(bezier, 'G')).toEqual(gB);
  },
);

sharedPageTest(
  'attributes drive a figure live, read back, and a change event reports the reader’s edits',
  async ({ page }) => {
    await openHost(
      page,
      '<curves-figure id="lab" scene="lab" basis="bezier" g="0,0;1,3;4,3;5,0" t="0.5"></curves-figure>',
    );
    await figuresReady(page);
    const lab = page.locator('#lab');
    await page.evaluate(() => {
      const w = window as unknown as { events: unknown[] };
      w.events = [];
      document.querySelector('#lab')!.addEventListener('change', (e) => {
        w.events.push((e as CustomEvent).detail);
      });
    });

    // t: T(0.25) = [1/64, 1/16, 1/4, 1].
    await lab.evaluate((el) => el.setAttribute('t', '0.25'));
    await expect.poll(async () => (await matrixOf(lab, 'T'))[0]).toEqual([0.016, 0.063, 0.25, 1]);
    expectClose(
      await matrixOf(lab, 'Q'),
      mul([[1 / 64, 1 / 16, 1 / 4, 1]], mul(M_B, await matrixOf(lab, 'G'))),
      'Q(0.25)',
    );
    // g: a new geometry, every factor follows.
    await lab.evaluate((el) => el.setAttribute('g', '1,1;2,5;6,5;7,1'));
    await expect
      .poll(() => matrixOf(lab, 'G'))
      .toEqual([
        [1, 1],
        [2, 5],
        [6, 5],
        [7, 1],
      ]);
    // basis: the shape stays, G is converted (Hermite rows P1;P4;R1;R4 with R = 3·(ΔP)).
    await lab.evaluate((el) => el.setAttribute('basis', 'hermite'));
    await expect
      .poll(() => matrixOf(lab, 'G'))
      .toEqual([
        [1, 1],
        [7, 1],
        [3, 12],
        [3, -12],
      ]);
    await expect(lab.locator('select')).toHaveValue('hermite');
    // A malformed value is refused politely and the figure keeps its state.
    await lab.evaluate((el) => el.setAttribute('t', 'soon'));
    await expect(lab.locator('.notice')).toContainText('t=“soon” was ignored');
    expect((await matrixOf(lab, 'T'))[0]).toEqual([0.016, 0.063, 0.25, 1]);
    // Setting attributes is the author's doing: no change event for it.
    expect(await page.evaluate(() => (window as unknown as { events: unknown[] }).events)).toEqual(
      [],
    );

    // The reader drags P1: the attributes read back the new state, and one event said so.
    await drag(page, lab.locator('[data-handle="P1"]'), -30, 30);
    await expect
      .poll(() => lab.evaluate((el) => el.getAttribute('g')))
      .not.toBe('1,1;7,1;3,12;3,-12');
    const g = await matrixOf(lab, 'G');
    const attr = await lab.evaluate((el) => el.getAttribute('g'));
    expect(attr).toBe(g.map((row) => row.join(',')).join(';'));
    const detail = await page.evaluate(() => {
      const events = (
        window as unknown as { events: { scene: string; basis: string; g: string; t: number }[] }
      ).events;
      return events[events.length - 1];
    });
    expect(detail).toMatchObject({ scene: 'lab', basis: 'hermite', g: attr, t: 0.25 });
    expect(await lab.evaluate((el) => (el as unknown as { g: string }).g)).toBe(attr);

    // scene: the element becomes another figure.
    await lab.evaluate((el) => el.setAttribute('scene', 'bernstein'));
    await expect(lab.locator('[data-scene="bernstein"]')).toBeVisible();
  },
);

/** Counts what figures hold on window, document and media queries, plus observers and frames. */
const INSTRUMENT = () => {
  const w = window as unknown as {
    __held: { listeners: Set<string>; observed: number; pending: Set<number>; frames: number };
  };
  const held = { listeners: new Set<string>(), observed: 0, pending: new Set<number>(), frames: 0 };
  w.__held = held;
  const ids = new WeakMap<object, number>();
  let next = 0;
  const idOf = (o: object): number => {
    if (!ids.has(o)) ids.set(o, ++next);
    return ids.get(o)!;
  };
  const watched = (t: EventTarget): string | undefined =>
    t === window
      ? 'window'
      : t === document
        ? 'document'
        : t instanceof MediaQueryList
          ? `mql${idOf(t)}`
          : undefined;
  const add = EventTarget.prototype.addEventListener;
  const remove = EventTarget.prototype.removeEventListener;
  const capture = (o: unknown): boolean =>
    typeof o === 'boolean' ? o : Boolean((o as { capture?: boolean } | undefined)?.capture);
  EventTarget.prototype.addEventListener = function (type, fn, options) {
    const name = watched(this);
    if (name && fn && !(typeof options === 'object' && options?.once))
      held.listeners.add(`${name}:${type}:${idOf(fn as object)}:${capture(options)}`);
    return add.call(this, type, fn, options);
  };
  EventTarget.prototype.removeEventListener = function (type, fn, options) {
    const name = watched(this);
    if (name && fn)
      held.listeners.delete(`${name}:${type}:${idOf(fn as object)}:${capture(options)}`);
    return remove.call(this, type, fn, options);
  };
  const raf = window.requestAnimationFrame.bind(window);
  const caf = window.cancelAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) => {
    held.frames++;
    const id = raf((t) => {
      held.pending.delete(id);
      cb(t);
    });
    held.pending.add(id);
    return id;
  };
  window.cancelAnimationFrame = (id) => {
    held.pending.delete(id);
    caf(id);
  };
  const RO = window.ResizeObserver;
  window.ResizeObserver = class extends RO {
    private targets = new Set<Element>();
    override observe(target: Element, options?: ResizeObserverOptions): void {
      if (!this.targets.has(target)) held.observed++;
      this.targets.add(target);
      super.observe(target, options);
    }
    override unobserve(target: Element): void {
      if (this.targets.delete(target)) held.observed--;
      super.unobserve(target);
    }
    override disconnect(): void {
      held.observed -= this.targets.size;
      this.targets.clear();
      super.disconnect();
    }
  };
};

test('removing figures releases every listener, observer and animation frame', async ({ page }) => {
  await page.addInitScript(INSTRUMENT);
  await openHost(page, '<main id="course"></main>');
  const snapshot = () =>
    page.evaluate(() => {
      const w = window as unknown as {
        __held: { listeners: Set<string>; observed: number; pending: Set<number>; frames: number };
      };
      return {
        listeners: [...w.__held.listeners].sort(),
        observed: w.__held.observed,
        pending: w.__held.pending.size,
        frames: w.__held.frames,
      };
    });
  const before = await snapshot();

  // Three figures: two composed ones and a whole scene; one playing (a frame loop).
  await page.evaluate(() => {
    const course = document.querySelector('#course')!;
    course.innerHTML = `<curves-figure id="a" scene="hermite" parts="curve plot matrices table controls"></curves-figure>
      <curves-figure id="b" scene="lab" basis="bspline"></curves-figure>
      <curves-figure id="c" scene="spline"></curves-figure>`;
  });
  await figuresReady(page);
  const during = await snapshot();
  expect(during.listeners.length).toBeGreaterThan(before.listeners.length);
  expect(during.observed).toBeGreaterThan(before.observed);
  await page.locator('#a .play').click();
  await page.locator('#a [data-handle="P1"]').focus();
  await page.keyboard.press('ArrowUp');
  await expect.poll(async () => (await snapshot()).frames).toBeGreaterThan(during.frames + 10);

  await page.evaluate(() => document.querySelector('#course')!.replaceChildren());
  await page.waitForTimeout(200);
  const after = await snapshot();
  expect(after.listeners).toEqual(before.listeners);
  expect(after.observed).toBe(before.observed);
  expect(after.pending).toBe(0);
  // Nothing keeps asking for frames.
  await page.waitForTimeout(400);
  expect((await snapshot()).frames).toBe(after.frames);
});

sharedPageTest(
  'the iframe embed runs under sandbox="allow-scripts" and reports its height',
  async ({ page }) => {
    const src = appUrl('embed.html?scene=hermite&g=0,0;4,0;3,6;3,-6&t=0.5&parts=curve%20matrices');
    const html = `<!doctype html><html><head><meta charset="utf-8"><title>LMS page</title></head><body>
<p>Before the figure.</p>
<iframe id="frame" src="${src}" title="Hermite curve" sandbox="allow-scripts" style="width: 900px; height: 300px; border: 0"></iframe>
<script>
  window.heights = [];
  addEventListener('message', (e) => {
    for (const f of document.querySelectorAll('iframe'))
      if (f.contentWindow === e.source && e.data?.type === 'curves-lab:height') { window.heights.push(e.data.height); f.style.height = e.data.height + 'px'; }
  });
</script></body></html>`;
    await openPage(page, html);
    const frame = page.frameLocator('#frame');
    await expect(frame.locator('[data-matrix="G"] annotation')).toHaveCount(1);
    const tex = await frame.locator('[data-matrix="G"] annotation').textContent();
    expect(parseBmatrix(tex ?? '').map((r) => r.map(texNumber))).toEqual([
      [0, 0],
      [4, 0],
      [3, 6],
      [3, -6],
    ]);
    const q = await frame.locator('[data-matrix="Q"] annotation').textContent();
    expect(parseBmatrix(q ?? '').map((r) => r.map(texNumber))).toEqual([[2, 1.5]]);
    // The frame told its parent its height, and the host script applied it.
    await expect
      .poll(() => page.evaluate(() => (window as unknown as { heights: number[] }).heights.length))
      .toBeGreaterThan(0);
    const reported = await page.evaluate(() => {
      const h = (window as unknown as { heights: number[] }).heights;
      return h[h.length - 1]!;
    });
    expect(reported).toBeGreaterThan(400);
    await expect.poll(() => page.locator('#frame').evaluate((f) => f.clientHeight)).toBe(reported);
    // The frame is sandboxed for real: an opaque origin, no storage.
    const origin = await page.frame({ url: /embed\.html/ })!.evaluate(() => self.origin);
    expect(origin).toBe('null');
  },
);

sharedPageTest(
  'a figure appears at its final height (no layout shift), and its table takes typed decimals',
  async ({ page }) => {
    await openHost(page, '<main id="course" style="width: 880px"></main>');
    // Every height the figure ever takes, from insertion on (fonts not loaded yet).
    await page.evaluate(() => {
      const w = window as unknown as { heights: number[] };
      w.heights = [];
      const el = document.createElement('curves-figure');
      el.setAttribute('scene', 'lab');
      el.setAttribute('basis', 'catmull-rom');
      el.setAttribute('parts', 'curve plot matrices table controls');
      // The page's `all: revert` makes the element inline: watch the block it sits in.
      const course = document.querySelector('#course')!;
      new ResizeObserver(([entry]) => w.heights.push(entry!.borderBoxSize[0]!.blockSize)).observe(
        course,
      );
      course.append(el);
    });
    await figuresReady(page);
    await page.waitForTimeout(400);
    const heights = await page.evaluate(() => (window as unknown as { heights: number[] }).heights);
    // Empty until it can be laid out with its fonts, then one height, kept.
    const shown = heights.filter((hgt) => hgt > 0);
    expect(shown.length).toBeGreaterThan(0);
    expect(shown[0]!).toBeGreaterThan(400);
    expect(Math.max(...shown) - Math.min(...shown)).toBeLessThanOrEqual(1);

    // Inside the shadow root the table must not rewrite "1." under the cursor.
    // (The lab's Catmull-Rom default has P1 = (0, -17): the Bezier S-bend, converted.)
    const field = page.getByRole('textbox', { name: 'P1 x' });
    await field.click();
    await field.press('ControlOrMeta+a');
    await field.pressSequentially('1.25');
    await expect(field).toHaveValue('1.25');
    await expect
      .poll(async () => (await matrixOf(page.locator('curves-figure'), 'G'))[0])
      .toEqual([1.25, -17]);
  },
);

test('embed.html without parameters: the docs, with live examples and snippets to copy', async ({
  page,
  context,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('./embed.html');
  await expect(page.getByRole('heading', { level: 1 })).toHaveText(
    'Live figures in your course pages',
  );
  const snippet = page.getByRole('textbox', { name: 'Web component snippet' });
  await expect(snippet).toHaveValue(
    `<script type="module" src="${appUrl('embed/curves-figure.js')}"></script>\n` +
      '<curves-figure scene="hermite" g="0,0;4,0;3,6;3,-6" t="0.3" parts="curve plot matrices"></curves-figure>',
  );
  // The example below the snippet is that very figure, live.
  const example = page.locator('curves-figure').first();
  await expect.poll(() => matrixOf(example, 'Q')).toEqual([[1.116, 1.26]]);
  await page.getByRole('button', { name: 'Copy: Web component snippet' }).click();
  await expect(page.getByText('Copied.')).toBeVisible();
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(
    await snippet.inputValue(),
  );
  // The iframe example fits itself to the height its frame reports.
  const frame = page.locator('iframe.docs-frame');
  await frame.scrollIntoViewIfNeeded();
  await expect.poll(() => frame.evaluate((f) => f.style.height)).toMatch(/^\d+px$/);
});
