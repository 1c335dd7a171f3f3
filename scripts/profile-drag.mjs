// `npm run bench:profile`: where the lab's drag frame goes (issue 20, item 3). Builds the app
// (minified, as shipped, with source maps) into a temp folder, opens the lab with the bench's hooks, and records a CPU profile
// (Chromium's Profiler over CDP, sampled every 50 µs) of a 10 s drag of P2. Prints the time under
// the store's flush per part (the source file of each listener it calls) and per function, per
// flush. Not a test and not part of `npm test`; compare runs made one after the other. KaTeX's
// and the other packages' frames are named by their package.
//   PROFILE_PORT=n  port of its own vite preview (default 4352)
import { readFileSync, rmSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { dragLoop, launch, openPage } from '../bench/browser.mjs';
import { flushProfile, sourceLookup } from '../bench/profile.mjs';
import { startPreview } from '../bench/server.mjs';
import { findBrowser, NO_BROWSER_MESSAGE } from './find-browser.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const work = join(tmpdir(), `curves-lab-profile-${process.pid}`);
const outDir = join(work, 'dist');
const PORT = Number(process.env.PROFILE_PORT ?? 4352);
const DRAG = { moves: 600, rate: 60 };

const executablePath = await findBrowser();
if (!executablePath) throw new Error(NO_BROWSER_MESSAGE);
const loadBefore = loadavg()[0];
await build({ root, logLevel: 'warn', build: { outDir, emptyOutDir: true, sourcemap: true } });

/** Each asset URL's source map, read once. */
const lookups = new Map();
function sourceOf(frame, withLine = false) {
  const m = /\/assets\/[^/?#]+\.js$/.exec(frame.url);
  if (!m) return frame.url ? frame.url : `(${frame.functionName || 'native'})`;
  if (!lookups.has(frame.url)) {
    const map = JSON.parse(readFileSync(join(outDir, `${m[0]}.map`), 'utf8'));
    lookups.set(frame.url, sourceLookup(map));
  }
  const hit = lookups.get(frame.url)(frame.lineNumber, frame.columnNumber);
  if (!hit) return m[0].slice(8);
  const pkg = /node_modules\/((?:@[^/]+\/)?[^/]+)/.exec(hit.source);
  const file = pkg ? pkg[1] : relative(root, resolve(outDir, 'assets', hit.source));
  return withLine && !pkg ? `${file}:${hit.line}` : file;
}

// The flush is the store's function that a frame's callback calls (the minified build has no
// names): a frame of store.ts whose caller is no app code (a set() from a handler has one).
const isFlush = (frame, caller) =>
  sourceOf(frame) === 'src/ui/kit/store.ts' && !(caller && /\/assets\//.test(caller.url));

const { base, stop } = await startPreview(root, outDir, PORT);
const browser = await launch(executablePath);
try {
  const { page, context, errors } = await openPage(browser, `${base}?scene=lab&bench=1`);
  const box = await page.locator('[data-handle="P2"]').boundingBox();
  if (!box) throw new Error('no [data-handle="P2"] in the lab');
  const at = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  await page.mouse.move(at.x, at.y);
  const cdp = await context.newCDPSession(page);
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 50 });
  const flushesBefore = await page.evaluate(() => window.__benchRec.flushes.length);
  await cdp.send('Profiler.start');
  await page.mouse.down();
  await dragLoop(page, at, DRAG);
  await page.mouse.up();
  const { profile } = await cdp.send('Profiler.stop');
  const flushes = (await page.evaluate(() => window.__benchRec.flushes.length)) - flushesBefore;
  const p = flushProfile(profile, sourceOf, isFlush);
  const perFlush = (x) => `${((x / flushes) * 1000).toFixed(0).padStart(5)} µs`;
  console.log(
    `\nThe lab, a ${DRAG.moves / DRAG.rate} s drag of P2: ${flushes} flushes, ${p.flushMs.toFixed(0)} ms under the store's flush ` +
      `(${perFlush(p.flushMs).trim()} a flush) of ${p.totalMs.toFixed(0)} ms profiled; sampled every 50 µs; ` +
      `load average ${loadBefore.toFixed(1)} → ${loadavg()[0].toFixed(1)}`,
  );
  console.log('\nper part (the listener the flush called, with all it called), a flush:');
  for (const [part, ms] of p.parts) console.log(`  ${perFlush(ms)}  ${part}`);
  console.log('\nper function (self time), a flush, the top 25:');
  for (const [name, ms] of p.self.slice(0, 25)) console.log(`  ${perFlush(ms)}  ${name}`);
  if (errors.length) console.log(`\npage errors: ${errors.slice(0, 3).join('; ')}`);
} finally {
  await browser.close();
  stop();
  rmSync(work, { recursive: true, force: true });
}
