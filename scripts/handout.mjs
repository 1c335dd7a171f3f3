// Paper from the print view, as PDF, with headless Chromium (Playwright's page.pdf()).
//
//   npm run handout                        dist/handout.pdf: the lecture handout (A4)
//   npm run handout -- --letter            the same on US Letter
//   npm run handout -- --states FILE       an instructor's handout: the scene URLs in FILE, one a
//                                          line, in that order (blank lines and # comments skipped)
//   npm run handout -- --sheet SET --seed N   a practice sheet and its answer key:
//                                          dist/practice-SET-N.pdf and dist/practice-SET-N-key.pdf
//   --url https://your.site/curves-lab/    where the QR codes send students (default: where this
//                                          script serves the build, which only this machine reaches)
//   --title "…"                            the handout's title; --out FILE the PDF's path
//
// It builds the app first when dist/ has no build, serves dist/ with `vite preview`, opens
// `?view=handout` (or the sheet's URL) and prints it.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromiumArgs } from './chromium-args.mjs';
import { findBrowser, NO_BROWSER_MESSAGE } from './find-browser.mjs';
import { startPreview } from './preview.mjs';

const bin = (path) => fileURLToPath(new URL(`../node_modules/${path}`, import.meta.url));
const VITE = bin('vite/bin/vite.js');

/** The viewport the scenes are laid out in before they go on paper: the desktop's. */
export const PAPER_VIEWPORT = { width: 1280, height: 900 };

/** The query of the handout page for `options` (states: the queries or URLs of the scenes). */
export function handoutQuery({ states = [], letter = false, url, title } = {}) {
  const query = new URLSearchParams({ view: 'handout', paper: letter ? 'letter' : 'a4' });
  for (const state of states) query.append('state', state.replace(/^[^?]*\?/, ''));
  if (url) query.set('link', url);
  if (title) query.set('title', title);
  return query.toString();
}

/** The query of a practice sheet's page (`key`: its answer key). */
export function sheetQuery({ set, seed, key = false, letter = false, url }) {
  const query = new URLSearchParams({ scene: 'practice', set, seed: String(seed), view: 'print' });
  query.set('paper', letter ? 'letter' : 'a4');
  if (key) query.set('key', '1');
  if (url) query.set('link', url);
  return query.toString();
}

/** The scene URLs of a states file: one a line; blank lines and lines starting with # skipped. */
export function readStates(text) {
  return text
    .split(/\r?\n/)
    .map((line) => line.trim())
    .filter((line) => line && !line.startsWith('#'));
}

/**
 * Opens `base?query` in `page`, waits for the paper, prints it to `path` (A4 or Letter).
 * Returns the number of pages the paper laid out, and what it said it left out.
 */
export async function printPaper(page, base, query, { path, letter = false }) {
  await page.goto(`${base}?${query}`);
  await page.waitForSelector('html[data-ready="true"]', { timeout: 120_000 });
  const { pages, notices } = await page.evaluate(() => ({
    pages: document.querySelectorAll('.paper-page').length,
    notices: [...document.querySelectorAll('.paper-notices .notice')].map((n) => n.textContent),
  }));
  const pdf = await page.pdf({
    format: letter ? 'Letter' : 'A4',
    printBackground: true,
    margin: { top: '0', right: '0', bottom: '0', left: '0' },
  });
  if (path) {
    mkdirSync(dirname(path), { recursive: true });
    writeFileSync(path, pdf);
  }
  return { pages, notices, pdf };
}

function parseArgs(argv) {
  const out = { letter: false };
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    const value = () => {
      const v = argv[++i];
      if (v === undefined) throw new Error(`${arg} needs a value`);
      return v;
    };
    if (arg === '--letter') out.letter = true;
    else if (arg === '--states') out.states = value();
    else if (arg === '--sheet') out.sheet = value();
    else if (arg === '--seed') out.seed = value();
    else if (arg === '--url') out.url = value();
    else if (arg === '--title') out.title = value();
    else if (arg === '--out') out.out = value();
    else throw new Error(`unknown option ${arg} (see the top of scripts/handout.mjs)`);
  }
  if (out.sheet !== undefined && !/^\d{1,10}$/.test(out.seed ?? ''))
    throw new Error('--sheet SET needs --seed N (a whole number)');
  return out;
}

async function main() {
  const options = parseArgs(process.argv.slice(2));
  const outDir = process.env.CURVES_LAB_DIST ?? 'dist';
  if (!existsSync(`${outDir}/index.html`)) {
    const build = spawnSync(process.execPath, [VITE, 'build', '--outDir', outDir], {
      stdio: 'inherit',
    });
    if (build.status !== 0) process.exit(build.status ?? 1);
  }
  const executablePath = await findBrowser({ headlessShell: true });
  if (!executablePath) throw new Error(NO_BROWSER_MESSAGE);
  const { chromium } = await import('@playwright/test');
  const port = Number(process.env.CURVES_LAB_HANDOUT_PORT ?? 4180);
  const { base, stop } = await startPreview(outDir, port);
  const browser = await chromium.launch({ executablePath, args: chromiumArgs(executablePath) });
  try {
    const page = await browser.newPage({ viewport: PAPER_VIEWPORT, deviceScaleFactor: 1 });
    page.on('pageerror', (e) => console.error('page error:', e.message));
    const jobs = [];
    if (options.sheet !== undefined) {
      const name = `${outDir}/practice-${options.sheet}-${options.seed}`;
      const sheet = {
        set: options.sheet,
        seed: options.seed,
        letter: options.letter,
        url: options.url,
      };
      jobs.push({ query: sheetQuery(sheet), path: options.out ?? `${name}.pdf` });
      jobs.push({ query: sheetQuery({ ...sheet, key: true }), path: `${name}-key.pdf` });
    } else {
      const states = options.states ? readStates(readFileSync(options.states, 'utf8')) : [];
      if (options.states && states.length === 0)
        throw new Error(`${options.states} lists no scene URL`);
      const query = handoutQuery({
        states,
        letter: options.letter,
        url: options.url,
        title: options.title,
      });
      jobs.push({ query, path: options.out ?? `${outDir}/handout.pdf` });
    }
    for (const job of jobs) {
      const { pages, notices } = await printPaper(page, base, job.query, {
        path: job.path,
        letter: options.letter,
      });
      for (const notice of notices) console.warn(`note: ${notice}`);
      const kB = Math.round(statSync(job.path).size / 1024);
      console.log(`${job.path}: ${pages} pages, ${kB} kB (${options.letter ? 'US Letter' : 'A4'})`);
    }
    if (!options.url)
      console.warn(
        `The QR codes open ${base} (this machine only): pass --url https://your.site/curves-lab/ for codes your students can open.`,
      );
  } finally {
    await browser.close();
    stop();
  }
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  main().catch((error) => {
    console.error(`handout: ${error.message}`);
    process.exit(1);
  });
}
