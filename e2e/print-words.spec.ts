/**
 * Paper cannot be dragged, clicked or pressed: what a scene's screen says about doing so (its
 * intro, legends, panels) is for the screen alone, and paper says in its place what paper can
 * (kit/texText.ts onScreen, shell/print/sceneSheet.ts paperCopy). Checked on the print view of
 * every scene and on the print media of every scene on screen (its Print action), as read:
 * the text, the figures' titles and every accessible name.
 */
import type { Page } from '@playwright/test';
import { expect, test } from './fixtures';
import { SCENE_ORDER } from './sceneOrder';

/** Words that ask the reader to act on a screen: drag, click, press a key, hover, … */
const SCREEN_WORDS =
  /[^.:;!?]*(\b(drag\w*|click\w*|tap|taps|tapping|press\w*|hover\w*|scroll\w*|pinch\w*|swip\w*|double-click\w*)\b|\bshift-\w+|\barrow keys?\b|\bpage (up|down)\b|\btab to\b|\bfocus (one|it|a|the)\b|\btype (a|the|your)\b|\bpick (a|one|four)\b|\bplay rides\b)[^.:;!?]*/gi;

/** Every scene, and the states whose paper shows more words: space, three views, a level, a match. */
const STATES = [
  ...SCENE_ORDER.map((id) => `scene=${id}`),
  'scene=lab&dim=3',
  'scene=paths&views=1',
  'scene=continuity&level=none',
  'scene=continuity&level=C2&basis=bezier',
  'scene=practice&kind=matching&seed=1',
];

/** The sentences in `root`'s text, figure titles and accessible names that ask for a screen. */
async function screenWordsIn(page: Page, root: string): Promise<string[]> {
  const texts = await page.evaluate((selector) => {
    const el = document.querySelector<HTMLElement>(selector);
    if (!el) throw new Error(`no ${selector}`);
    const named = [...el.querySelectorAll('[aria-label], title')].map(
      (n) => n.getAttribute('aria-label') ?? n.textContent ?? '',
    );
    return [el.innerText, ...named];
  }, root);
  return [...new Set(texts.flatMap((t) => [...t.matchAll(SCREEN_WORDS)].map((m) => m[0].trim())))];
}

test('no print view of a scene asks the reader to drag, click or press', async ({ page }) => {
  test.setTimeout(180_000);
  for (const state of STATES) {
    await page.goto(`/?${state}&view=print`);
    await page.waitForSelector('html[data-ready="true"]', { timeout: 60_000 });
    await page.emulateMedia({ media: 'print' });
    // The paper has its words: the title, and a paragraph or more of the scene's prose.
    const sheets = page.locator('.paper-sheets');
    await expect(sheets.locator('.paper-title').first()).not.toBeEmpty();
    expect((await sheets.innerText()).length, `${state}: words`).toBeGreaterThan(200);
    expect(await screenWordsIn(page, '.paper-sheets'), state).toEqual([]);
    await page.emulateMedia({ media: 'screen' });
  }
});

test('no scene printed from the screen asks the reader to drag, click or press', async ({
  page,
}) => {
  test.setTimeout(180_000);
  for (const state of STATES) {
    await page.goto(`/?${state}`);
    await page.waitForSelector('html[data-ready="true"]', { timeout: 60_000 });
    // The screen has them (the words are moved, not lost) where the scene has such a sentence.
    if (state === 'scene=hermite')
      await expect(page.locator('.scene-intro')).toContainText('Drag a tangent handle');
    await page.evaluate(() => {
      // Headless print dialogs return at once: fire the print's own event instead.
      window.print = () => window.dispatchEvent(new Event('beforeprint'));
    });
    await page.getByRole('button', { name: 'Print the paper layout' }).click();
    await page.emulateMedia({ media: 'print' });
    const paper = page.locator('.paper-print');
    await expect(paper.locator('.paper-title').first()).not.toBeEmpty();
    expect(await screenWordsIn(page, '.paper-print'), state).toEqual([]);
    await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
    await page.emulateMedia({ media: 'screen' });
  }
});

test('paper says what the screen’s words for a drag mean, with their math', async ({ page }) => {
  await page.goto('/?scene=hermite&view=print');
  await page.waitForSelector('html[data-ready="true"]', { timeout: 60_000 });
  const intro = page.locator('.paper-sheets .paper-text').nth(1);
  await expect(intro).toContainText('A tangent handle is one row of');
  await expect(intro).toContainText('moving it changes that row — and with it all of');
  // Its G_h typeset, as the screen's was.
  await expect(intro.locator('.katex annotation').first()).toHaveText('\\mathbf{G}_h');
  await page.goto('/?scene=continuity&level=C1&view=print');
  await page.waitForSelector('html[data-ready="true"]', { timeout: 60_000 });
  await expect(page.locator('.paper-sheets')).toContainText(
    'The level chosen holds at every joint, and the plots show every jump left at the joint.',
  );
});
