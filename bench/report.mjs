// The bench's table and the targets, met or not, from the figures of one run.

const kB = (bytes) => `${(bytes / 1000).toFixed(1)} kB`;
const ms = (x) => (Number.isFinite(x) ? `${x < 10 ? x.toFixed(2) : x.toFixed(1)} ms` : '—');
const times = (x) =>
  Number.isFinite(x) ? `${x < 1 ? x.toPrecision(2) : x < 10 ? x.toFixed(2) : x.toFixed(1)}×` : '—';
const count = (x) => (Number.isFinite(x) ? String(Math.round(x)) : '—');
const perSec = (x) => {
  if (!Number.isFinite(x)) return '—';
  if (x >= 1e9) return `${(x / 1e9).toFixed(2)} G/s`;
  if (x >= 1e6) return `${(x / 1e6).toFixed(1)} M/s`;
  return `${(x / 1e3).toFixed(0)} k/s`;
};

/** t(1000) within 1.5× of ten times t(100): linear, allowing for fixed costs and noise. */
const LINEAR_FACTOR = 15;

function growthFactor(series) {
  const a = series?.[100]?.median;
  const b = series?.[1000]?.median;
  return Number.isFinite(a) && Number.isFinite(b) && a > 0 ? b / a : NaN;
}

/** Growth is judged in the scenes when they could be measured, else at the math level. */
function growthSource(results, scene) {
  const s = results.growth.scene[scene];
  const ok = [10, 100, 1000].every((n) => Number.isFinite(s[n]?.median));
  return ok ? { series: s, where: 'scene' } : { series: results.growth.math[scene], where: 'math' };
}

export function targetsOf(r) {
  const spline = growthSource(r, 'spline');
  const continuity = growthSource(r, 'continuity');
  const t = (name, target, measured, met) => ({ name, target, measured, met: Boolean(met) });
  return [
    t('dragUpdateMs.p95', '≤ 2 ms', ms(r.dragUpdateMs.p95.median), r.dragUpdateMs.p95.median <= 2),
    t('naive / ours', '≥ 5×', times(r.naiveRatio.median), r.naiveRatio.median >= 5),
    t(
      '3D drag of a point, p95 (four views)',
      '≤ 2 ms',
      ms(r.spaceDragUpdateMs.handle.p95.median),
      r.spaceDragUpdateMs.handle.p95.median <= 2,
    ),
    t(
      '3D orbit, p95 (four views)',
      '≤ 2 ms',
      ms(r.spaceDragUpdateMs.orbit.p95.median),
      r.spaceDragUpdateMs.orbit.p95.median <= 2,
    ),
    t(
      'frames over one 60 Hz period (> 17.7 ms) after 1 s',
      '0',
      `${count(r.longFrames.framesOverPeriod.median)} (max ${count(r.longFrames.framesOverPeriod.max)})`,
      r.longFrames.framesOverPeriod.max === 0,
    ),
    t('evalPerSec ours / bezier-js', '≥ 5×', times(r.evalPerSec.ratio), r.evalPerSec.ratio >= 5),
    t(
      `growth spline linear (${spline.where})`,
      `t(1000)/t(100) ≤ ${LINEAR_FACTOR}`,
      times(growthFactor(spline.series)),
      growthFactor(spline.series) <= LINEAR_FACTOR,
    ),
    t(
      `growth continuity linear (${continuity.where})`,
      `t(1000)/t(100) ≤ ${LINEAR_FACTOR}`,
      times(growthFactor(continuity.series)),
      growthFactor(continuity.series) <= LINEAR_FACTOR,
    ),
    t(
      `spline 1000 points (${spline.where})`,
      '≤ 4 ms',
      ms(spline.series[1000]?.median),
      spline.series[1000]?.median <= 4,
    ),
    t('initial JS gzip', '≤ 120 kB', kB(r.bundle.js.gzip), r.bundle.js.gzip <= 120_000),
    t('CSS gzip', '≤ 15 kB', kB(r.bundle.css.gzip), r.bundle.css.gzip <= 15_000),
    t('fonts on first view', '≤ 80 kB', kB(r.bundle.fonts.raw), r.bundle.fonts.raw <= 80_000),
    t(
      'first complete render',
      '≤ 300 ms',
      ms(r.startup.firstRenderMs.median),
      r.startup.firstRenderMs.median <= 300,
    ),
  ];
}

function table(rows) {
  const widths = rows[0].map((_, c) => Math.max(...rows.map((row) => String(row[c]).length)));
  return rows
    .map((row, i) => {
      const line = row.map((cell, c) =>
        c === 0 ? String(cell).padEnd(widths[c]) : String(cell).padStart(widths[c]),
      );
      return i === 0
        ? `${line.join('  ')}\n${widths.map((w) => '─'.repeat(w)).join('  ')}`
        : line.join('  ');
    })
    .join('\n');
}

const row = (label, s, fmt, baseline = '') => [
  label,
  fmt(s?.median),
  fmt(s?.min),
  fmt(s?.max),
  baseline,
];

export function printTable(r) {
  const d = r.dragUpdateMs;
  const n = r.naiveUpdateMs;
  const m = r.machine;
  console.log(
    `\nCurves Lab bench · ${r.date} · Node ${m.node} · Chromium ${m.chromium} · ${m.cpus} CPUs · ` +
      `load average ${m.loadAverageBefore.toFixed(1)} → ${m.loadAverageAfter.toFixed(1)} · ${m.seconds.toFixed(0)} s`,
  );
  if (m.loadAverageBefore > m.cpus || m.loadAverageAfter > m.cpus) {
    console.log(
      `Warning: the machine was busy (load average above its ${m.cpus} CPUs): absolute times are inflated; the side-by-side ratios hold better.`,
    );
  }
  console.log(
    `Lab at 1280×800, ${d.movesPerRun} pointer moves of P2 sent at ${d.movesSentPerSec}/s ` +
      `(${d.movesPerSec.median.toFixed(0)}/s reached the page as separate events: the browser merges moves that wait for the same frame), ` +
      `${d.runs} runs each; curve, plot and five matrices in view: ${d.matricesVisible ? 'yes' : 'NO'}.`,
  );
  const rows = [['figure', 'median', 'min', 'max', 'baseline (median)']];
  rows.push(row('drag update (work), median', d.median, ms, `naive ${ms(n.median.median)}`));
  rows.push(row('drag update (work), p95', d.p95, ms, `naive ${ms(n.p95.median)}`));
  rows.push(row('drag update (work), max', d.max, ms, `naive ${ms(n.max.median)}`));
  rows.push(
    row(
      '  latency incl. wait for the frame, median',
      d.latencyMedian,
      ms,
      `naive ${ms(n.latencyMedian.median)}`,
    ),
  );
  rows.push(
    row(
      '  latency incl. wait for the frame, p95',
      d.latencyP95,
      ms,
      `naive ${ms(n.latencyP95.median)}`,
    ),
  );
  rows.push(
    row(
      '  latency from the event timeStamp, median',
      d.fromTimeStampMedian,
      ms,
      `naive ${ms(n.fromTimeStampMedian.median)}`,
    ),
  );
  rows.push(
    row(
      '  KaTeX typesets per frame',
      d.typesetsPerFrame,
      (x) => x?.toFixed(2) ?? '—',
      `naive ${n.typesetsPerFrame.median.toFixed(2)}`,
    ),
  );
  rows.push(
    row(
      '  matrix cells written in place per frame',
      d.cellWritesPerFrame,
      (x) => x?.toFixed(1) ?? '—',
    ),
  );
  rows.push(row('naive / ours (median)', r.naiveRatio, times));
  const f = r.longFrames;
  rows.push(
    row(
      `frames over one 60 Hz period, > 17.7 ms (of ${count(f.frames.median)})`,
      f.framesOverPeriod,
      count,
      `naive ${count(f.naiveFramesOverPeriod.median)}`,
    ),
  );
  rows.push(
    row(
      '  raw rAF intervals > 16.7 ms (timestamp jitter)',
      f.framesOver16_7ms,
      count,
      `naive ${count(f.naiveFramesOver16_7ms.median)}`,
    ),
  );
  rows.push(row('  frames > 25 ms (dropped)', f.framesDropped, count));
  rows.push(row('  longest frame', f.longestFrameMs, ms));
  rows.push(
    row('long tasks > 50 ms', f.longTasks, count, `naive ${count(f.naiveLongTasks.median)}`),
  );
  const sp = r.spaceDragUpdateMs;
  for (const [gesture, label] of [
    ['handle', '3D drag of a point (work)'],
    ['orbit', '3D orbit (work)'],
  ]) {
    const g = sp[gesture];
    const note = `four views in view: ${g.viewsVisible ? 'yes' : 'NO'}`;
    rows.push(row(`${label}, median`, g.median, ms, note));
    rows.push(row(`${label}, p95`, g.p95, ms));
    rows.push(row(`${label}, max`, g.max, ms));
    rows.push(
      row(
        `  frames over one 60 Hz period (of ${count(g.frames.median)})`,
        g.framesOverPeriod,
        count,
      ),
    );
  }
  const e = r.evalPerSec;
  rows.push(
    row(
      'eval/s ours evaluateInto(out, 0, C, t)',
      e.ours,
      perSec,
      `bezier-js ${perSec(e.bezierJs.median)}`,
    ),
  );
  if (e.oursEvaluate) rows.push(row('eval/s ours evaluate(C, t)', e.oursEvaluate, perSec));
  rows.push(
    row(
      'eval/s ours sampleCurve',
      e.oursSampleCurve,
      perSec,
      `bezier-js ${perSec(e.bezierJs.median)}`,
    ),
  );
  rows.push(row('eval/s bezier-js get(t)', e.bezierJs, perSec));
  rows.push([
    '  ratio ours / bezier-js',
    times(e.ratio),
    '',
    '',
    `round by round ${times(e.ratioPerRound?.median)}; sampleCurve ${times(e.ratioSampleCurve)}`,
  ]);
  for (const scene of ['spline', 'continuity']) {
    for (const size of [10, 100, 1000]) {
      const s = r.growth.scene[scene][size];
      const mathLevel = r.growth.math[scene][size];
      const label = `${scene} ${size} ${scene === 'spline' ? 'ducks' : 'segments'}`;
      if (s?.unavailable)
        rows.push([`${label} (scene n/a)`, '—', '—', '—', `math-level ${ms(mathLevel.median)}`]);
      else rows.push(row(`${label}, update`, s, ms, `math-level ${ms(mathLevel.median)}`));
    }
  }
  const st = r.startup;
  rows.push(
    row('first complete render', st.firstRenderMs, ms, `blank page ${ms(st.blankPageMs.median)}`),
  );
  rows.push(row('  first contentful paint', st.firstContentfulPaintMs, ms));
  if (st.practice) {
    rows.push(
      row('first complete render, practice', st.practice.firstRenderMs, ms, st.practice.query),
    );
    rows.push(row('  first contentful paint', st.practice.firstContentfulPaintMs, ms));
  }
  console.log(`\n${table(rows)}`);

  const b = r.bundle;
  const size = (s) =>
    `${kB(s.raw)} raw, ${kB(s.gzip)} gzip (${s.files} file${s.files === 1 ? '' : 's'})`;
  console.log('\nBytes on the first view of the lab');
  console.log(`  JS     ${size(b.js)}   [KaTeX alone: ${kB(b.katex.js.gzip)} gzip]`);
  console.log(`  CSS    ${size(b.css)}   [KaTeX alone: ${kB(b.katex.css.gzip)} gzip]`);
  console.log(
    `  fonts  ${size(b.fonts)}: ${b.fonts.names.map((x) => x.replace(/-[\w-]{8}\.woff2$/, '')).join(', ')}`,
  );
  console.log(
    `         (the build has ${b.allFontsInBuild.files} woff2, ${kB(b.allFontsInBuild.raw)})`,
  );
  console.log(`  HTML   ${size(b.html)}`);
  console.log(
    `  dist/curves-lab.html: ${typeof b.curvesLabHtml === 'string' ? b.curvesLabHtml : size(b.curvesLabHtml)}`,
  );
  for (const scene of ['spline', 'continuity']) {
    for (const size of [10, 100, 1000]) {
      const s = r.growth.scene[scene][size];
      if (s?.unavailable)
        console.log(`  note: ${scene} ${size} not measured in the scene: ${s.unavailable}`);
    }
  }

  console.log(
    `\n${table([['target', 'goal', 'measured', 'met'], ...r.targets.map((t) => [t.name, t.target, t.measured, t.met ? 'met' : 'NOT met'])])}`,
  );
}
