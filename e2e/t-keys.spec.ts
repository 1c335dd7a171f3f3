/**
 * The t controls from the keyboard, the same in every scene: arrows 0.01 (Shift 0.1, Alt 0.001),
 * Page Up / Page Down 0.1 while the control has the focus (not a scene change), Home and End
 * the ends. Each value is read back from the slider, its readout and the URL.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, readNumbers, sharedPageTest as test } from './fixtures';

interface TSlider {
  readonly scene: string;
  /** The URL it opens with: the slider's parameter at 0.3. */
  readonly query: string;
  readonly slider: string;
  /** The slider's parameter in the URL. */
  readonly param: string;
  /** The value End goes to, as the slider writes it. */
  readonly end: string;
}

const SLIDERS: readonly TSlider[] = [
  ...['lab', 'hermite', 'cubic', 'bezier', 'blending'].map((scene) => ({
    scene,
    query: `scene=${scene}&t=0.3`,
    slider: '.t-control input.t-slider',
    param: 't',
    end: '1',
  })),
  // The path of two segments: t runs from 0 to 2.
  {
    scene: 'continuity',
    query: 'scene=continuity&t=0.3',
    slider: '#continuity-t',
    param: 't',
    end: '2',
  },
  { scene: 'bernstein', query: 'scene=bernstein&t=0.3', slider: '#bern-t', param: 't', end: '1' },
  // u runs round the circle, 0 to 2π, on the same 0.001 grid.
  {
    scene: 'representations',
    query: 'scene=representations&u=0.3',
    slider: '#repr-u',
    param: 'u',
    end: '6.283',
  },
];

/** Each key, from t = 0.3, and the value it leaves. */
const KEYS: readonly (readonly [string, string])[] = [
  ['ArrowRight', '0.31'],
  ['ArrowUp', '0.32'],
  ['Shift+ArrowRight', '0.42'],
  ['PageUp', '0.52'],
  ['PageDown', '0.42'],
  ['ArrowLeft', '0.41'],
  ['Alt+ArrowLeft', '0.409'],
  ['Shift+ArrowDown', '0.309'],
  ['Home', '0'],
  ['PageDown', '0'],
];

async function expectAt(page: Page, s: TSlider, value: string, after: string): Promise<void> {
  const what = `${s.scene} after ${after}`;
  await expect(page.locator(s.slider), what).toHaveValue(value);
  // The readout beside the slider (u's adds the angle in degrees).
  await expect(page.locator(`${s.slider} + output`), what).toHaveText(
    new RegExp(`^${value.replace('.', '\\.')}( |$)`),
  );
  await expect
    .poll(() => new URL(page.url()).searchParams.get(s.param), { message: what })
    .toBe(value);
  await expect(page.locator('.scene-host'), what).toHaveAttribute('data-scene', s.scene);
  expect(new URL(page.url()).searchParams.get('scene'), what).toBe(s.scene);
}

for (const s of SLIDERS) {
  test(`${s.scene}: the t slider's keys, and Page Up / Page Down step t, not the scene`, async ({
    page,
  }) => {
    await openApp(page, s.query);
    const slider = page.locator(s.slider);
    await expect(slider).toHaveValue('0.3');
    await slider.focus();
    for (const [key, value] of KEYS) {
      await page.keyboard.press(key);
      await expectAt(page, s, value, key);
    }
    await page.keyboard.press('End');
    await expectAt(page, s, s.end, 'End');
    await page.keyboard.press('PageUp');
    await expectAt(page, s, s.end, 'PageUp at the end');
  });
}

test('lab: T follows the keys; the blending plot cursor takes Page Up / Page Down too', async ({
  page,
}) => {
  await openApp(page, 'scene=lab&basis=bezier&g=0,0;1,3;4,3;5,0&t=0.5');
  await page.locator('.t-control input.t-slider').focus();
  await page.keyboard.press('PageUp');
  // T(0.6) = [0.216, 0.36, 0.6, 1].
  await expect.poll(() => readNumbers(page, 'T')).toEqual([[0.216, 0.36, 0.6, 1]]);
  const cursor = page.locator('[role=slider][aria-label="t on the blending plot"]').first();
  await expect(cursor).toHaveAttribute('aria-valuenow', '0.6');
  await cursor.focus();
  await page.keyboard.press('PageDown');
  await page.keyboard.press('PageDown');
  await expect(cursor).toHaveAttribute('aria-valuenow', '0.4');
  await expect.poll(() => readNumbers(page, 'T')).toEqual([[0.064, 0.16, 0.4, 1]]);
  await expect(page.locator('.t-control input.t-slider')).toHaveValue('0.4');
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'lab');
});

test('a clicker still steps from a button, a check box, a control point and the page', async ({
  page,
}) => {
  await openApp(page, 'scene=hermite');
  const at = (id: string) => expect(page.locator('.scene-host')).toHaveAttribute('data-scene', id);
  await page.getByRole('button', { name: 'Reset' }).focus();
  await page.keyboard.press('PageDown');
  await at('blending');
  await page.locator('.t-control .play').focus();
  await page.keyboard.press('PageUp');
  await at('hermite');
  await page.getByRole('checkbox', { name: 'Velocity' }).focus();
  await page.keyboard.press('PageDown');
  await at('blending');
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press('PageUp');
  await at('hermite');
  await page.locator('[data-handle="P4"]').focus();
  await page.keyboard.press('PageDown');
  await at('blending');
});
