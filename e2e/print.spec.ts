/**
 * Paper (issue 19): the print view of every scene (`&view=print`), the Print action and
 * Ctrl+P on a scene, the lecture handout and the practice sheets, read back as print media
 * and as PDF (Playwright's page.pdf(), its text through unpdf's pdf.js).
 */
import type { Page } from '@playwright/test';
import decodeQR from 'qr/decode.js';
import { extractText, getDocumentProxy } from 'unpdf';
import { generateExercise, practiceSet } from '../src/practice';
import { DARK_THEME, LIGHT_THEME } from '../src/render/palette';
import { SCENE_CATALOG } from '../src/ui/scenes/catalog';
import { expect, test } from './fixtures';
import { SCENE_ORDER } from './sceneOrder';

const A4 = { width: 210, height: 297 };
const LETTER = { width: 215.9, height: 279.4 };
const PX_PER_MM = 96 / 25.4;

async function openPaper(page: Page, query: string): Promise<void> {
  await page.goto(`/?${query}`);
  await page.waitForSelector('html[data-ready="true"]', { timeout: 60_000 });
  await page.emulateMedia({ media: 'print' });
}

/**
 * Figures and matrices (and their parts) that a page boundary cuts, as text for the failure.
 * Each `.paper-page` box is one printed sheet (it breaks after itself and is no taller than
 * the sheet: the PDF tests check the sheets' count), so a block is whole on paper when it
 * lies inside its page's box, above the page's footer.
 */
async function cutByPages(page: Page, heightMm: number): Promise<string[]> {
  return page.evaluate((pageHeight) => {
    const cut: string[] = [];
    const watched = document.querySelectorAll(
      '.paper-figure, .paper-figure svg, .paper-equation, .paper-equation .katex, .katex .mtable, .paper-answer-grid, .paper-question, .qr-code',
    );
    for (const el of watched) {
      const r = el.getBoundingClientRect();
      if (r.height === 0) continue;
      const sheet = el.closest('.paper-page');
      const body = el.closest('.paper-body') ?? sheet?.querySelector('.paper-footer');
      if (!sheet || !body) {
        cut.push(`${el.className.toString()}: on no page`);
        continue;
      }
      const box = body.getBoundingClientRect();
      if (r.top < box.top - 0.5 || r.bottom > box.bottom + 0.5)
        cut.push(
          `${el.className.toString()} ${r.top}–${r.bottom} outside ${box.top}–${box.bottom}`,
        );
    }
    document.querySelectorAll('.paper-page').forEach((p, i) => {
      const h = p.getBoundingClientRect().height;
      if (h > pageHeight) cut.push(`page ${i + 1} is ${h} px high, the sheet ${pageHeight}`);
    });
    return cut;
  }, heightMm * PX_PER_MM);
}

/** Controls and the app's chrome that print media still shows. */
async function visibleControls(page: Page): Promise<string[]> {
  return page.evaluate(() =>
    [
      ...document.querySelectorAll(
        'button, input, select, textarea, [role="slider"], [contenteditable], .app-header, nav, .paper-bar, canvas',
      ),
    ]
      .filter((el) => {
        const r = el.getBoundingClientRect();
        return r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== 'hidden';
      })
      .map((el) => `${el.tagName.toLowerCase()}.${el.className.toString()}`),
  );
}

/** The QR code's modules, drawn 4 px each, read back by qr's decoder. */
function decodeModules(d: string, size: number): string {
  const scale = 4;
  const w = size * scale;
  const data = new Uint8Array(w * w * 3).fill(255);
  for (const m of d.matchAll(/M(\d+) (\d+)h(\d+)/g)) {
    const [x0, y0, run] = [Number(m[1]), Number(m[2]), Number(m[3])];
    for (let y = y0 * scale; y < (y0 + 1) * scale; y++)
      data.fill(0, (y * w + x0 * scale) * 3, (y * w + (x0 + run) * scale) * 3);
  }
  return decodeQR({ width: w, height: w, data });
}

async function qrCodes(page: Page): Promise<{ payload: string; decoded: string }[]> {
  const codes = await page.$$eval('.paper-footer .qr-code', (svgs) =>
    svgs.map((svg) => ({
      payload: svg.getAttribute('data-payload') ?? '',
      d: svg.querySelector('path')?.getAttribute('d') ?? '',
      size: Number(svg.getAttribute('viewBox')?.split(' ')[2]),
    })),
  );
  return codes.map((c) => ({ payload: c.payload, decoded: decodeModules(c.d, c.size) }));
}

/** The paths each figure's SVG strokes: their colour and how many points they pass. */
async function strokedPaths(page: Page): Promise<{ stroke: string; points: number }[]> {
  return page.$$eval('.paper-figure svg path[fill="none"]', (paths) =>
    paths.map((p) => ({
      stroke: p.getAttribute('stroke') ?? '',
      points: (p.getAttribute('d') ?? '').match(/[ML]/g)?.length ?? 0,
    })),
  );
}

async function pdfText(pdf: Buffer): Promise<{ pages: string[]; size: number[] }> {
  const doc = await getDocumentProxy(new Uint8Array(pdf));
  const { text } = await extractText(doc, { mergePages: false });
  const first = await doc.getPage(1);
  const [, , w, h] = first.view;
  return { pages: text as string[], size: [w!, h!] };
}

const TITLE = (id: string): string => SCENE_CATALOG.find((e) => e.id === id)!.title;
/** The scenes that draw the curve Q(t) itself (in the curve's colour). */
const DRAWS_THE_CURVE = new Set(['cubic', 'constraints', 'hermite', 'bezier', 'lab']);
/** The scenes without a figure: words and questions only. */
const NO_FIGURE = new Set(['summary']);

/** Practice prints as sheets of exercises and their keys (tested below), not as a scene's view. */
const PRINTED_AS_SCENES = SCENE_ORDER.filter((id) => id !== 'practice');

for (const id of PRINTED_AS_SCENES) {
  test(`the print view of ${id}: vector figures, no cut, no control, a QR code to the live state`, async ({
    page,
  }) => {
    await openPaper(page, `scene=${id}&view=print&paper=a4`);
    const sheets = page.locator('.paper-sheets');
    await expect(sheets.locator('.paper-title').first()).toHaveText(TITLE(id));
    expect(await page.locator('canvas:visible').count(), 'no canvas prints').toBe(0);

    const paths = await strokedPaths(page);
    if (NO_FIGURE.has(id)) expect(paths).toEqual([]);
    else {
      expect(await sheets.locator('.paper-figure svg.paper-svg').count()).toBeGreaterThan(0);
      // A curve is a long path, not a bitmap: dozens of points.
      expect(Math.max(...paths.map((p) => p.points))).toBeGreaterThan(30);
    }
    if (DRAWS_THE_CURVE.has(id))
      expect(paths.some((p) => p.stroke === LIGHT_THEME.curve && p.points > 30)).toBe(true);

    expect(await cutByPages(page, A4.height)).toEqual([]);
    expect(await visibleControls(page)).toEqual([]);

    const live = new URL(`/?scene=${id}`, page.url()).href;
    const codes = await qrCodes(page);
    expect(codes.length).toBe(await page.locator('.paper-page').count());
    for (const code of codes) expect(code).toEqual({ payload: live, decoded: live });
    await expect(page.locator('.paper-link').first()).toHaveText(live.replace(/^https?:\/\//, ''));
  });
}

test('a scene in a state of its own prints that state: its values in the matrices, its QR code to it', async ({
  page,
}) => {
  const state = 'scene=hermite&t=0.75&g=0,0;4,0;2,3;3,-6';
  await openPaper(page, `${state}&view=print&paper=letter`);
  const matrices = await page.locator('.paper-equation annotation').allTextContents();
  expect(matrices.join('\n')).toContain('\\mathbf{T}(0.75)');
  // G's R1 is the URL's (2, 3); Q(0.75) = T(0.75) M_h G_h with it, as the screen shows.
  expect(matrices.join('\n')).toMatch(/\{2\} & \\textcolor\{#007A5A\}\{3\}/);
  expect(matrices.join('\n')).toContain('\\begin{bmatrix}3.047 & 0.984\\end{bmatrix}');
  await expect(page.locator('.paper-settings')).toContainText('t = 0.75');
  expect(await cutByPages(page, LETTER.height)).toEqual([]);
  const live = new URL(`/?${state}`, page.url()).href;
  for (const code of await qrCodes(page)) expect(code.decoded).toBe(live);
});

test('a dark, projector screen prints the same light paper', async ({ page }) => {
  await page.emulateMedia({ colorScheme: 'dark' });
  await page.addInitScript(() =>
    localStorage.setItem('curves-lab:settings', JSON.stringify({ projector: true })),
  );
  await openPaper(page, 'scene=bezier&view=print&paper=a4');
  const look = await page.evaluate(() => {
    const sheet = document.querySelector('.paper-page')!;
    const svg = document.querySelector('.paper-figure svg')!;
    return {
      page: getComputedStyle(sheet).backgroundColor,
      figure: svg.innerHTML,
      text: getComputedStyle(document.querySelector('.paper-text')!).color,
    };
  });
  expect(look.page).toBe('rgb(255, 255, 255)');
  expect(look.figure).toContain(`fill="${LIGHT_THEME.background}"`);
  expect(look.figure).not.toContain(DARK_THEME.background);
  expect(look.figure).not.toContain(`stroke="${DARK_THEME.curve}"`);
  expect(look.text).not.toBe('rgb(255, 255, 255)');
});

test('Print beside the exports prints the scene on screen as paper, in its current state', async ({
  page,
}) => {
  await page.goto('/?scene=cubic&t=0.25');
  await page.waitForSelector('html[data-ready="true"]');
  await page.evaluate(() => {
    // Headless print dialogs return at once; count the prints and fire the print events.
    (window as unknown as { printed: number }).printed = 0;
    window.print = () => {
      (window as unknown as { printed: number }).printed++;
      window.dispatchEvent(new Event('beforeprint'));
    };
  });
  await page.getByRole('button', { name: 'Print the paper layout' }).click();
  await expect
    .poll(() => page.evaluate(() => (window as unknown as { printed: number }).printed))
    .toBe(1);
  await page.emulateMedia({ media: 'print' });
  const paper = page.locator('.paper-print');
  await expect(paper.locator('.paper-title').first()).toHaveText(TITLE('cubic'));
  await expect(paper.locator('.paper-settings')).toContainText('t = 0.25');
  expect(await visibleControls(page)).toEqual([]);
  expect(await page.locator('.app-main:visible, .scene-host:visible').count()).toBe(0);
  // The state's address as the app writes it (its , and ; readable), the same state as the tab's.
  const live = await page.evaluate(() => location.href);
  const state = (url: string): string => new URL(url).searchParams.toString();
  for (const code of await qrCodes(page)) expect(state(code.decoded)).toBe(state(live));
  await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
  await page.emulateMedia({ media: 'screen' });
  await expect(paper).toHaveCount(0);
  await expect(page.locator('.scene-host canvas').first()).toBeVisible();
});

test('Ctrl+P on a scene (the browser printing it) prints the paper layout into the PDF', async ({
  page,
}) => {
  await page.goto('/?scene=hermite');
  await page.waitForSelector('html[data-ready="true"]');
  // The print code arrives on its own a moment after the scene shows; the PDF fires beforeprint.
  await page.waitForFunction(() => document.readyState === 'complete');
  await page.waitForTimeout(3500);
  const pdf = await page.pdf({
    format: 'A4',
    printBackground: true,
    margin: { top: '0', right: '0', bottom: '0', left: '0' },
  });
  const { pages } = await pdfText(pdf);
  expect(pages[0]).toContain('Hermite curves');
  expect(pages[0]).toContain('Scan or type to open it live');
  expect(pages.join(' ')).not.toContain('Undo');
});

test('the lecture handout: title, contents, every lecture scene in order, the answers; A4 as PDF', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openPaper(page, 'view=handout&paper=a4');
  const count = await page.locator('.paper-page').count();
  expect(await cutByPages(page, A4.height)).toEqual([]);
  expect(await visibleControls(page)).toEqual([]);
  const pdf = await page.pdf({
    format: 'A4',
    printBackground: true,
    margin: { top: '0', right: '0', bottom: '0', left: '0' },
  });
  const { pages, size } = await pdfText(pdf);
  expect(pages.length).toBe(count);
  // A4 is 595.3 × 841.9 pt; Chromium rounds it to whole hundredths of an inch.
  expect(Math.abs(size[0]! - 595.3)).toBeLessThan(1);
  expect(Math.abs(size[1]! - 841.9)).toBeLessThan(1.5);
  expect(pages[0]).toContain('Parametric cubic curves');
  expect(pages[1]).toContain('Contents');
  // Every lecture scene, in lecture order, each starting a page of its own (free play and
  // practice are no chapter of the handout: printPage.ts NOT_IN_HANDOUT).
  const lecture = SCENE_ORDER.filter((id) => id !== 'lab' && id !== 'practice');
  const starts = lecture.map((id, i) =>
    pages.findIndex(
      (text) =>
        text.includes(`${i + 1}. ${TITLE(id)}`.toUpperCase()) ||
        text.startsWith(`${i + 1}. ${TITLE(id)}`),
    ),
  );
  expect(
    starts.every((p) => p > 1),
    `each scene's first page: ${starts.join(', ')}`,
  ).toBe(true);
  expect([...starts].sort((a, b) => a - b)).toEqual(starts);
  // The contents give those pages.
  const contents = await page.$$eval('.paper-toc-entry', (entries) =>
    entries.map((e) => Number(e.querySelector('.paper-toc-page')?.textContent)),
  );
  expect(contents.slice(0, lecture.length)).toEqual(starts.map((i) => i + 1));
  // The check-yourself answers close the handout.
  expect(pages.at(-1)! + pages.at(-2)!).toContain('Check yourself: the answers');
  expect(pages.at(-1)).toMatch(/C\s*2/);
  // KaTeX's own fonts are in the PDF (not a system fallback).
  const raw = pdf.toString('latin1');
  for (const font of ['KaTeX_Main-Regular', 'KaTeX_Math-Italic', 'KaTeX_Size1-Regular'])
    expect(raw, font).toMatch(new RegExp(`/FontName /[A-Z]{6}\\+${font}`));
});

test('an instructor’s handout from scene URLs, on US Letter, in their order', async ({ page }) => {
  const states = ['scene=bezier&t=0.6', 'scene=spline', 'scene=nope'];
  const query = new URLSearchParams({ view: 'handout', paper: 'letter', title: 'Week 3' });
  for (const s of states) query.append('state', s);
  await openPaper(page, query.toString());
  await expect(page.locator('.paper-notices')).toContainText('State 3');
  expect(await cutByPages(page, LETTER.height)).toEqual([]);
  const pdf = await page.pdf({
    format: 'Letter',
    printBackground: true,
    margin: { top: '0', right: '0', bottom: '0', left: '0' },
  });
  const { pages, size } = await pdfText(pdf);
  expect(size.map(Math.round)).toEqual([612, 792]);
  expect(pages.length).toBe(await page.locator('.paper-page').count());
  expect(pages[0]).toContain('Week 3');
  const bezier = pages.findIndex((t) => t.includes(TITLE('bezier')) && t.includes('t = 0.6'));
  const spline = pages.findIndex((t, i) => i > 1 && t.includes(TITLE('spline')));
  expect(bezier).toBeGreaterThan(1);
  expect(spline).toBeGreaterThan(bezier);
  const live = new URL('/?scene=bezier&t=0.6', page.url()).href;
  const codes = (await qrCodes(page)).map((c) => c.decoded);
  expect(codes).toContain(live);
});

test('a practice sheet and its key: the core’s numbers for that set and seed, empty boxes, worked solutions', async ({
  page,
}) => {
  const set = practiceSet('hermite', 7);
  const exercises = set.items.map((item) => generateExercise(item.kind, item.seed));
  await openPaper(page, 'scene=practice&set=hermite&seed=7&view=print&paper=a4');
  const givens = await page.locator('.paper-given annotation').allTextContents();
  expect(givens).toEqual(exercises.flatMap((e) => e.givens.map((g) => g.tex)));
  expect(await page.locator('.paper-answer-grid .katex').count()).toBeGreaterThan(0);
  expect(await cutByPages(page, A4.height)).toEqual([]);
  expect(await visibleControls(page)).toEqual([]);
  const sheetLive = new URL('/?scene=practice&set=hermite&seed=7', page.url()).href;
  for (const code of await qrCodes(page)) expect(code.decoded).toBe(sheetLive);

  await openPaper(page, 'scene=practice&set=hermite&seed=7&key=1&view=print&paper=a4');
  expect(await page.locator('.paper-given annotation').allTextContents()).toEqual(givens);
  const answers = await page.locator('.paper-key-answer annotation').allTextContents();
  expect(answers).toEqual(exercises.map((e) => e.solution.answerTex));
  expect(await page.locator('.paper-step').count()).toBe(
    exercises.reduce((n, e) => n + e.solution.steps.length, 0),
  );
  expect(await cutByPages(page, A4.height)).toEqual([]);
});

test('paper holds what the screen shows: no hidden field comes back, typeset labels read once', async ({
  page,
}) => {
  await openPaper(page, 'scene=constraints&view=print&paper=a4');
  // Constraint 1 is Q(0) from the menu: its field for a typed t is hidden on screen.
  const rows = await page.$$eval('.paper-panel .cs-slot-head', (heads) =>
    heads.map((head) => {
      const copy = head.cloneNode(true) as HTMLElement;
      for (const x of copy.querySelectorAll('.katex-html')) x.remove();
      for (const x of copy.querySelectorAll('annotation')) x.remove();
      return (copy.textContent ?? '').replace(/\s+/g, ' ').trim();
    }),
  );
  expect(rows[0]).toBe('Constraint 1Q(0)=G1');
  await openPaper(page, 'scene=bernstein&view=print&paper=a4');
  const settings = await page.locator('.paper-settings').innerText();
  expect(settings).not.toContain('B_{');
  expect(settings).toContain('B0,4, solid line: off · B1,4, dashed line: on');
  // A fold the screen keeps closed does not print as a lone summary line ("▸ De Casteljau's…").
  for (const id of ['bezier', 'spline']) {
    await openPaper(page, `scene=${id}&view=print&paper=a4`);
    await expect(page.locator('.paper-sheets summary')).toHaveCount(0);
  }
});

/** The pages and figure sizes of the paper in `.paper-print` or `.paper-sheets`. */
async function paperShape(page: Page, within: string): Promise<string[]> {
  return page.$$eval(`${within} .paper-page`, (pages) =>
    pages.map((p) =>
      [...p.querySelectorAll('.paper-figure svg.paper-svg')]
        .map((svg) => svg.getAttribute('viewBox'))
        .join(' | '),
    ),
  );
}

test('Print on a phone and on a projector prints the pages a laptop prints', async ({ page }) => {
  const state = 'scene=hermite&t=0.4';
  await openPaper(page, `${state}&view=print`);
  const laptop = await paperShape(page, '.paper-sheets');
  const laptopType = await page.$eval(
    '.paper-sheets .paper-text',
    (p) => getComputedStyle(p).fontSize,
  );
  await page.emulateMedia({ media: 'screen' });
  await page.addInitScript(() =>
    localStorage.setItem('curves-lab:settings', JSON.stringify({ projector: true })),
  );
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto(`/?${state}`);
  await page.waitForSelector('html[data-ready="true"]');
  await page.evaluate(() => {
    window.print = () => window.dispatchEvent(new Event('beforeprint'));
  });
  await page.getByRole('button', { name: 'Export' }).click();
  await page.getByRole('button', { name: 'Print the paper layout' }).click();
  await expect(page.locator('.paper-print .paper-page').first()).toBeAttached();
  // The same pages with the same figures, drawn at the desktop's width (not the phone's 390 px).
  // (The scenes' own media queries still stack a phone's panels: the figures' proportions differ.)
  const phone = await paperShape(page, '.paper-print');
  const figures = (shape: string[]): number[] => shape.map((p) => (p ? p.split('|').length : 0));
  expect(figures(phone)).toEqual(figures(laptop));
  for (const box of phone.join(' | ').split(' | ').filter(Boolean))
    expect(Number(box.split(' ')[2])).toBeGreaterThan(700);
  const type = await page.$eval('.paper-print .paper-text', (p) => getComputedStyle(p).fontSize);
  expect(type).toBe(laptopType);
  await page.emulateMedia({ media: 'print' });
  expect(await visibleControls(page)).toEqual([]);
  await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
  await expect(page.locator('html')).toHaveClass(/projector/);
});

test('a 3D figure says on paper how it is seen, in words, not as its view bar’s controls', async ({
  page,
}) => {
  for (const query of ['scene=lab&dim=3&view=print&paper=a4', 'scene=paths&view=print&paper=a4']) {
    await openPaper(page, query);
    const figure = page.locator('.paper-figure').filter({ has: page.locator('svg.paper-svg') });
    // The figure's words beside its drawing (the drawing's own text, in the SVG, left out).
    const words = await figure
      .first()
      .evaluate((el) =>
        [...el.children]
          .filter((c) => !(c instanceof SVGElement))
          .map((c) => (c.textContent ?? '').replace(/\s+/g, ' ').trim()),
      );
    expect(words, query).toContain('Perspective view');
    const said = words.join(' ');
    // None of the bar's controls, nor a checkbox's glyph, reach the paper.
    for (const control of ['Projection', 'Top, front, side', 'Fit view', 'Reset view', '☐', '☑'])
      expect(said, query).not.toContain(control);
    // Nor do they read as the scene's settings: how a drag works is no state of the curve.
    const settings = (await page.locator('.paper-settings').allInnerTexts()).join(' ');
    expect(settings, query).not.toMatch(/Drag: height|Top, front, side|Projection/);
  }
});
