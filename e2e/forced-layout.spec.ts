/**
 * Nothing a drag or a basis switch runs waits for a layout (issue 20, item 3): the page is laid
 * out once a frame, after the frame's scripts, never in the middle of them. Chromium's trace
 * says when a layout ran inside a script (a "forced" one: a read of a box, or canvas text inside
 * a size container); the drag's reads of boxes are also counted in the page. The same holds for
 * the page's styles: canvas text waits for them, so a canvas drawn after new formulas went in
 * restyles them from inside the script.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, settled, test } from './fixtures';
import { traceMainThread } from './mainThreadTrace';
import { holdHandle } from './spaceViewPage';

/** Trace events of the script kinds a layout may be forced from. */
const SCRIPT_EVENTS = new Set(['FunctionCall', 'EventDispatch', 'FireAnimationFrame', 'TimerFire']);

/** A layout or restyle a script waited for: its caller, and how many elements it restyled. */
interface Forced {
  /** 'Layout', or 'UpdateLayoutTree' (a recalculation of style). */
  readonly kind: string;
  readonly caller: string;
  readonly elements: number;
}

/**
 * Runs `act` under Chromium's tracing; returns each work of `kinds` (a layout, a restyle) that ran
 * inside a script with the script's stack under it: one the app's code waited for. (The
 * browser's own layouts inside an event, e.g. a select's new text before its input event, have
 * no script stack.)
 */
async function forcedWork(
  page: Page,
  act: () => Promise<void>,
  kinds: readonly ('Layout' | 'UpdateLayoutTree')[],
): Promise<Forced[]> {
  const own = await traceMainThread(
    page,
    ['devtools.timeline', 'disabled-by-default-devtools.timeline.stack'],
    act,
  );
  const scripts = own.filter((e) => SCRIPT_EVENTS.has(e.name));
  return own
    .filter((e) => kinds.includes(e.name as 'Layout') && e.args?.beginData?.stackTrace?.length)
    .filter((l) => scripts.some((s) => s.ts <= l.ts && l.ts + l.dur! <= s.ts + s.dur!))
    .map((l) => {
      const top = l.args!.beginData!.stackTrace![0]!;
      const caller = `${top.functionName} (${top.url.split('/').pop()})`;
      return { kind: l.name, caller, elements: l.args?.elementCount ?? 0 };
    });
}

/** The callers of the layouts a script forced while `act` ran. */
async function forcedLayouts(page: Page, act: () => Promise<void>): Promise<string[]> {
  return (await forcedWork(page, act, ['Layout'])).map((f) => f.caller);
}

test('a basis switch lays the page out only in its frame, never from a script', async ({
  page,
}) => {
  await openApp(page, 'scene=lab&basis=bezier');
  await page.focus('#lab-basis');
  const forced = await forcedLayouts(page, async () => {
    for (const key of ['ArrowDown', 'ArrowUp', 'ArrowUp']) {
      await page.keyboard.press(key);
      await settled(page);
    }
  });
  // The switches happened: Catmull-Rom, Bezier, Hermite, with their blending plots drawn.
  await expect(page.locator('#lab-basis')).toHaveValue('hermite');
  await expect(page.locator('.blending-plot .part-title')).toHaveText(/^Hermite blending/);
  expect(forced, 'layouts forced by a script').toEqual([]);
});

test('a basis switch restyles its new formulas in its frame, not from a script', async ({
  page,
}) => {
  await openApp(page, 'scene=lab&basis=bezier');
  await page.focus('#lab-basis');
  const forced = await forcedWork(page, async () => {
    for (const key of ['ArrowDown', 'ArrowUp', 'ArrowUp']) {
      await page.keyboard.press(key);
      await settled(page);
    }
  }, ['UpdateLayoutTree']);
  await expect(page.locator('#lab-basis')).toHaveValue('hermite');
  await expect(page.locator('.blending-plot .part-title')).toHaveText(/^Hermite blending/);
  // What a canvas's text may still wait for: the plane's few handles and words (at most a
  // handful of elements a switch), never the hundreds of a new legend, M or label.
  const restyled = forced.reduce((sum, f) => sum + f.elements, 0);
  expect(restyled, `elements restyled from a script: ${JSON.stringify(forced)}`).toBeLessThan(40);
});

/** Counts, in the page, every read of a box or of computed style while `on` is set. */
async function countLayoutReads(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as { __layoutReads: string[]; __countReads: boolean };
    w.__layoutReads = [];
    w.__countReads = false;
    const note = (what: string): void => {
      if (w.__countReads) w.__layoutReads.push(what);
    };
    const wrap = (proto: object, name: string): void => {
      const d = Object.getOwnPropertyDescriptor(proto, name);
      if (!d) return;
      if (typeof d.value === 'function') {
        const f = d.value as (...a: unknown[]) => unknown;
        Object.defineProperty(proto, name, {
          ...d,
          value(this: unknown, ...a: unknown[]) {
            note(name);
            return f.apply(this, a);
          },
        });
      } else if (d.get) {
        const get = d.get;
        Object.defineProperty(proto, name, {
          ...d,
          get(this: unknown) {
            note(name);
            return get.call(this);
          },
        });
      }
    };
    for (const name of ['getBoundingClientRect', 'getClientRects']) wrap(Element.prototype, name);
    for (const name of ['clientWidth', 'clientHeight', 'scrollWidth', 'scrollHeight'])
      wrap(Element.prototype, name);
    for (const name of ['offsetWidth', 'offsetHeight', 'offsetLeft', 'offsetTop'])
      wrap(HTMLElement.prototype, name);
    for (const name of ['offsetX', 'offsetY']) wrap(MouseEvent.prototype, name);
    wrap(window, 'getComputedStyle');
  });
}

/**
 * A drag from `from` by 30 moves of (dx, dy) px, the button already down: the reads of boxes
 * its moves made, and the layouts a script forced, from the first move to the last frame.
 */
async function dragReads(
  page: Page,
  from: { x: number; y: number },
  dx: number,
  dy: number,
): Promise<{ reads: string[]; forced: string[] }> {
  const counting = (on: boolean) =>
    page.evaluate((v) => ((window as unknown as { __countReads: boolean }).__countReads = v), on);
  const forced = await forcedLayouts(page, async () => {
    await counting(true);
    for (let i = 1; i <= 30; i++) {
      await page.mouse.move(from.x + i * dx, from.y + i * dy);
      if (i % 5 === 0) await settled(page);
    }
    await settled(page);
    await counting(false);
  });
  await page.mouse.up();
  const reads = await page.evaluate(
    () => (window as unknown as { __layoutReads: string[] }).__layoutReads,
  );
  return { reads, forced };
}

test('a drag of a point reads no box and forces no layout', async ({ page }) => {
  await countLayoutReads(page);
  await openApp(page, 'scene=lab&basis=bezier&g=0,0;1,3;5,4;6,1&t=0.3');
  const box = (await page.locator('[data-handle="P2"]').boundingBox())!;
  const from = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await settled(page);
  const { reads, forced } = await dragReads(page, from, -6, 4);
  // The drag happened: P2 went left and down.
  await expect(page.getByLabel('P2 x', { exact: true })).not.toHaveValue('1');
  expect(reads, 'reads of boxes during the drag').toEqual([]);
  expect(forced, 'layouts forced by a script').toEqual([]);
});

test('turning the 3D view by its background reads no box and forces no layout', async ({
  page,
}) => {
  await countLayoutReads(page);
  await openApp(page, 'scene=paths&views=1&steps=0');
  const canvas = page.locator('.space-stage[data-view="main"] canvas');
  const yaw = async () =>
    (
      JSON.parse(
        (await page.locator('.space-stage[data-view="main"]').getAttribute('data-camera'))!,
      ) as {
        yaw: number;
      }
    ).yaw;
  const before = await yaw();
  const box = (await canvas.boundingBox())!;
  // A corner of the ground, away from every point.
  const from = { x: box.x + 24, y: box.y + 24 };
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await settled(page);
  const { reads, forced } = await dragReads(page, from, 4, 0);
  expect(await yaw(), 'the view turned').not.toBeCloseTo(before, 3);
  expect(reads, 'reads of boxes during the turn').toEqual([]);
  expect(forced, 'layouts forced by a script').toEqual([]);
});

/**
 * A drag of `handle` in the 3D view, its three views shown: the styles or layouts a script
 * forced, and whether the handle moved.
 */
async function spaceDragForced(page: Page, handle: string): Promise<string[]> {
  const { grip, before, from } = await holdHandle(page, handle);
  await settled(page);
  // Every view's buttons move with the point; every view writes its points' names on its canvas.
  const forced = await forcedWork(page, async () => {
    for (let i = 1; i <= 20; i++) {
      await page.mouse.move(from.x - 3 * i, from.y + 2 * i);
      if (i % 5 === 0) await settled(page);
    }
    await settled(page);
  }, ['Layout', 'UpdateLayoutTree']);
  await page.mouse.up();
  expect(await grip.getAttribute('data-world'), 'the point moved').not.toBe(before);
  return forced.map((f) => `${f.kind}: ${f.caller}`);
}

test('a drag of a joint in the 3D view with its three views forces no style or layout', async ({
  page,
}) => {
  await openApp(page, 'scene=paths&views=1');
  expect(await spaceDragForced(page, 'P4'), 'style or layout forced by a script').toEqual([]);
});

test('a drag that rescales the paths scene’s speed plot forces no style: the plot is drawn before the views’ buttons move', async ({
  page,
}) => {
  await openApp(page, 'scene=paths&views=1');
  // The summary names the fastest constant-dt speed: the plot's value axis is fitted to it.
  const fastest = async () =>
    Number(
      /to ([\d.]+) units\/s/.exec((await page.locator('.paths-speed-summary').textContent())!)![1],
    );
  const before = await fastest();
  const { from } = await holdHandle(page, 'P4');
  await settled(page);
  const forced = await forcedWork(page, async () => {
    for (let i = 1; i <= 12; i++) {
      await page.mouse.move(from.x + 14 * i, from.y - 6 * i);
      await settled(page);
    }
  }, ['Layout', 'UpdateLayoutTree']);
  await page.mouse.up();
  // The joint went far enough for the axis to take another top (every frame redraws the plot).
  expect(await fastest(), 'the fastest speed').toBeGreaterThan(1.5 * before);
  expect(
    forced.map((f) => `${f.kind}: ${f.caller}`),
    'style or layout forced by a script',
  ).toEqual([]);
});

test('a drag of a point in the lab’s 3D view with its three views forces no style or layout', async ({
  page,
}) => {
  await openApp(page, 'scene=lab&dim=3&basis=bezier&g=0,0,0;1,3,2;5,4,4;6,1,1&t=0.3');
  await page.getByLabel('Top, front, side').check();
  await settled(page);
  // The matrices and the table are written before the views are drawn in the lab's frame.
  expect(await spaceDragForced(page, 'P2'), 'style or layout forced by a script').toEqual([]);
});
