// `npm run bench:lighthouse`: Lighthouse 12 with Debian's Chromium on the built lab (vite preview),
// desktop and mobile. Prints Performance (both), Accessibility, Best Practices and SEO, and for
// every score under 100 the audits that cost it. Scores are medians of LIGHTHOUSE_RUNS runs.
//   LIGHTHOUSE_RUNS=n   runs of each form factor (default 3)
//   LIGHTHOUSE_PORT=n   port of its own vite preview (default 4351, beside the bench's 4350)
//   LIGHTHOUSE_FORMS=mobile   only these form factors (comma-separated; default desktop,mobile)
//   LIGHTHOUSE_SAVE=dir  writes each run's full report there (lighthouse-mobile-1.json, …): its
//                        long tasks, LCP element and main-thread breakdown say where time goes
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { chromiumArgs } from '../bench/browser.mjs';
import { buildApp, startPreview } from '../bench/server.mjs';
import { median } from '../bench/stats.mjs';
import { findBrowser, NO_BROWSER_MESSAGE } from './find-browser.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');

// Lighthouse is its own small package (bench/lighthouse, with its lockfile), installed on the
// first run: the main install, which CI and every clone make, does without its 136 packages.
const lighthouseDir = join(root, 'bench', 'lighthouse');
const lighthouseModules = join(lighthouseDir, 'node_modules');
if (!existsSync(join(lighthouseModules, 'lighthouse', 'package.json'))) {
  process.stderr.write('[lighthouse] installing Lighthouse into bench/lighthouse (first run)\n');
  const install = spawnSync('npm', ['ci', '--no-audit', '--no-fund'], {
    cwd: lighthouseDir,
    stdio: 'inherit',
  });
  if (install.status !== 0) process.exit(install.status ?? 1);
}
const fromLighthouseDir = (path) => import(pathToFileURL(join(lighthouseModules, path)).href);
const { default: lighthouse, desktopConfig } = await fromLighthouseDir('lighthouse/core/index.js');
const { launch } = await fromLighthouseDir('chrome-launcher/dist/index.js');
const work = join(tmpdir(), `curves-lab-lighthouse-${process.pid}`);
const outDir = join(work, 'dist');
const RUNS = Math.max(1, Number(process.env.LIGHTHOUSE_RUNS ?? 3));
const PORT = Number(process.env.LIGHTHOUSE_PORT ?? 4351);
const CATEGORIES = ['performance', 'accessibility', 'best-practices', 'seo'];

const chromePath = await findBrowser();
if (!chromePath) throw new Error(NO_BROWSER_MESSAGE);

process.stderr.write(`[lighthouse] building the app into ${outDir}\n`);
await buildApp(root, outDir);
const { base, stop } = await startPreview(root, outDir, PORT);
const url = `${base}?scene=lab`;
const chrome = await launch({
  chromePath,
  chromeFlags: ['--headless=new', ...chromiumArgs(chromePath)],
  logLevel: 'silent',
});

/** The audit's title, its figure, and the first few elements it names (where to look). */
function titled(a) {
  const where = (a.details?.items ?? [])
    .map((item) => item.node?.selector ?? (typeof item.selector === 'string' ? item.selector : ''))
    .filter(Boolean)
    .slice(0, 3);
  const value = a.displayValue ? ` (${a.displayValue})` : '';
  return `${a.title}${value}${where.length ? `: ${where.join(' · ')}` : ''}`;
}

/**
 * Audits of a category that lost points (weighted, scored, under 1); for Performance also the
 * unweighted diagnostics that fail (score under 0.5), which say where the time goes.
 */
function failing(lhr, id) {
  const refs = lhr.categories[id].auditRefs;
  const audit = (ref) => lhr.audits[ref.id];
  const lost = refs
    .filter((ref) => ref.weight > 0)
    .map(audit)
    .filter((a) => a && a.score !== null && a.score < 1)
    .map(titled);
  if (id !== 'performance') return lost;
  const hints = refs
    .filter((ref) => ref.weight === 0)
    .map(audit)
    .filter((a) => a && typeof a.score === 'number' && a.score < 0.5)
    .map((a) => `hint: ${titled(a)}`);
  return [...lost, ...hints];
}

const FORMS = (process.env.LIGHTHOUSE_FORMS ?? 'desktop,mobile').split(',');
const SAVE = process.env.LIGHTHOUSE_SAVE;
const forms = Object.fromEntries(
  Object.entries({ desktop: desktopConfig, mobile: undefined }).filter(([f]) => FORMS.includes(f)),
);
const results = {};
try {
  for (const [form, config] of Object.entries(forms)) {
    const runs = [];
    for (let i = 0; i < RUNS; i++) {
      process.stderr.write(`[lighthouse] ${form} ${i + 1}/${RUNS}\n`);
      const flags = { port: chrome.port, output: 'json', logLevel: 'error' };
      const result = await lighthouse(url, { ...flags, onlyCategories: CATEGORIES }, config);
      if (!result) throw new Error('Lighthouse returned no result');
      const errors = result.lhr.runtimeError;
      if (errors) throw new Error(`Lighthouse: ${errors.code} ${errors.message}`);
      runs.push(result.lhr);
      if (SAVE) {
        mkdirSync(SAVE, { recursive: true });
        writeFileSync(join(SAVE, `lighthouse-${form}-${i + 1}.json`), JSON.stringify(result.lhr));
      }
    }
    const scores = Object.fromEntries(
      CATEGORIES.map((id) => [
        id,
        median(runs.map((lhr) => Math.round(lhr.categories[id].score * 100))),
      ]),
    );
    // The failing audits of the run nearest the median performance score.
    const typical = runs
      .slice()
      .sort(
        (a, b) =>
          Math.abs(a.categories.performance.score * 100 - scores.performance) -
          Math.abs(b.categories.performance.score * 100 - scores.performance),
      )[0];
    results[form] = {
      scores,
      performanceRuns: runs.map((lhr) => Math.round(lhr.categories.performance.score * 100)),
      failing: Object.fromEntries(CATEGORIES.map((id) => [id, failing(typical, id)])),
      lighthouse: typical.lighthouseVersion,
      userAgent: typical.environment?.hostUserAgent,
    };
  }
} finally {
  await chrome.kill();
  stop();
  rmSync(work, { recursive: true, force: true });
}

const TARGETS = {
  desktop: { performance: 100, accessibility: 100, 'best-practices': 100, seo: 100 },
  mobile: { performance: 95, accessibility: 100, 'best-practices': 100, seo: 100 },
};
const NAMES = {
  performance: 'Performance',
  accessibility: 'Accessibility',
  'best-practices': 'Best Practices',
  seo: 'SEO',
};
console.log(
  `\nLighthouse ${Object.values(results)[0].lighthouse} · ${url} · median of ${RUNS} run${RUNS === 1 ? '' : 's'} · Chromium ${chromePath}`,
);
for (const form of Object.keys(forms)) {
  const r = results[form];
  console.log(`\n${form}${form === 'desktop' ? '' : ' (simulated slow 4G, 4× CPU slowdown)'}`);
  for (const id of CATEGORIES) {
    const target = TARGETS[form][id];
    const score = r.scores[id];
    const runs = id === 'performance' ? `  runs ${r.performanceRuns.join(', ')}` : '';
    console.log(
      `  ${NAMES[id].padEnd(15)} ${String(score).padStart(3)}   target ${target}: ${score >= target ? 'met' : 'NOT met'}${runs}`,
    );
    if (score < 100) for (const title of r.failing[id]) console.log(`      - ${title}`);
  }
}
