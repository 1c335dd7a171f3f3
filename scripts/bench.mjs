// `npm run bench`: the performance figures of issues 6 and 20, each a median of several runs
// with its min and max, measured in one run side by side with its baseline. Prints a table and
// writes bench-results.json. Benchmarks are not tests: nothing here fails on a timing, and
// `npm test` does not run it.
//   BENCH_RUNS=n      runs of each browser figure (default 5, the fewest the README's table takes)
//   BENCH_PORT=n      port of the bench's own vite preview (default 4350)
//   BENCH_ONLY=a,b    only these parts: drag, space, node, growth, interaction, startup (default all;
//                     a partial run is for comparing, never for the README's table)
import { spawnSync } from 'node:child_process';
import { readFileSync, rmSync, writeFileSync } from 'node:fs';
import { cpus, loadavg, tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  dragRun,
  interactionRun,
  launch,
  sceneIds,
  sceneRun,
  spaceDragRun,
  startupRun,
  summary,
} from '../bench/browser.mjs';
import { bundleFigures } from '../bench/bundle.mjs';
import { printTable, targetsOf } from '../bench/report.mjs';
import { buildApp, buildNodeBench, startPreview } from '../bench/server.mjs';
import { rounded, spread } from '../bench/stats.mjs';
import { findBrowser, NO_BROWSER_MESSAGE } from './find-browser.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const work = join(tmpdir(), `curves-lab-bench-${process.pid}`);
const outDir = join(work, 'dist');
/** The README's table takes figures of at least this many runs each (issue 20). */
const TABLE_RUNS = 5;
const RUNS = Math.max(1, Number(process.env.BENCH_RUNS ?? TABLE_RUNS));
const PARTS = ['drag', 'space', 'node', 'growth', 'interaction', 'startup'];
const ONLY = process.env.BENCH_ONLY?.split(',').map((p) => p.trim()) ?? PARTS;
const unknownPart = ONLY.find((p) => !PARTS.includes(p));
if (unknownPart)
  throw new Error(`BENCH_ONLY: no part "${unknownPart}" (parts: ${PARTS.join(', ')})`);
const want = (part) => ONLY.includes(part);
const PORT = Number(process.env.BENCH_PORT ?? 4350);
const DRAG = { moves: 600, rate: 60 };
const GROWTH_SIZES = [10, 100, 1000];
/** The practice scene's first render is measured on this exercise (issue 17). */
const started = Date.now();
const log = (msg) =>
  process.stderr.write(`[bench ${((Date.now() - started) / 1000).toFixed(0)}s] ${msg}\n`);

const executablePath = await findBrowser();
if (!executablePath) throw new Error(NO_BROWSER_MESSAGE);
// The 1-minute load average at the start and after each part: other work on the machine
// inflates every absolute time, so the table says how busy it was.
const load = [['before', loadavg()[0]]];
const noteLoad = (part) => load.push([part, loadavg()[0]]);

log(`building the app into ${outDir}`);
await buildApp(root, outDir);
// The startup baseline: a page with nothing on it, from the same server.
writeFileSync(
  join(outDir, 'bench-blank.html'),
  '<!doctype html><html lang="en"><title>blank</title><script>performance.mark("bench:blank")</script></html>\n',
);

// The waterfall baseline: the app's page without its scene preloads (scripts/vite-scene-preloads.mjs),
// so the scene's chunk, CSS and fonts are asked for only once the entry has run, as before issue 20.
const page = readFileSync(join(outDir, 'index.html'), 'utf8');
const withoutPreloads = page.replace(/<script[^>]*scenePreload-[\w-]+\.js"><\/script>\s*/, '');
const preloadBaseline = withoutPreloads !== page;
if (preloadBaseline) writeFileSync(join(outDir, 'bench-no-preload.html'), withoutPreloads);

let nodeMath;
if (want('node') || want('growth')) {
  log('Node: evaluation throughput against bezier-js, math-level growth');
  const nodeEntry = await buildNodeBench(root, 'bench/node-math.mjs', join(work, 'node'));
  const nodeRun = spawnSync(process.execPath, [nodeEntry], { encoding: 'utf8', cwd: root });
  if (nodeRun.status !== 0) throw new Error(`the Node bench failed:\n${nodeRun.stderr}`);
  nodeMath = JSON.parse(nodeRun.stdout);
  noteLoad('node');
}

const { base, stop } = await startPreview(root, outDir, PORT);
const browser = await launch(executablePath);
const results = { date: new Date().toISOString(), command: 'npm run bench' };
try {
  // 1–3: drag update, naive baseline and frames, ours and naive in turn.
  if (want('drag')) {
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
        timerStepMs: Math.max(...runs.map((r) => r.timer.stepMs)),
        crossOriginIsolated: runs.every((r) => r.timer.crossOriginIsolated),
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
    noteLoad('drag');
  }

  // 3b: the 3D view beside it: a point dragged, and the view turned, with the top, front and
  // side views shown (the movement-paths scene), the two in turn.
  if (want('space')) {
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
    noteLoad('space');
  }

  // 4: evaluation throughput (Node).
  if (want('node')) {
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
    noteLoad('node');
  }

  // 5: growth, in the scenes when they take n points from the URL; the math level always.
  if (want('growth')) {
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
            // A very slow machine may cut a size short, but never below the table's runs.
            if (Date.now() - t0 > 20_000 && runs.length >= TABLE_RUNS) break;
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
    noteLoad('growth');
  }

  // 6: startup of every scene and the bundle; in each round a blank page of the same server,
  // then every scene, the order rotating round by round.
  if (want('startup')) {
    const ids = await sceneIds(browser, base);
    const blank = [];
    const noPreload = [];
    const byScene = Object.fromEntries(ids.map((id) => [id, []]));
    log(`startup: ${RUNS} rounds of first visits: a blank page, then ${ids.join(', ')}`);
    await startupRun(browser, base, '?scene=lab'); // the browser's own first start, not counted
    for (let run = 0; run < RUNS; run++) {
      blank.push(await startupRun(browser, base, 'bench-blank.html'));
      if (preloadBaseline) {
        noPreload.push(await startupRun(browser, base, 'bench-no-preload.html?scene=lab'));
      }
      for (let k = 0; k < ids.length; k++) {
        const id = ids[(k + run) % ids.length];
        byScene[id].push(await startupRun(browser, base, `?scene=${id}`));
      }
    }
    const figures = (runs) => ({
      firstRenderMs: spread(runs.map((r) => r.ms)),
      firstContentfulPaintMs: spread(runs.map((r) => r.fcp)),
    });
    results.startup = {
      ...figures(byScene.lab),
      blankPageMs: spread(blank.map((r) => r.ms)),
      labWithoutPreloads: preloadBaseline ? figures(noPreload) : undefined,
      scenes: Object.fromEntries(ids.map((id) => [id, figures(byScene[id])])),
    };
    results.bundle = bundleFigures(
      root,
      outDir,
      base,
      byScene.lab.flatMap((r) => r.requests),
    );
    noteLoad('startup');
  }

  // 7: interaction to next paint in the lab: a drag, and a basis switch from the keyboard.
  if (want('interaction')) {
    log(`interaction: ${RUNS} runs of a drag and three basis switches in the lab`);
    const runs = [];
    for (let run = 0; run < RUNS; run++) runs.push(await interactionRun(browser, base));
    const ok = runs.filter((r) => r.ok);
    results.interaction = ok.length
      ? {
          dragMs: spread(ok.map((r) => r.drag.ms)),
          basisSwitchMs: spread(ok.map((r) => r.basis.ms)),
          // Event Timing reports nothing under 16 ms: those runs count as 16 ms.
          dragUnderFloor: ok.filter((r) => r.drag.underFloor).length,
          basisUnderFloor: ok.filter((r) => r.basis.underFloor).length,
          runs: ok.length,
          pageErrors: ok.flatMap((r) => r.errors).slice(0, 5),
        }
      : { unavailable: runs[0]?.why ?? 'no run' };
    noteLoad('interaction');
  }

  results.machine = {
    node: process.version,
    chromium: browser.version(),
    chromiumPath: executablePath,
    cpus: cpus().length,
    loadAverageBefore: load[0][1],
    loadAverageAfter: loadavg()[0],
    loadAverageMax: Math.max(...load.map(([, l]) => l), loadavg()[0]),
    loadAverageByPart: Object.fromEntries(load),
    runs: RUNS,
    parts: ONLY,
    allParts: PARTS,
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
