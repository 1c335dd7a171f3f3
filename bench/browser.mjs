// The browser half of `npm run bench`: headless Chromium on the built app, measured in the page.
// The app exposes its frame probe with `?bench=1` (src/ui/shell/benchHooks.ts); an init script records
// input events, store flushes, frames and long tasks with performance.now().
import { chromium } from '@playwright/test';
import { chromiumArgs } from '../scripts/chromium-args.mjs';
import { worstInteraction } from './interactions.mjs';
import { quantile } from './stats.mjs';

export { chromiumArgs };

export const VIEWPORT = { width: 1280, height: 800 };

/** One 60 Hz frame. */
const FRAME_MS = 1000 / 60;
/**
 * rAF timestamps are coarsened to 0.1 ms and follow the compositor's tick, so back-to-back
 * on-time frames read 16.6, 16.8, 16.7 ms…: a raw "> 16.7 ms" count is mostly that jitter.
 * A frame whose work overran pushes the next one a whole period later (≈ 33 ms), so any
 * threshold a little above the period counts the real ones.
 */
const RAF_JITTER_MS = 1;

export async function launch(executablePath) {
  return chromium.launch({ executablePath, args: chromiumArgs(executablePath) });
}

/** Runs in the page before the app: the recorder. Kept free of outside references. */
function recorder() {
  const rec = { inputs: [], flushes: [], callbacks: [], frames: [], longTasks: [], events: [] };
  window.__benchRec = rec;
  // Every animation-frame callback's frame time and end: a frame's work may go on after the
  // store's flush (a figure that draws in its own callback).
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (callback) =>
    raf((ts) => {
      const start = performance.now();
      try {
        callback(ts);
      } finally {
        rec.callbacks.push([ts, performance.now(), start]);
      }
    });
  // [dispatched, timeStamp, handled]: capturing on window is the first listener to see the
  // event, bubbling on window the last (after the app's own handlers).
  const seen = new WeakMap();
  const onInput = (e) => {
    const entry = [performance.now(), e.timeStamp, NaN];
    seen.set(e, entry);
    rec.inputs.push(entry);
  };
  const onHandled = (e) => {
    const entry = seen.get(e);
    if (entry) entry[2] = performance.now();
  };
  for (const type of ['pointermove', 'keydown']) {
    window.addEventListener(type, onInput, { capture: true });
    window.addEventListener(type, onHandled);
  }
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) rec.longTasks.push([e.startTime, e.duration]);
    }).observe({ type: 'longtask', buffered: true });
  } catch {
    // No long-task timing in this browser: the count stays 0 and the bench says so.
    rec.noLongTasks = true;
  }
  // Event Timing: each input event's time from its timeStamp to the next paint after its
  // handlers; the lowest threshold the API allows (16 ms, durations in steps of 8 ms).
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) {
        rec.events.push([e.name, e.interactionId ?? 0, e.startTime, e.duration]);
      }
    }).observe({ type: 'event', durationThreshold: 16, buffered: true });
  } catch {
    rec.noEventTiming = true;
  }
  let api;
  Object.defineProperty(window, '__curvesLabBench', {
    configurable: true,
    get: () => api,
    set(value) {
      api = value;
      value.frameProbe.onFlush = (startedAt, endedAt) => {
        rec.flushes.push([startedAt, endedAt]);
      };
    },
  });
  rec.startFrames = () => {
    rec.frames = [];
    rec.framesOn = true;
    const loop = (ts) => {
      rec.frames.push(ts);
      if (rec.framesOn) requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  };
}

export async function openPage(browser, url, { bench = true } = {}) {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  if (bench) await page.addInitScript(recorder);
  await page.goto(url);
  await page.waitForSelector('html[data-ready="true"]', { timeout: 60_000 });
  return { page, context, errors };
}

/**
 * The page's performance.now() step (5 µs when cross-origin isolated, 100 µs otherwise) and
 * whether it is isolated: the resolution of every time the bench measures in the page.
 */
export async function pageTimer(page) {
  return page.evaluate(() => {
    let step = Infinity;
    let last = performance.now();
    for (let i = 0, seen = 0; i < 1e6 && seen < 20; i++) {
      const t = performance.now();
      if (t !== last) {
        step = Math.min(step, t - last);
        last = t;
        seen++;
      }
    }
    return { stepMs: step, crossOriginIsolated: window.crossOriginIsolated };
  });
}

/** Input events a second that reached the page. */
function moveRate(inputs) {
  if (inputs.length < 2) return NaN;
  return ((inputs.length - 1) * 1000) / (inputs[inputs.length - 1][0] - inputs[0][0]);
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/**
 * One sample per frame that did work, for the first input event of that frame:
 * - work: the app's handlers of the frame's input events (dispatch to the last listener) plus
 *   the frame's scripts from the start of the store's flush to the end of the frame's last
 *   animation-frame callback (a figure may draw in its own) — all the work the input causes in
 *   that frame, without the wait for the frame;
 * - latency: from the event's dispatch to the end of those scripts (the wait included);
 * - flush: from the dispatch to the end of the store's flush alone;
 * - fromStamp: from the event's timeStamp (when the browser took it) to the end of the scripts.
 */
export function frameSamples(rec, from = -Infinity, to = Infinity) {
  const inputs = rec.inputs.filter(([t]) => t >= from && t <= to);
  const callbacks = rec.callbacks.slice().sort((a, b) => a[1] - b[1]);
  const frameEnd = new Map();
  for (const [ts, end] of callbacks) frameEnd.set(ts, Math.max(frameEnd.get(ts) ?? end, end));
  const groups = new Map();
  let i = -1;
  for (const [startedAt, endedAt] of rec.flushes.slice().sort((a, b) => a[0] - b[0])) {
    while (i + 1 < inputs.length && inputs[i + 1][0] <= startedAt) i++;
    if (i < 0 || startedAt > to) continue;
    groups.set(i, Math.max(groups.get(i) ?? -Infinity, endedAt));
  }
  const work = [];
  const latency = [];
  const flush = [];
  const fromStamp = [];
  for (const [k, flushEnd] of groups) {
    const [dispatched, stamp] = inputs[k];
    // The flush's own callback: the first to end at or after the flush.
    const own = callbacks.find(([, end]) => end >= flushEnd);
    const scriptsStart = own ? own[2] : dispatched;
    const scriptsEnd = own ? Math.max(flushEnd, frameEnd.get(own[0])) : flushEnd;
    let handlers = 0;
    for (let j = k; j < inputs.length && inputs[j][0] < scriptsStart; j++) {
      const [at, , handled] = inputs[j];
      if (Number.isFinite(handled)) handlers += Math.min(handled, scriptsStart) - at;
    }
    work.push(handlers + (scriptsEnd - Math.max(scriptsStart, dispatched)));
    latency.push(scriptsEnd - dispatched);
    flush.push(flushEnd - dispatched);
    fromStamp.push(scriptsEnd - stamp);
  }
  return { work, latency, flush, fromStamp, inputs: inputs.length };
}

export const summary = (values) => ({
  median: quantile(values, 0.5),
  p95: quantile(values, 0.95),
  max: values.length ? Math.max(...values) : NaN,
  count: values.length,
});

/** Whether the curve, the blending plot and the five matrices are all inside the viewport. */
async function labVisibility(page) {
  return page.evaluate(() => {
    const inside = (el) => {
      const r = el.getBoundingClientRect();
      return r.width > 0 && r.height > 0 && r.top >= 0 && r.left >= 0 && r.bottom <= innerHeight;
    };
    const matrices = [...document.querySelectorAll('[data-matrix]')];
    const canvases = [...document.querySelectorAll('canvas')];
    return {
      matrices: matrices.map((m) => m.dataset.matrix).join(''),
      allVisible: matrices.length === 5 && matrices.every(inside) && canvases.length >= 2,
      canvasesVisible: canvases.filter(inside).length,
    };
  });
}

/**
 * `moves` pointer moves at `rate` a second along a loop of 140 × 100 px that starts and ends at
 * `at`, once every 2.5 s; the button is held by the caller. Sent on the clock, not after the
 * previous one is acknowledged, as a real mouse does; the browser keeps their order.
 */
export async function dragLoop(page, at, { moves, rate }) {
  const interval = 1000 / rate;
  const t0 = Date.now();
  const sent = [];
  for (let i = 1; i <= moves; i++) {
    const wait = t0 + i * interval - Date.now();
    if (wait > 1) await sleep(wait);
    const a = (2 * Math.PI * i) / (2.5 * rate);
    sent.push(page.mouse.move(at.x + 70 * Math.sin(a), at.y + 50 * (1 - Math.cos(a))));
  }
  await Promise.all(sent);
}

/** The pointer over the lab's handle P2, left there 100 ms; resolves with where it is. */
/** The pointer over the lab's handle P2, the one its drags move. */
export async function hoverLabP2(page) {
  const box = await page.locator('[data-handle="P2"]').boundingBox();
  if (!box) throw new Error('no [data-handle="P2"] in the lab');
  const at = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  await page.mouse.move(at.x, at.y);
  await sleep(100);
  return at;
}

/**
 * A scripted drag of handle P2 in the lab: `moves` pointer moves at `rate` a second along a
 * loop, by page.mouse (real input events through the browser). naive: every matrix typeset
 * again on every update.
 */
export async function dragRun(browser, base, { naive, moves, rate }) {
  const { page, context, errors } = await openPage(browser, `${base}?scene=lab&bench=1`);
  try {
    const hooked = await page.evaluate((on) => {
      const api = window.__curvesLabBench;
      if (!api) return false;
      api.naive(on);
      return true;
    }, naive);
    if (!hooked)
      throw new Error('the page has no window.__curvesLabBench: is benchHooks imported?');
    const visible = await labVisibility(page);
    const timer = await pageTimer(page);
    const { x: cx, y: cy } = await hoverLabP2(page);
    const before = await page.evaluate(() => ({
      t: performance.now(),
      renders: window.__curvesLabBench.texStats.renders,
      cellUpdates: window.__curvesLabBench.texStats.cellUpdates,
    }));
    await page.mouse.down();
    await page.evaluate(() => window.__benchRec.startFrames());
    await dragLoop(page, { x: cx, y: cy }, { moves, rate });
    await sleep(100);
    await page.mouse.up();
    const rec = await page.evaluate((b) => {
      const r = window.__benchRec;
      r.framesOn = false;
      const after = performance.now();
      return {
        ...r,
        from: b.t,
        to: after,
        renders: window.__curvesLabBench.texStats.renders - b.renders,
        cellUpdates: window.__curvesLabBench.texStats.cellUpdates - b.cellUpdates,
      };
    }, before);
    const samples = frameSamples(rec, rec.from, rec.to);
    const frames = rec.frames;
    const deltas = frames.slice(1).map((t, k) => t - frames[k]);
    // Frames after the first second of the drag (the window).
    const late = deltas.filter((_, k) => frames[k + 1] - frames[0] >= 1000);
    const longTasks = rec.longTasks.filter(([t]) => t >= rec.from && t <= rec.to);
    return {
      visible,
      timer,
      samples,
      framesOver: late.filter((d) => d > 16.7).length,
      framesOverPeriod: late.filter((d) => d > FRAME_MS + RAF_JITTER_MS).length,
      framesDropped: late.filter((d) => d > 1.5 * (1000 / 60)).length,
      frameCount: late.length,
      longestFrame: late.length ? Math.max(...late) : NaN,
      longTasks: longTasks.length,
      longTaskSupported: !rec.noLongTasks,
      rendersPerFrame: rec.renders / Math.max(1, samples.work.length),
      cellUpdatesPerFrame: rec.cellUpdates / Math.max(1, samples.work.length),
      movesPerSec: moveRate(rec.inputs.filter(([t]) => t >= rec.from && t <= rec.to)),
      errors,
    };
  } finally {
    await context.close();
  }
}

/**
 * Startup of the lab on a fresh context (a first visit): navigation to the app's mark
 * `curves-lab:first-render` (canvas drawn, matrices typeset, fonts in), and what it loaded
 * for it.
 */
export async function startupRun(browser, base, path) {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const requests = [];
  page.on('request', (r) => requests.push({ url: r.url(), type: r.resourceType() }));
  try {
    await page.goto(`${base}${path}`);
    const mark = path.includes('bench-blank') ? 'bench:blank' : 'curves-lab:first-render';
    const handle = await page.waitForFunction(
      (name) => performance.getEntriesByName(name)[0]?.startTime,
      mark,
      { timeout: 60_000, polling: 16 },
    );
    const ms = await handle.jsonValue();
    // Let late font requests (first layout of KaTeX's glyphs) arrive.
    await sleep(300);
    const fcp = await page.evaluate(
      () => performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? NaN,
    );
    // What the first complete render needed: the files asked for before it. What the page
    // fetches once it is up (KaTeX at idle, the service worker's precache) is not the first view's.
    const before = new Set(
      await page.evaluate(
        (at) =>
          performance
            .getEntriesByType('resource')
            .filter((e) => e.startTime <= at)
            .map((e) => e.name),
        ms,
      ),
    );
    const initial = requests.filter((r) => r.type === 'document' || before.has(r.url));
    return { ms, fcp, requests: initial };
  } finally {
    await context.close();
  }
}

/** The scenes the built app lists in its scene menu (src/ui/scenes/catalog.ts), in order. */
export async function sceneIds(browser, base) {
  const { page, context } = await openPage(browser, base, { bench: false });
  try {
    return await page.$$eval('.scene-select option', (options) =>
      options.map((o) => o.value).filter((v) => v !== ''),
    );
  } finally {
    await context.close();
  }
}

/**
 * A scene with n points or segments, from its URL: `moves` small pointer moves of the handle
 * near the middle of the figure, each left to render before the next; the time from each move
 * to the end of the update it caused.
 */
export async function sceneRun(browser, base, { query, moves }) {
  const { page, context, errors } = await openPage(browser, `${base}?${query}&bench=1`);
  try {
    // A figure may show its handles only when few segments are in view: zoom in on the middle.
    for (let i = 0; i < 16; i++) {
      const zoom = await page.evaluate(() => {
        if (document.querySelector('[data-handle]')) return undefined;
        const canvas = document
          .querySelector('.handle-layer')
          ?.parentElement?.querySelector('canvas');
        const r = canvas?.getBoundingClientRect();
        return r ? { x: r.left + r.width / 2, y: r.top + r.height / 2 } : undefined;
      });
      if (!zoom) break;
      await page.mouse.move(zoom.x, zoom.y);
      await page.mouse.wheel(0, -600);
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0))));
    }
    const state = await page.evaluate(() => {
      const all = [...document.querySelectorAll('[data-handle]')];
      const middle = all[Math.floor(all.length / 2)];
      const r = middle?.getBoundingClientRect();
      // Handles may overlap when there are many: grab whichever one is on top there.
      const x = r ? r.left + r.width / 2 : 0;
      const y = r ? r.top + r.height / 2 : 0;
      const top = r ? document.elementFromPoint(x, y)?.closest('[data-handle]') : null;
      return {
        hooked: Boolean(window.__curvesLabBench),
        handles: all.length,
        notices: [...document.querySelectorAll('.notice')].map((n) => n.textContent ?? ''),
        at: top ? { x, y, label: top.dataset.handle } : undefined,
      };
    });
    if (!state.hooked) return { ok: false, why: 'no bench hooks in the page' };
    if (state.notices.length) return { ok: false, why: `the scene said: ${state.notices[0]}` };
    if (state.handles === 0) return { ok: false, why: 'no handle on the page, even zoomed in' };
    if (errors.length) return { ok: false, why: `page error: ${errors[0]}` };
    if (!state.at)
      return { ok: false, why: 'no handle can be grabbed in the middle of the figure' };
    const { x, y } = state.at;
    await page.mouse.move(x, y);
    await page.mouse.down();
    const from = await page.evaluate(() => performance.now());
    for (let i = 1; i <= moves; i++) {
      // A small circle, radius 8 px: every move changes the geometry.
      const a = (2 * Math.PI * i) / moves;
      await page.mouse.move(x + 8 * Math.sin(a), y + 8 * (1 - Math.cos(a)));
      // Until the frame is rendered: one move, one update.
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0))));
    }
    await page.mouse.up();
    const rec = await page.evaluate(() => window.__benchRec);
    const samples = frameSamples(rec, from, Infinity);
    if (samples.work.length < moves / 2) {
      return { ok: false, why: `only ${samples.work.length} of ${moves} moves caused an update` };
    }
    return {
      ok: true,
      median: quantile(samples.work, 0.5),
      samples,
      handle: state.at.label,
      errors,
    };
  } finally {
    await context.close();
  }
}

/**
 * Work per frame from the animation-frame callbacks themselves, for changes that do not go
 * through a store (turning the 3D view redraws in the view's own callback): per frame, the
 * handlers of the input events since the frame before plus every callback of the frame.
 */
export function callbackFrameWork(rec, from, to) {
  const frames = new Map();
  for (const [ts, end, start] of rec.callbacks) {
    if (start < from || start > to) continue;
    const f = frames.get(ts) ?? { start, end, work: 0 };
    f.work += end - start;
    f.start = Math.min(f.start, start);
    f.end = Math.max(f.end, end);
    frames.set(ts, f);
  }
  const ordered = [...frames.values()].sort((a, b) => a.start - b.start);
  const inputs = rec.inputs.filter(([t]) => t >= from && t <= to);
  const work = [];
  let j = 0;
  let previousEnd = from;
  for (const f of ordered) {
    let handlers = 0;
    let any = false;
    while (j < inputs.length && inputs[j][0] < f.start) {
      const [at, , handled] = inputs[j];
      if (at >= previousEnd && Number.isFinite(handled))
        handlers += Math.min(handled, f.start) - at;
      any = true;
      j++;
    }
    previousEnd = f.end;
    // Frames with no input before them did no work for the gesture (the frame counter's own).
    if (any) work.push(handlers + f.work);
  }
  return { work };
}

/** Whether the 3D view and the three draughtsman's views are all inside the viewport. */
async function spaceVisibility(page) {
  return page.evaluate(() => {
    const stages = [...document.querySelectorAll('.space-stage')];
    const inside = (el) => {
      const r = el.getBoundingClientRect();
      return r.width > 0 && r.height > 0 && r.top >= 0 && r.left >= 0 && r.bottom <= innerHeight;
    };
    return {
      views: stages.map((s) => s.dataset.view).join(' '),
      allVisible: stages.length === 4 && stages.every(inside),
    };
  });
}

/** The pointer over what the gesture grabs in the paths scene's 3D view ('handle': joint P4; 'orbit': its background). */
export async function hoverSpaceGrip(page, gesture) {
  const main = page.locator('.space-stage[data-view="main"]');
  const box =
    gesture === 'handle'
      ? await main.locator('[data-handle="P4"]').boundingBox()
      : await main.locator('canvas').boundingBox();
  if (!box) throw new Error('no 3D view in the paths scene');
  const at =
    gesture === 'handle'
      ? { x: box.x + box.width / 2, y: box.y + box.height / 2 }
      : { x: box.x + 30, y: box.y + 30 };
  await page.mouse.move(at.x, at.y);
  await sleep(100);
  return at;
}

/**
 * A scripted drag in the movement-paths scene with its three draughtsman's views shown
 * (`views=1`): `gesture` 'handle' drags joint P4 in the 3D view (every view redrawn, the speed
 * plot and readouts updated), 'orbit' drags the 3D view's background (the view turns); `moves`
 * pointer moves at `rate` a second along the same loop as the lab's drag.
 */
export async function spaceDragRun(browser, base, { gesture, moves, rate }) {
  const { page, context, errors } = await openPage(browser, `${base}?scene=paths&views=1&bench=1`);
  try {
    const visible = await spaceVisibility(page);
    const { x: cx, y: cy } = await hoverSpaceGrip(page, gesture);
    const from = await page.evaluate(() => performance.now());
    await page.mouse.down();
    await page.evaluate(() => window.__benchRec.startFrames());
    await dragLoop(page, { x: cx, y: cy }, { moves, rate });
    await sleep(100);
    await page.mouse.up();
    const rec = await page.evaluate(() => {
      const r = window.__benchRec;
      r.framesOn = false;
      return { ...r, to: performance.now() };
    });
    const samples =
      gesture === 'handle' ? frameSamples(rec, from, rec.to) : callbackFrameWork(rec, from, rec.to);
    const frames = rec.frames;
    const deltas = frames.slice(1).map((t, k) => t - frames[k]);
    const late = deltas.filter((_, k) => frames[k + 1] - frames[0] >= 1000);
    return {
      visible,
      samples,
      framesOverPeriod: late.filter((d) => d > FRAME_MS + RAF_JITTER_MS).length,
      frameCount: late.length,
      longestFrame: late.length ? Math.max(...late) : NaN,
      movesPerSec: moveRate(rec.inputs.filter(([t]) => t >= from && t <= rec.to)),
      errors,
    };
  } finally {
    await context.close();
  }
}

/**
 * Interaction to next paint in the lab (Event Timing, bench/interactions.mjs): a drag of P2
 * (two seconds of moves at 60 a second; its interaction is the pointerdown and pointerup), then
 * `switches` basis switches from the keyboard (the basis menu focused, ↓ or ↑), each left to
 * paint before the next. Returns the drag's latency and the worst switch's.
 */
export async function interactionRun(browser, base, { switches = 3 } = {}) {
  const { page, context, errors } = await openPage(browser, `${base}?scene=lab&bench=1`);
  try {
    if (await page.evaluate(() => window.__benchRec.noEventTiming)) {
      return { ok: false, why: 'no Event Timing in this browser' };
    }
    const { x: cx, y: cy } = await hoverLabP2(page);
    const dragFrom = await page.evaluate(() => performance.now());
    await page.mouse.down();
    await dragLoop(page, { x: cx, y: cy }, { moves: 120, rate: 60 });
    await page.mouse.up();
    await sleep(300);
    const switchFrom = await page.evaluate(() => performance.now());
    await page.focus('#lab-basis');
    const bases = [];
    for (let i = 0; i < switches; i++) {
      await page.keyboard.press(i % 2 === 0 ? 'ArrowDown' : 'ArrowUp');
      await sleep(400);
      bases.push(await page.$eval('#lab-basis', (s) => s.value));
    }
    // Event Timing reports an entry after its paint: let the last one arrive.
    await sleep(300);
    const events = await page.evaluate(() => window.__benchRec.events);
    return {
      ok: true,
      drag: worstInteraction(events, 'pointerdown', dragFrom, switchFrom),
      basis: worstInteraction(events, 'keydown', switchFrom),
      bases,
      errors,
    };
  } finally {
    await context.close();
  }
}
