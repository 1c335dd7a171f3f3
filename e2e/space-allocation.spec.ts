/**
 * A drag in the 3D view allocates little per frame (issue 20: the 3D drag's p95). Every frame
 * of a drag repaints four views; what the frames allocate is collected by scavenges inside later
 * drag frames, and in a trace of a 10 s drag of P4 (load 8-9) such frames were about half of the
 * slowest tenth: 40-46 frames of ~230 ran a scavenge at about 1 MB a frame, 6-14 at 400 kB.
 * Chromium's sampling heap profiler (CDP HeapProfiler, objects collected by either GC included)
 * counts the bytes each move's frame allocated.
 */
import type { Page } from '@playwright/test';
import { expect, openApp, settled, test } from './fixtures';
import { holdHandle } from './spaceViewPage';

/** Moves of the drag measured, each left to paint before the next. */
const MOVES = 40;

/** The kB each move of `handle` allocates in the paths scene's four views (mean of MOVES). */
async function kilobytesPerMove(page: Page, handle: string): Promise<number> {
  const { grip, before, from } = await holdHandle(page, handle);
  // A few moves first: what the drag's first frame makes once (its bitmaps) is not per frame.
  for (let i = 1; i <= 5; i++) await page.mouse.move(from.x - i, from.y + i);
  await settled(page);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.enable');
  await cdp.send('HeapProfiler.startSampling', {
    samplingInterval: 256,
    includeObjectsCollectedByMajorGC: true,
    includeObjectsCollectedByMinorGC: true,
  });
  for (let i = 1; i <= MOVES; i++) {
    const a = (2 * Math.PI * i) / MOVES;
    await page.mouse.move(from.x - 5 + 40 * Math.sin(a), from.y + 5 + 30 * (1 - Math.cos(a)));
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => done(null))));
  }
  const { profile } = await cdp.send('HeapProfiler.stopSampling');
  await cdp.detach();
  await page.mouse.up();
  expect(await grip.getAttribute('data-world'), 'the point moved').not.toBe(before);
  interface Node {
    selfSize: number;
    children: Node[];
  }
  const total = (n: Node): number => n.selfSize + n.children.reduce((s, c) => s + total(c), 0);
  return total(profile.head as Node) / MOVES / 1024;
}

test('a drag of a joint in the 3D view with its three views allocates under 450 kB a frame (it was about 1 MB)', async ({
  page,
}) => {
  await openApp(page, 'scene=paths&views=1');
  const kb = await kilobytesPerMove(page, 'P4');
  console.log(`paths, P4 in the 3D view: ${kb.toFixed(0)} kB a move`);
  expect(kb, 'kB allocated a move').toBeLessThan(450);
});
