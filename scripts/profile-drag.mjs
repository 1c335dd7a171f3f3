// `npm run bench:profile`: where a drag frame goes (issue 20, item 3). Builds the app
// (minified, as shipped, with source maps) into a temp folder, opens a scene with the bench's
// hooks, and records a CPU profile (Chromium's Profiler over CDP, sampled every 50 µs) of a 10 s
// drag. Prints the time of the drag's work per part, per source file (with all it called) and
// per function (self time), a frame. Not a test and not part of `npm test`; compare runs made one
// after the other. KaTeX's and the other packages' frames are named by their package.
//   (no argument)         the lab, handle P2; the work is the store's flush, its parts the listeners
//   --space               the paths scene with its three views (the bench's spaceDragUpdateMs),
//                         joint P4 dragged in the 3D view; --space=orbit turns the view instead.
//                         The work is every call into the app (input handlers, flush, the view's
//                         own frame); its parts are what each entry into the app called
//   PROFILE_PORT=n        port of its own vite preview (default 4352)
import { readFileSync, rmSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { dragLoop, hoverLabP2, hoverSpaceGrip, launch, openPage } from '../bench/browser.mjs';
import { flushProfile, sourceLookup } from '../bench/profile.mjs';
import { startPreview } from '../bench/server.mjs';
import { findBrowser, NO_BROWSER_MESSAGE } from './find-browser.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const work = join(tmpdir(), `curves-lab-profile-${process.pid}`);
const outDir = join(work, 'dist');
const PORT = Number(process.env.PROFILE_PORT ?? 4352);
const DRAG = { moves: 600, rate: 60 };
const spaceArg = process.argv.slice(2).find((a) => a.startsWith('--space'));
const SPACE = spaceArg && (spaceArg === '--space=orbit' ? 'orbit' : 'handle');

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
const isAsset = (frame) => Boolean(frame && /\/assets\//.test(frame.url));
const isFlush = (frame, caller) => sourceOf(frame) === 'src/ui/kit/store.ts' && !isAsset(caller);
// In the paths scene the work is also in the input handlers and the 3D view's own frame: every
// outermost call into the app's code.
const isEntry = (frame, caller) => isAsset(frame) && !isAsset(caller);

const { base, stop } = await startPreview(root, outDir, PORT);
const browser = await launch(executablePath);
try {
  const url = SPACE ? `${base}?scene=paths&views=1&bench=1` : `${base}?scene=lab&bench=1`;
  const { page, context, errors } = await openPage(browser, url);
  const at = SPACE ? await hoverSpaceGrip(page, SPACE) : await hoverLabP2(page);
  const cdp = await context.newCDPSession(page);
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 50 });
  const counts = () =>
    page.evaluate(() => ({
      flushes: window.__benchRec.flushes.length,
      frames: new Set(window.__benchRec.callbacks.map(([ts]) => ts)).size,
    }));
  const before = await counts();
  await cdp.send('Profiler.start');
  await page.mouse.down();
  await dragLoop(page, at, DRAG);
  await page.mouse.up();
  const { profile } = await cdp.send('Profiler.stop');
  const after = await counts();
  // A turn of the 3D view redraws in its own animation frame, not in a flush.
  const unit = SPACE === 'orbit' ? 'frame' : 'flush';
  const frames = SPACE === 'orbit' ? after.frames - before.frames : after.flushes - before.flushes;
  const p = flushProfile(profile, sourceOf, SPACE ? isEntry : isFlush);
  const perFrame = (x) => `${((x / frames) * 1000).toFixed(0).padStart(5)} µs`;
  const what = SPACE
    ? `The paths scene with its three views, a ${DRAG.moves / DRAG.rate} s drag ${SPACE === 'orbit' ? 'turning the 3D view' : 'of joint P4 in the 3D view'}: ${frames} ${unit === 'frame' ? 'frames' : 'flushes'}, ${p.flushMs.toFixed(0)} ms in the app's code`
    : `The lab, a ${DRAG.moves / DRAG.rate} s drag of P2: ${frames} flushes, ${p.flushMs.toFixed(0)} ms under the store's flush`;
  console.log(
    `\n${what} (${perFrame(p.flushMs).trim()} a ${unit}) of ${p.totalMs.toFixed(0)} ms profiled; sampled every 50 µs; ` +
      `load average ${loadBefore.toFixed(1)} → ${loadavg()[0].toFixed(1)}`,
  );
  const partsTitle = SPACE
    ? 'what each entry into the app called'
    : 'the listener the flush called';
  console.log(`\nper part (${partsTitle}, with all it called), a ${unit}:`);
  for (const [part, ms] of p.parts) console.log(`  ${perFrame(ms)}  ${part}`);
  console.log(`\nper source file (with all it called), a ${unit}, the top 25:`);
  for (const [file, ms] of p.files.slice(0, 25)) console.log(`  ${perFrame(ms)}  ${file}`);
  console.log(`\nper function (self time), a ${unit}, the top 25:`);
  for (const [name, ms] of p.self.slice(0, 25)) console.log(`  ${perFrame(ms)}  ${name}`);
  if (errors.length) console.log(`\npage errors: ${errors.slice(0, 3).join('; ')}`);
} finally {
  await browser.close();
  stop();
  rmSync(work, { recursive: true, force: true });
}
