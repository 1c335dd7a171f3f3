// `npm run bench`: the performance figures of issue 6, each a median of several runs with its
// min and max, measured in one run side by side with its baseline. Prints a table and writes
// bench-results.json. Benchmarks are not tests: nothing here fails on a timing.
//   BENCH_RUNS=n      runs of each browser figure (default 3)
//   BENCH_PORT=n      port of the bench's own vite preview (default 4350)
import { spawnSync } from 'node:child_process';
import { rmSync, writeFileSync } from 'node:fs';
import { cpus, loadavg, tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { dragRun, launch, sceneRun, spaceDragRun, startupRun, summary } from '../bench/browser.mjs';
import { bundleFigures } from '../bench/bundle.mjs';
import { printTable, targetsOf } from '../bench/report.mjs';
import { buildApp, buildNodeBench, startPreview } from '../bench/server.mjs';
import { rounded, spread } from '../bench/stats.mjs';
import { findBrowser, NO_BROWSER_MESSAGE } from './find-browser.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const work = join(tmpdir(), `curves-lab-bench-${process.pid}`);
const outDir = join(work, 'dist');
const RUNS = Math.max(1, Number(process.env.BENCH_RUNS ?? 3));
const PORT = Number(process.env.BENCH_PORT ?? 4350);
const DRAG = { moves: 600, rate: 60 };
const GROWTH_SIZES = [10, 100, 1000];
/** The practice scene's first render is measured on this exercise (issue 17). */
const PRACTICE_QUERY = 'scene=practice&kind=hermite-point&seed=7';
const started = Date.now();
const log = (msg) =>
  process.stderr.write(`[bench ${((Date.now() - started) / 1000).toFixed(0)}s] ${msg}\n`);

const executablePath = await findBrowser();
if (!executablePath) throw new Error(NO_BROWSER_MESSAGE);
const loadBefore = loadavg()[0];

log(`building the app into ${outDir}`);
await buildApp(root, outDir);
// The startup baseline: a page with nothing on it, from the same server.
writeFileSync(
  join(outDir, 'bench-blank.html'),
  '<!doctype html><html lang="en"><title>blank</title><script>performance.mark("bench:blank")</script></html>\n',
);

log('Node: evaluation throughput against bezier-js, math-level growth');
const nodeEntry = await buildNodeBench(root, 'bench/node-math.mjs', join(work, 'node'));
const nodeRun = spawnSync(process.execPath, [nodeEntry], { encoding: 'utf8', cwd: root });
if (nodeRun.status !== 0) throw new Error(`the Node bench failed:\n${nodeRun.stderr}`);
const nodeMath = JSON.parse(nodeRun.stdout);

const { base, stop } = await startPreview(root, outDir, PORT);
const browser = await launch(executablePath);
const results = { date: new Date().toISOString(), command: 'npm run bench' };
try {
  // 1–3: drag update, naive baseline and frames, ours and naive in turn.
  const ours = [];
  const naive = [];
  for (let run = 0; run < RUNS; run++) {
    log(`drag ${run + 1}/${RUNS}: ${DRAG.moves} moves at ${DRAG.rate}/s, ours then naive`);
    ours.push(await dragRun(browser, base, { ...DRAG, naive: false }));
    naive.push(await dragRun(browser, base, { ...DRAG, naive: true }));
  }
  const dragFigures = (runs) => {
    const perRun = runs.map((r) => summary(r.samples.work));
    return {
      median: spread(perRun.map((s) => s.median)),
      p95: spread(perRun.map((s) => s.p95)),
      max: spread(perRun.map((s) => s.max)),
      // Latency: from the event's dispatch, and from its timeStamp, to the end of the frame's
      // scripts, the wait for the frame included.
      latencyMedian: spread(runs.map((r) => summary(r.samples.latency).median)),
      latencyP95: spread(runs.map((r) => summary(r.samples.latency).p95)),
      fromTimeStampMedian: spread(runs.map((r) => summary(r.samples.fromStamp).median)),
      framesWithWork: spread(perRun.map((s) => s.count)),
      typesetsPerFrame: spread(runs.map((r) => r.rendersPerFrame)),
      cellWritesPerFrame: spread(runs.map((r) => r.cellUpdatesPerFrame)),
      movesPerSec: spread(runs.map((r) => r.movesPerSec)),
      matricesVisible: runs.every((r) => r.visible.allVisible),
      pageErrors: runs.flatMap((r) => r.errors).slice(0, 5),
    };
  };
  results.dragUpdateMs = {
    ...dragFigures(ours),
    runs: RUNS,
    movesPerRun: DRAG.moves,
    movesSentPerSec: DRAG.rate,
  };
  results.naiveUpdateMs = { ...dragFigures(naive), runs: RUNS, movesPerRun: DRAG.moves };
  const pairRatios = ours.map(
    (r, i) => summary(naive[i].samples.work).median / summary(r.samples.work).median,
  );
  results.naiveRatio = {
    ...spread(pairRatios),
    median: results.naiveUpdateMs.median.median / results.dragUpdateMs.median.median,
  };
  results.longFrames = {
    windowSec: DRAG.moves / DRAG.rate,
    framesOver16_7ms: spread(ours.map((r) => r.framesOver)),
    framesOverPeriod: spread(ours.map((r) => r.framesOverPeriod)),
    naiveFramesOverPeriod: spread(naive.map((r) => r.framesOverPeriod)),
    framesDropped: spread(ours.map((r) => r.framesDropped)),
    longestFrameMs: spread(ours.map((r) => r.longestFrame)),
    longTasks: spread(ours.map((r) => r.longTasks)),
    frames: spread(ours.map((r) => r.frameCount)),
    naiveFramesOver16_7ms: spread(naive.map((r) => r.framesOver)),
    naiveLongTasks: spread(naive.map((r) => r.longTasks)),
    longTaskTiming: ours.every((r) => r.longTaskSupported),
  };

  // 3b: the 3D view beside it: a point dragged, and the view turned, with the top, front and
  // side views shown (the movement-paths scene), the two in turn.
  const space = { handle: [], orbit: [] };
  for (let run = 0; run < RUNS; run++) {
    for (const gesture of ['handle', 'orbit']) {
      log(`3D drag ${run + 1}/${RUNS}: ${gesture}, ${DRAG.moves} moves at ${DRAG.rate}/s`);
      space[gesture].push(await spaceDragRun(browser, base, { ...DRAG, gesture }));
    }
  }
  const spaceFigures = (runs) => {
    const perRun = runs.map((r) => summary(r.samples.work));
    return {
      median: spread(perRun.map((s) => s.median)),
      p95: spread(perRun.map((s) => s.p95)),
      max: spread(perRun.map((s) => s.max)),
      framesWithWork: spread(perRun.map((s) => s.count)),
      framesOverPeriod: spread(runs.map((r) => r.framesOverPeriod)),
      frames: spread(runs.map((r) => r.frameCount)),
      longestFrameMs: spread(runs.map((r) => r.longestFrame)),
      movesPerSec: spread(runs.map((r) => r.movesPerSec)),
      viewsVisible: runs.every((r) => r.visible.allVisible),
      pageErrors: runs.flatMap((r) => r.errors).slice(0, 5),
    };
  };
  results.spaceDragUpdateMs = {
    handle: spaceFigures(space.handle),
    orbit: spaceFigures(space.orbit),
    runs: RUNS,
    movesPerRun: DRAG.moves,
    movesSentPerSec: DRAG.rate,
    scene: 'paths, views=1 (the 3D view and the top, front and side views)',
  };

  // 4: evaluation throughput (Node).
  const per = nodeMath.eval.perSec;
  const evalOurs = spread(per.oursEvaluateInto);
  const evalReadable = spread(per.oursEvaluate);
  const evalSample = spread(per.oursSampleCurve);
  const evalPeer = spread(per.bezierJs);
  results.evalPerSec = {
    ours: evalOurs,
    oursEvaluate: evalReadable,
    oursSampleCurve: evalSample,
    bezierJs: evalPeer,
    ratio: evalOurs.median / evalPeer.median,
    // Round by round (each round runs every contender once): steadier on a busy machine.
    ratioPerRound: spread(per.oursEvaluateInto.map((x, i) => x / per.bezierJs[i])),
    ratioEvaluate: evalReadable.median / evalPeer.median,
    ratioSampleCurve: evalSample.median / evalPeer.median,
    evaluations: nodeMath.eval.evals,
    node: nodeMath.node,
  };

  // 5: growth, in the scenes when they take n points from the URL; the math level always.
  const sceneGrowth = { spline: {}, continuity: {} };
  const queries = {
    spline: (n) =>
      `scene=spline&p=${Array.from({ length: n }, (_, i) => `${i},${(2 * Math.sin(i * 0.7)).toFixed(3)}`).join(';')}`,
    // A wavy chain that is C1 already: segment k is (3k,0) (3k+1,±1) (3k+2,±1) (3k+3,0).
    continuity: (n) =>
      `scene=continuity&level=C1&basis=bezier&g=${Array.from({ length: n }, (_, k) => {
        const s = k % 2 === 0 ? 1 : -1;
        return `${3 * k},0;${3 * k + 1},${s};${3 * k + 2},${s};${3 * k + 3},0`;
      }).join('|')}`,
  };
  for (const scene of ['spline', 'continuity']) {
    for (const n of GROWTH_SIZES) {
      log(`growth: ${scene} with ${n}`);
      const runs = [];
      let why;
      for (let run = 0; run < RUNS && !why; run++) {
        try {
          const t0 = Date.now();
          const r = await sceneRun(browser, base, {
            query: queries[scene](n),
            moves: 20,
          });
          if (r.ok) runs.push(r);
          else why = r.why;
          // A very slow machine gets fewer runs rather than a bench of many minutes.
          if (Date.now() - t0 > 20_000 && runs.length) break;
        } catch (e) {
          why = String(e.message ?? e).split('\n')[0];
        }
        if (why && why.length > 160) why = `${why.slice(0, 160)}…`;
      }
      sceneGrowth[scene][n] = why
        ? { unavailable: why }
        : {
            ...spread(runs.map((r) => r.median)),
            p95: spread(runs.map((r) => summary(r.samples.work).p95)),
            handlesShown: runs[0].handlesShown,
            handle: runs[0].handle,
          };
    }
  }
  const mathGrowth = { spline: {}, continuity: {} };
  for (const scene of ['spline', 'continuity']) {
    for (const n of GROWTH_SIZES)
      mathGrowth[scene][n] = spread(nodeMath.growth.msPerUpdate[scene][n]);
  }
  results.growth = {
    scene: sceneGrowth,
    math: mathGrowth,
    samplesPerPiece: nodeMath.growth.samplesPerPiece,
    how: {
      scene:
        "built app, scene opened from its URL with n ducks (spline, p=) or n C1 segments (continuity, g=…|…); zoomed in until the figure shows handles, 20 pointer moves of the handle in the middle, each rendered before the next; the work of each move (its handlers and the frame's scripts)",
      math: 'Node: spline = naturalSpline of n points + 32 samples per piece; continuity = C2 enforced at every joint of n Bezier segments + C and 32 samples per segment',
    },
  };

  // 6: startup and bundle, the lab and an exercise of the practice scene against a blank page
  // of the same server, in turn.
  const app = [];
  const blank = [];
  const practice = [];
  log(`startup: ${RUNS + 2} first visits of the lab, of an exercise and of a blank page`);
  await startupRun(browser, base, '?scene=lab'); // the browser's own first start, not counted
  for (let run = 0; run < RUNS + 2; run++) {
    blank.push(await startupRun(browser, base, 'bench-blank.html'));
    app.push(await startupRun(browser, base, '?scene=lab'));
    practice.push(await startupRun(browser, base, `?${PRACTICE_QUERY}`));
  }
  results.startup = {
    firstRenderMs: spread(app.map((r) => r.ms)),
    firstContentfulPaintMs: spread(app.map((r) => r.fcp)),
    blankPageMs: spread(blank.map((r) => r.ms)),
    practice: {
      query: PRACTICE_QUERY,
      firstRenderMs: spread(practice.map((r) => r.ms)),
      firstContentfulPaintMs: spread(practice.map((r) => r.fcp)),
    },
  };
  results.bundle = bundleFigures(
    root,
    outDir,
    base,
    app.flatMap((r) => r.requests),
  );
  results.machine = {
    node: process.version,
    chromium: browser.version(),
    chromiumPath: executablePath,
    cpus: cpus().length,
    loadAverageBefore: loadBefore,
    loadAverageAfter: loadavg()[0],
    seconds: (Date.now() - started) / 1000,
  };
} finally {
  await browser.close();
  stop();
  rmSync(work, { recursive: true, force: true });
}

results.targets = targetsOf(results);
const file = join(root, 'bench-results.json');
writeFileSync(file, `${JSON.stringify(rounded(results), null, 2)}\n`);
printTable(results);
console.log(`\nWrote ${file}`);
