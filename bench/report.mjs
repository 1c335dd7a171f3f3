// The bench's table and the issue's targets, met or not, from the figures of one run.

const kB = (bytes) => `${(bytes / 1000).toFixed(1)} kB`;
const ms = (x) => (Number.isFinite(x) ? `${x < 10 ? x.toFixed(2) : x.toFixed(1)} ms` : '—');
const times = (x) =>
  Number.isFinite(x) ? `${x < 1 ? x.toPrecision(2) : x < 10 ? x.toFixed(2) : x.toFixed(1)}×` : '—';
/** An INP figure: Event Timing reports nothing under 16 ms, so such runs read "≤ 16 ms". */
const inp = (s, underFloor) =>
  `${s.median <= 16 && underFloor ? '≤ 16 ms' : ms(s.median)} (${ms(s.min)}–${ms(s.max)})`;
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

/** The scene whose median first render is slowest, and that median. */
function slowestScene(scenes, key) {
  let worst = { id: '—', ms: NaN };
  for (const [id, f] of Object.entries(scenes ?? {})) {
    const x = f[key].median;
    if (!(x <= worst.ms)) worst = { id, ms: x };
  }
  return worst;
}

/** The targets of issues 6 and 20 that this run measured (a partial run measures fewer). */
export function targetsOf(r) {
  const t = (name, target, measured, met) => ({ name, target, measured, met: Boolean(met) });
  const out = [];
  if (r.dragUpdateMs) {
    const d = r.dragUpdateMs;
    out.push(t('dragUpdateMs.median', '≤ 1 ms', ms(d.median.median), d.median.median <= 1));
    out.push(t('dragUpdateMs.p95', '≤ 2 ms', ms(d.p95.median), d.p95.median <= 2));
    out.push(t('naive / ours', '≥ 5×', times(r.naiveRatio.median), r.naiveRatio.median >= 5));
    out.push(
      t(
        'frames over one 60 Hz period (> 17.7 ms) after 1 s',
        '0',
        `${count(r.longFrames.framesOverPeriod.median)} (max ${count(r.longFrames.framesOverPeriod.max)})`,
        r.longFrames.framesOverPeriod.max === 0,
      ),
    );
  }
  if (r.spaceDragUpdateMs) {
    const sp = r.spaceDragUpdateMs;
    out.push(
      t(
        '3D drag of a point, p95 (four views)',
        '≤ 2 ms',
        ms(sp.handle.p95.median),
        sp.handle.p95.median <= 2,
      ),
    );
    out.push(
      t('3D orbit, p95 (four views)', '≤ 2 ms', ms(sp.orbit.p95.median), sp.orbit.p95.median <= 2),
    );
  }
  if (r.interaction && !r.interaction.unavailable) {
    const i = r.interaction;
    out.push(t('INP of a drag', '≤ 50 ms', inp(i.dragMs, i.dragUnderFloor), i.dragMs.median <= 50));
    out.push(
      t(
        'INP of a basis switch',
        '≤ 50 ms',
        inp(i.basisSwitchMs, i.basisUnderFloor),
        i.basisSwitchMs.median <= 50,
      ),
    );
  }
  if (r.evalPerSec) {
    out.push(
      t('evalPerSec ours / bezier-js', '≥ 5×', times(r.evalPerSec.ratio), r.evalPerSec.ratio >= 5),
    );
  }
  if (r.growth) {
    const spline = growthSource(r, 'spline');
    const continuity = growthSource(r, 'continuity');
    for (const [name, g] of [
      ['spline', spline],
      ['continuity', continuity],
    ]) {
      out.push(
        t(
          `growth ${name} linear (${g.where})`,
          `t(1000)/t(100) ≤ ${LINEAR_FACTOR}`,
          times(growthFactor(g.series)),
          growthFactor(g.series) <= LINEAR_FACTOR,
        ),
      );
    }
    out.push(
      t(
        `spline 1000 points (${spline.where})`,
        '≤ 4 ms',
        ms(spline.series[1000]?.median),
        spline.series[1000]?.median <= 4,
      ),
    );
  }
  if (r.bundle) {
    const b = r.bundle;
    out.push(t('initial JS of the lab, gzip', '≤ 110 kB', kB(b.js.gzip), b.js.gzip <= 110_000));
    out.push(t('CSS gzip', '≤ 15 kB', kB(b.css.gzip), b.css.gzip <= 15_000));
    out.push(t('fonts on first view', '≤ 80 kB', kB(b.fonts.raw), b.fonts.raw <= 80_000));
    const single = typeof b.curvesLabHtml === 'object' ? b.curvesLabHtml.gzip : NaN;
    out.push(t('curves-lab.html gzip', '< 450 kB', kB(single), single < 450_000));
  }
  if (r.startup) {
    const st = r.startup;
    out.push(
      t(
        'first complete render, lab',
        '≤ 250 ms',
        ms(st.firstRenderMs.median),
        st.firstRenderMs.median <= 250,
      ),
    );
    const render = slowestScene(st.scenes, 'firstRenderMs');
    out.push(
      t(
        'first complete render, every scene',
        '≤ 300 ms',
        `${ms(render.ms)} (${render.id})`,
        render.ms <= 300,
      ),
    );
    const fcp = slowestScene(st.scenes, 'firstContentfulPaintMs');
    out.push(
      t(
        'first contentful paint, every scene',
        '≤ 120 ms',
        `${ms(fcp.ms)} (${fcp.id})`,
        fcp.ms <= 120,
      ),
    );
  }
  return out;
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
  const m = r.machine;
  const loads = Object.entries(m.loadAverageByPart ?? {})
    .map(([part, l]) => `${part} ${l.toFixed(1)}`)
    .join(', ');
  console.log(
    `\nCurves Lab bench · ${r.date} · Node ${m.node} · Chromium ${m.chromium} · ${m.cpus} CPUs · ` +
      `load average ${m.loadAverageBefore.toFixed(1)} → ${m.loadAverageAfter.toFixed(1)} (max ${m.loadAverageMax.toFixed(1)}; ${loads}) · ` +
      `${m.runs} runs of each browser figure · ${m.seconds.toFixed(0)} s`,
  );
  if (m.loadAverageMax > m.cpus) {
    console.log(
      `Warning: the machine was busy (load average above its ${m.cpus} CPUs): absolute times are inflated; the side-by-side ratios hold better. Not a run for the README's table.`,
    );
  }
  if (m.runs < 5 || m.parts.length < (m.allParts?.length ?? 5)) {
    console.log(
      `Note: ${m.runs < 5 ? `${m.runs} runs (the README's table takes 5 or more)` : `only ${m.parts.join(', ')}`}: a run for comparing, not for the table.`,
    );
  }
  const rows = [['figure', 'median', 'min', 'max', 'baseline (median)']];
  if (r.dragUpdateMs) dragRows(r, rows);
  if (r.spaceDragUpdateMs) spaceRows(r.spaceDragUpdateMs, rows);
  if (r.interaction) interactionRows(r.interaction, rows);
  if (r.evalPerSec) evalRows(r, rows);
  if (r.growth) growthRows(r, rows);
  if (r.startup) startupRows(r.startup, rows);
  console.log(`\n${table(rows)}`);
  if (r.bundle) bundleLines(r);
  if (r.growth) growthNotes(r);
  console.log(
    `\n${table([['target', 'goal', 'measured', 'met'], ...r.targets.map((t) => [t.name, t.target, t.measured, t.met ? 'met' : 'NOT met'])])}`,
  );
}

function dragRows(r, rows) {
  const d = r.dragUpdateMs;
  const n = r.naiveUpdateMs;
  console.log(
    `Lab at 1280×800, ${d.movesPerRun} pointer moves of P2 sent at ${d.movesSentPerSec}/s ` +
      `(${d.movesPerSec.median.toFixed(0)}/s reached the page as separate events: the browser merges moves that wait for the same frame), ` +
      `${d.runs} runs each; curve, plot and five matrices in view: ${d.matricesVisible ? 'yes' : 'NO'}; ` +
      `the page's clock in steps of ${(d.timerStepMs * 1000).toFixed(0)} µs (cross-origin isolated: ${d.crossOriginIsolated ? 'yes' : 'NO'}).`,
  );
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
}

function interactionRows(i, rows) {
  if (i.unavailable) {
    rows.push(['interaction to next paint (n/a)', '—', '—', '—', i.unavailable]);
    return;
  }
  const floor = (n) => (n ? `${n} of ${i.runs} runs under 16 ms (counted as 16)` : '');
  rows.push(row('INP of a drag (pointerdown…pointerup)', i.dragMs, ms, floor(i.dragUnderFloor)));
  rows.push(row('INP of a basis switch (keyboard)', i.basisSwitchMs, ms, floor(i.basisUnderFloor)));
}

function evalRows(r, rows) {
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
}

function growthRows(r, rows) {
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
}

function startupRows(st, rows) {
  rows.push(
    row(
      'first complete render, lab',
      st.firstRenderMs,
      ms,
      `blank page ${ms(st.blankPageMs.median)}`,
    ),
  );
  rows.push(row('  first contentful paint, lab', st.firstContentfulPaintMs, ms));
  const np = st.labWithoutPreloads;
  if (np) {
    rows.push(
      row(
        '  lab without the scene preloads (waterfall)',
        np.firstRenderMs,
        ms,
        `FCP ${ms(np.firstContentfulPaintMs.median)}`,
      ),
    );
  }
  for (const [id, f] of Object.entries(st.scenes ?? {})) {
    if (id === 'lab') continue;
    rows.push(
      row(
        `first complete render, ${id}`,
        f.firstRenderMs,
        ms,
        `FCP ${ms(f.firstContentfulPaintMs.median)}`,
      ),
    );
  }
}

function bundleLines(r) {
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
}

function growthNotes(r) {
  for (const scene of ['spline', 'continuity']) {
    for (const size of [10, 100, 1000]) {
      const s = r.growth.scene[scene][size];
      if (s?.unavailable)
        console.log(`  note: ${scene} ${size} not measured in the scene: ${s.unavailable}`);
    }
  }
}

/** The 3D view's gestures in the movement-paths scene, beside the lab's 2D drag. */
function spaceRows(sp, rows) {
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
}
