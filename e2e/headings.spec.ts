/**
 * The headings of every scene descend one level at a time (h1, then h2, …), as screen readers
 * and Lighthouse's heading-order audit expect: a scene's parts are sections under its title.
 */
import { expect, openApp, sharedPageTest as test } from './fixtures';
import { SCENE_ORDER } from './sceneOrder';

const STATES = [...SCENE_ORDER, 'lab&dim=3', 'practice&kind=matching&seed=3', 'bezier&casteljau=1'];

test('every scene: one h1, and no heading skips a level', async ({ page }) => {
  for (const state of STATES) {
    await openApp(page, `scene=${state}`);
    const levels = await page
      .locator('h1, h2, h3, h4, h5, h6')
      .evaluateAll((hs) => hs.map((h) => Number(h.tagName[1])));
    expect(
      levels.filter((l) => l === 1),
      state,
    ).toHaveLength(1);
    const skips = levels.flatMap((l, i) => (l > (levels[i - 1] ?? 0) + 1 ? [`h${l} at ${i}`] : []));
    expect(skips, state).toEqual([]);
  }
});
