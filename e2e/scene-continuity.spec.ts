/**
 * The continuity scene, end to end: the level chosen is held while points are dragged (mouse
 * and keyboard), the badges and the joint table report what holds with numbers computed by
 * hand, the URL restores the chain, and malformed URLs fall back politely.
 */
import type { Locator, Page } from '@playwright/test';
import { expect, openApp, sharedPageTest as test } from './fixtures';

type Point = [number, number];
type Chain = Point[][];

// Each test drags, types and waits for the URL; on a busy machine that takes a while.
test.describe.configure({ timeout: 60_000 });

/** Two Bezier segments joined C1 at P4 = P5 = (5, 2): P6 = 2·P4 − P3 = (6, 0). */
const C1_CHAIN = 'g=0,0;1,3;4,4;5,2|5,2;6,0;9,0;11,1';
const C1_URL = `scene=continuity&level=C1&basis=bezier&${C1_CHAIN}&t=0.5`;
/** The scene's default chain (src/ui/scenes/continuity/chainState.ts: DEFAULT_SEGMENTS), C0 only. */
const DEFAULT: Chain = [
  [
    [0, 0],
    [1, 3],
    [4, 4],
    [5, 2],
  ],
  [
    [5, 2],
    [8, 3.5],
    [9, 0],
    [11, 1],
  ],
];

/** Half a unit in the third decimal on each of two displayed numbers. */
const DISPLAY_TOL = 0.001 + 1e-9;

const handle = (page: Page, name: string): Locator => page.locator(`[data-handle="${name}"]`);
const badge = (page: Page, level: string): Locator =>
  page.locator(`.continuity-badges .badge[data-level="${level}"]`);
const cell = (page: Page, name: string): Locator => page.locator(`[data-joint-value="${name}"]`);

/** "(3, -6)" → [3, -6]. */
async function readPoint(locator: Locator): Promise<Point> {
  const text = (await locator.textContent()) ?? '';
  const m = /^\((-?[\d.]+), (-?[\d.]+)\)$/.exec(text.trim());
  if (!m) throw new Error(`not a point: ${text}`);
  return [Number(m[1]), Number(m[2])];
}

/** The chain in the URL (six decimals, so exact enough to check relations between points). */
function urlChain(page: Page): Chain | undefined {
  const g = new URL(page.url()).searchParams.get('g');
  return g
    ?.split('|')
    .map((segment) => segment.split(';').map((p) => p.split(',').map(Number) as Point));
}

async function centre(locator: Locator): Promise<{ x: number; y: number }> {
  const box = await locator.boundingBox();
  if (!box) throw new Error('element has no box');
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** CSS px per world unit, from two handles whose world x differ by dx. */
async function viewScale(page: Page, a: string, b: string, dx: number): Promise<number> {
  return ((await centre(handle(page, b))).x - (await centre(handle(page, a))).x) / dx;
}

async function drag(page: Page, name: string, dx: number, dy: number): Promise<void> {
  const start = await centre(handle(page, name));
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  await page.mouse.move(start.x + dx, start.y + dy, { steps: 8 });
  await page.mouse.up();
}

function expectNear(actual: Point, expected: Point, tol: number, what: string): void {
  for (const i of [0, 1] as const) {
    expect(
      Math.abs(actual[i] - expected[i]),
      `${what}: (${actual.join(', ')}) vs (${expected.join(', ')}) ±${tol}`,
    ).toBeLessThanOrEqual(tol);
  }
}

const sub = (a: Point, b: Point): Point => [a[0] - b[0], a[1] - b[1]];
const add = (a: Point, b: Point): Point => [a[0] + b[0], a[1] + b[1]];
const times = (s: number, a: Point): Point => [s * a[0], s * a[1]];

async function expectBadges(page: Page, holds: Record<string, boolean>): Promise<void> {
  for (const [level, expected] of Object.entries(holds)) {
    await expect(badge(page, level)).toHaveAttribute('data-holds', String(expected));
    await expect(badge(page, level)).toContainText(expected ? '✓' : '✗');
    await expect(badge(page, level)).toContainText(expected ? 'holds' : 'fails');
  }
}

/**
 * The chain in the URL once it has caught up: different from `before` and unchanged for longer
 * than the URL's delays (the scene's 200 ms and the app's 250 ms), so not a frame mid-drag.
 */
async function urlSettled(page: Page, before: Chain): Promise<Chain> {
  await expect
    .poll(
      async () => {
        const first = JSON.stringify(urlChain(page));
        await page.waitForTimeout(600);
        return first !== JSON.stringify(before) && first === JSON.stringify(urlChain(page));
      },
      { timeout: 8000, intervals: [0] },
    )
    .toBe(true);
  return urlChain(page)!;
}

test('a URL state restores the chain, the level, and the joint values computed by hand', async ({
  page,
}) => {
  await openApp(page, C1_URL);
  await expect(page.getByRole('radio', { name: 'C1', exact: true })).toBeChecked();
  await expect(page.getByLabel('Basis')).toHaveValue('bezier');
  for (const name of ['P1', 'P2', 'P3', 'P4=P5', 'P6', 'P7', 'P8']) {
    await expect(handle(page, name)).toHaveCount(1);
  }
  // Q1(1) = P4; Q1'(1) = 3(P4 − P3) = (3, −6); Q2'(0) = 3(P6 − P5) = (3, −6).
  // Q1''(1) = 6(P2 − 2P3 + P4) = (−12, −18); Q2''(0) = 6(P5 − 2P6 + P7) = (12, 12).
  expect(await readPoint(cell(page, 'position-end'))).toEqual([5, 2]);
  expect(await readPoint(cell(page, 'position-start'))).toEqual([5, 2]);
  expect(await readPoint(cell(page, 'velocity-end'))).toEqual([3, -6]);
  expect(await readPoint(cell(page, 'velocity-start'))).toEqual([3, -6]);
  expect(await readPoint(cell(page, 'acceleration-end'))).toEqual([-12, -18]);
  expect(await readPoint(cell(page, 'acceleration-start'))).toEqual([12, 12]);
  // |ΔQ''| = |(24, 30)| = 38.419.
  await expect(page.locator('[data-joint-gap="acceleration"]')).toHaveText('38.419');
  await expectBadges(page, { C0: true, G1: true, C1: true, G2: false, C2: false });
  await expect(page.locator('.held-sentence')).toContainText('Held at every joint');
  // Q(0.5) of the first segment = (P1 + 3P2 + 3P3 + P4)/8 = (2.5, 2.875); Q'(0.5) =
  // 3/4·(P4 + P3 − P2 − P1) = (6, 2.25), so the speed is √(36 + 5.0625) = 6.408.
  await expect(page.locator('.plot-readout')).toContainText('Q = (2.5, 2.875), Q′ = (6, 2.25)');
  await expect(page.locator('.speed-value')).toHaveText('6.408');
  // The figure and the plots are drawn: the first segment's blue is on both canvases.
  for (const selector of ['.plane-canvas', '.derivative-plots canvas']) {
    const blue = await page.locator(selector).evaluate((el) => {
      const c = el as HTMLCanvasElement;
      const data = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      let count = 0;
      for (let i = 0; i < data.length; i += 4) {
        if (data[i]! < 20 && Math.abs(data[i + 1]! - 114) < 12 && Math.abs(data[i + 2]! - 178) < 12)
          count++;
      }
      return count;
    });
    expect(blue, `${selector} shows the first segment`).toBeGreaterThan(200);
  }
  // The URL keeps the state.
  await expect.poll(() => new URL(page.url()).searchParams.get('level')).toBe('C1');
  expect(urlChain(page)).toEqual([
    [
      [0, 0],
      [1, 3],
      [4, 4],
      [5, 2],
    ],
    [
      [5, 2],
      [6, 0],
      [9, 0],
      [11, 1],
    ],
  ]);
});

test('with C1 held, dragging P3 swings P6 and the two tangents stay equal', async ({ page }) => {
  await openApp(page, C1_URL);
  const before = urlChain(page)!;
  const scale = await viewScale(page, 'P1', 'P8', 11);
  expect(scale).toBeGreaterThan(10);
  const p6Before = await centre(handle(page, 'P6'));
  const [dx, dy] = [-60, -40]; // left and up on screen: −x, +y in the world
  await drag(page, 'P3', dx, dy);

  await expect.poll(async () => (await readPoint(cell(page, 'velocity-end')))[0]).not.toBe(3);
  const end = await readPoint(cell(page, 'velocity-end'));
  const start = await readPoint(cell(page, 'velocity-start'));
  expectNear(start, end, DISPLAY_TOL, "Q2'(0) = Q1'(1)");
  // P3 followed the pointer: Q1'(1) = 3(P4 − P3) grew by 3·(60, −40)/scale.
  expectNear(end, [3 + (3 * 60) / scale, -6 - (3 * 40) / scale], 0.2, "Q1'(1) after the drag");
  await expectBadges(page, { C0: true, G1: true, C1: true });

  const chain = await urlSettled(page, before);
  const [a, b] = chain as [Point[], Point[]];
  // Only P3 (dragged) and P6 (its mirror) moved: P6 = 2·P4 − P3, P5 = P4.
  expect([a[0], a[1], a[3]]).toEqual([before[0]![0], before[0]![1], before[0]![3]]);
  expect([b[0], b[2], b[3]]).toEqual([before[1]![0], before[1]![2], before[1]![3]]);
  expectNear(b[1]!, sub(times(2, a[3]!), a[2]!), 1e-5, 'P6 = 2·P4 − P3');
  expectNear(a[2]!, add(before[0]![2]!, [dx / scale, -dy / scale]), 0.05, 'P3');
  // P6 moved on screen the opposite way.
  const p6After = await centre(handle(page, 'P6'));
  expect(p6After.x - p6Before.x).toBeCloseTo(-dx, -1);
  expect(p6After.y - p6Before.y).toBeCloseTo(-dy, -1);
});

test('with C1 held, dragging P6 of the second segment swings P3 back instead', async ({ page }) => {
  await openApp(page, C1_URL);
  const before = urlChain(page)!;
  await drag(page, 'P6', 50, 30);
  const chain = await urlSettled(page, before);
  const [a, b] = chain as [Point[], Point[]];
  // The second segment is the reference now: P3 = 2·P4 − P6, everything else stays.
  expect([b[0], b[2], b[3]]).toEqual([before[1]![0], before[1]![2], before[1]![3]]);
  expect([a[0], a[1], a[3]]).toEqual([before[0]![0], before[0]![1], before[0]![3]]);
  expectNear(a[2]!, sub(times(2, b[0]!), b[1]!), 1e-5, 'P3 = 2·P4 − P6');
  expectNear(
    await readPoint(cell(page, 'velocity-start')),
    await readPoint(cell(page, 'velocity-end')),
    DISPLAY_TOL,
    "Q2'(0) = Q1'(1)",
  );
  await expectBadges(page, { C1: true });
});

test('with C0 only, the same drag breaks C1: the badge says C1 fails', async ({ page }) => {
  await openApp(page, `scene=continuity&level=C0&basis=bezier&${C1_CHAIN}&t=0.5`);
  await expect(page.getByRole('radio', { name: 'C0', exact: true })).toBeChecked();
  // The chain is C1 as loaded (C0 enforced keeps it): every level up to C1 holds.
  await expectBadges(page, { C0: true, G1: true, C1: true, C2: false });
  const before = urlChain(page)!;
  await drag(page, 'P3', -60, -40);

  await expectBadges(page, { C0: true, G1: false, C1: false, G2: false, C2: false });
  const end = await readPoint(cell(page, 'velocity-end'));
  const start = await readPoint(cell(page, 'velocity-start'));
  expect(start).toEqual([3, -6]); // the second segment did not move
  expect(Math.hypot(end[0] - start[0], end[1] - start[1])).toBeGreaterThan(1);
  const chain = await urlSettled(page, before);
  expect(chain[1]).toEqual(before[1]);
  expect(chain[0]![3]).toEqual(chain[1]![0]); // C0 still: P4 = P5
});

test('switching the level to C2 moves the second segment so that C2 holds', async ({ page }) => {
  await openApp(page, 'scene=continuity');
  await expectBadges(page, { C0: true, G1: false, C1: false, C2: false });
  await page.getByRole('radio', { name: 'C2', exact: true }).check();
  await expectBadges(page, { C0: true, G1: true, C1: true, G2: true, C2: true });
  // Q1''(1) = 6(P2 − 2P3 + P4) = 6((1, 3) − (8, 8) + (5, 2)) = (−12, −18), on both sides now.
  expect(await readPoint(cell(page, 'acceleration-end'))).toEqual([-12, -18]);
  expectNear(await readPoint(cell(page, 'acceleration-start')), [-12, -18], DISPLAY_TOL, "Q2''(0)");
  await expect.poll(() => new URL(page.url()).searchParams.get('level')).toBe('C2');
  const [a, b] = urlChain(page)! as [Point[], Point[]];
  expect(a).toEqual(DEFAULT[0]);
  // P5 = P4, P6 = 2·P4 − P3 = (6, 0), P7 = P2 − 2P3 + P4 − P5 + 2P6 = (5, −5); P8 stays.
  expect(b).toEqual([
    [5, 2],
    [6, 0],
    [5, -5],
    [11, 1],
  ]);
  // Every plot is continuous now.
  await expect(page.locator('.held-sentence')).toContainText('accelerations');
});

test('G1 turns the second tangent onto the first one’s direction and keeps its own length', async ({
  page,
}) => {
  await openApp(page, 'scene=continuity');
  await page.getByRole('radio', { name: 'G1', exact: true }).check();
  await expectBadges(page, { C0: true, G1: true, C1: false, G2: false, C2: false });
  // |Q2'(0)| = |(9, 4.5)| = 1.5·|Q1'(1)|, so Q2'(0) = 1.5·(3, −6) = (4.5, −9): P6 = (6.5, −1).
  expectNear(await readPoint(cell(page, 'velocity-start')), [4.5, -9], DISPLAY_TOL, "Q2'(0)");
  expect(await readPoint(cell(page, 'velocity-end'))).toEqual([3, -6]);
  await expect(page.locator('[data-joint-gap="velocity"]')).toHaveText('3.354');
  await expect.poll(() => urlChain(page)?.[1]?.[1]).toEqual([6.5, -1]);
  await expect(page.locator('.held-sentence')).toContainText('share a direction, not a length');
});

test('keyboard only: pick C1 with the arrow keys, then move P3 with the arrow keys', async ({
  page,
}) => {
  await openApp(page, 'scene=continuity');
  await page.getByRole('radio', { name: 'C0', exact: true }).focus();
  await page.keyboard.press('ArrowRight'); // G1
  await page.keyboard.press('ArrowRight'); // C1
  await expect(page.getByRole('radio', { name: 'C1', exact: true })).toBeChecked();
  await expect(page.locator('.scene-host')).toHaveAttribute('data-scene', 'continuity');
  await expectBadges(page, { C0: true, G1: true, C1: true });
  const before = await expect
    .poll(() => new URL(page.url()).searchParams.get('level'))
    .toBe('C1')
    .then(() => urlChain(page)!);

  // Tab from the level picker to the handle P3.
  for (let i = 0; i < 20; i++) {
    await page.keyboard.press('Tab');
    const focused = await page.evaluate(
      () => (document.activeElement as HTMLElement | null)?.dataset.handle,
    );
    if (focused === 'P3') break;
  }
  await expect(handle(page, 'P3')).toBeFocused();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowUp');

  const chain = await urlSettled(page, before);
  const [a, b] = chain as [Point[], Point[]];
  const moved = sub(a[2]!, before[0]![2]!);
  expect(moved[0]).toBeGreaterThan(0);
  expect(moved[1]).toBeGreaterThan(0);
  expectNear(moved, [moved[0], moved[0] / 2], 1e-9, 'two steps right, one up');
  expectNear(b[1]!, sub(times(2, a[3]!), a[2]!), 1e-5, 'P6 = 2·P4 − P3');
  expectNear(
    await readPoint(cell(page, 'velocity-start')),
    await readPoint(cell(page, 'velocity-end')),
    DISPLAY_TOL,
    "Q2'(0) = Q1'(1)",
  );
  await expect(page.locator('.continuity-figure [aria-live="polite"]')).toContainText(
    'P3 moved to',
  );
  await expect(page.locator('.continuity-figure [aria-live="polite"]')).toContainText(
    'C0, G1, C1 hold',
  );
});

test('malformed URL parts are ignored politely and fall back to the defaults', async ({ page }) => {
  await openApp(page, 'scene=continuity&level=C7&g=1,2;3|4&t=banana&basis=nurbs');
  const notices = page.locator('.notice');
  await expect(notices).toHaveCount(4);
  await expect(notices.nth(0)).toContainText('“nurbs”');
  await expect(notices.nth(1)).toContainText('“C7”');
  await expect(notices.nth(2)).toContainText('segment 1 needs 4 points');
  await expect(notices.nth(3)).toContainText('“banana”');
  await expect(page.getByRole('radio', { name: 'C0', exact: true })).toBeChecked();
  // The default chain: Q1'(1) = 3((5, 2) − (4, 4)) = (3, −6), Q2'(0) = 3((8, 3.5) − (5, 2)) =
  // (9, 4.5): their dot product is 0, and |(−6, −10.5)| = 12.093.
  expect(await readPoint(cell(page, 'velocity-end'))).toEqual([3, -6]);
  expect(await readPoint(cell(page, 'velocity-start'))).toEqual([9, 4.5]);
  await expect(page.locator('[data-joint-gap="velocity"]')).toHaveText('12.093 (90° apart)');
  await expectBadges(page, { C0: true, G1: false, C1: false });
  await expect.poll(() => urlChain(page)).toEqual(DEFAULT);
});

test('a hand-written g that breaks the level is made to hold it; Hermite joins with R5 = R4', async ({
  page,
}) => {
  // Hermite rows P1; P4; R1; R4 per segment, the second starting away from the first.
  await openApp(page, 'scene=continuity&level=C1&basis=hermite&g=0,0;4,0;3,6;3,-6|5,1;8,0;0,3;3,0');
  await expect(page.getByLabel('Basis')).toHaveValue('hermite');
  await expectBadges(page, { C0: true, C1: true });
  expect(await readPoint(cell(page, 'velocity-end'))).toEqual([3, -6]);
  expect(await readPoint(cell(page, 'velocity-start'))).toEqual([3, -6]);
  await expect(handle(page, 'P4=P5')).toHaveCount(1);
  await expect(handle(page, 'R5')).toHaveCount(1);
  await expect
    .poll(() => urlChain(page)?.[1])
    .toEqual([
      [4, 0],
      [8, 0],
      [3, -6],
      [3, 0],
    ]);
});

test('Add segment joins a third one that obeys the level; the joint chooser reports it', async ({
  page,
}) => {
  await openApp(page, C1_URL);
  await page.getByRole('button', { name: '+ Add segment' }).click();
  await expect(handle(page, 'P8=P9')).toHaveCount(1);
  await expect(handle(page, 'P12')).toHaveCount(1);
  await expect.poll(() => urlChain(page)?.length).toBe(3);
  const joint = page.getByLabel('Joint', { exact: true });
  await expect(joint).toBeVisible();
  await joint.selectOption('1');
  await expect(page.locator('.badges-caption')).toHaveText('At joint 2 (t = 2):');
  await expectBadges(page, { C0: true, G1: true, C1: true });
  const [, b, c] = urlChain(page)! as [Point[], Point[], Point[]];
  expectNear(c[0]!, b[3]!, 1e-9, 'P9 = P8');
  expectNear(sub(c[1]!, c[0]!), sub(b[3]!, b[2]!), 1e-5, 'P10 − P9 = P8 − P7');
  await expect(page.getByRole('slider', { name: 't', exact: true })).toHaveAttribute('max', '3');
  await page.getByRole('button', { name: '− Remove segment' }).click();
  await expect(handle(page, 'P12')).toHaveCount(0);
  await expect(joint).toBeHidden();
});

test('Play moves the point at constant dt; the plots slider moves t by keyboard', async ({
  page,
}) => {
  await openApp(page, C1_URL);
  const slider = page.getByRole('slider', { name: 't', exact: true });
  await expect(slider).toHaveValue('0.5');
  await page.getByRole('button', { name: /^Play/ }).click();
  await expect.poll(async () => Number(await slider.inputValue())).toBeGreaterThan(0.6);
  await page.getByRole('button', { name: /^Pause/ }).click();
  await expect(page.getByRole('button', { name: /^Play/ })).toHaveAttribute(
    'aria-pressed',
    'false',
  );
  // The frame that shows the pause may still be on its way: read t after it.
  await page.evaluate(
    () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
  );
  const paused = await slider.inputValue();
  await page.waitForTimeout(300);
  expect(await slider.inputValue()).toBe(paused);

  const cursor = page.getByRole('slider', { name: 't on the plots' });
  await cursor.focus();
  await page.keyboard.press('End');
  await expect(slider).toHaveValue('2');
  // Q2(1) = P8 = (11, 1); Q2'(1) = 3(P8 − P7) = (6, 3): speed √45 = 6.708.
  await expect(page.locator('.plot-readout')).toContainText('segment 2, u = 1): Q = (11, 1)');
  await expect(page.locator('.speed-value')).toHaveText('6.708');
  await page.keyboard.press('Home');
  await expect(slider).toHaveValue('0');
});

test('“What’s C2?” reveals its answer on request, and can hold C2 at once', async ({ page }) => {
  await openApp(page, 'scene=continuity');
  const question = page.locator('.check-yourself details');
  await expect(question.locator('.answer')).toBeHidden();
  await question.locator('summary').click();
  await expect(question.locator('.answer')).toContainText('accelerations');
  await question.getByRole('button', { name: 'Hold C2 and see' }).click();
  await expect(page.getByRole('radio', { name: 'C2', exact: true })).toBeChecked();
  await expectBadges(page, { C2: true });
});
