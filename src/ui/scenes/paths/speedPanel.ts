/**
 * The speed panel: the speed of both darts over one loop (render/speedPlot.ts) and a readout of
 * each dart's speed now, measured from where it is (ride.ts). The readouts carry their numbers
 * in `data-speed` (units per second, unrounded) and `data-distance` for tests and authors.
 */
import type { RideMode, SpacePath } from '../../../math';
import { formatDecimal } from '../../../math';
import { GEOMETRY_DASHES } from '../../../render/palette';
import type { SpeedPlotData } from '../../../render/speedPlot';
import {
  drawSpeedPlot,
  drawSpeedPlotBackdrop,
  drawSpeedPlotLines,
  speedPlotBox,
} from '../../../render/speedPlot';
import { createSurface } from '../../../render/surface';
import { Disposer, h } from '../../kit/dom';
import { registerFigurePart } from '../../kit/exportSources';
import type { FigureTheme } from '../../kit/figureTheme';
import { createBackdropCache } from '../../parts/backdropCache';
import type { Glyph } from './ride';
import { RIDE_MODES, RIDE_NAMES, RIDE_SECONDS, speedProfile } from './ride';

export interface SpeedPanel {
  readonly element: HTMLElement;
  show(path: SpacePath, at: number, glyphs: readonly Glyph[]): void;
  destroy(): void;
}

/** The dash of the constant-dt line and beads' ride, as the palette's second row. */
export const DT_DASH = GEOMETRY_DASHES[1]!;

/** Each ride's colour: the palette's second and third rows (vermillion, bluish green). */
export const rideColor = (theme: FigureTheme, mode: RideMode): string =>
  theme.current().geometry[mode === 'constant-dt' ? 1 : 2]!;

const profiles = new WeakMap<SpacePath, Float64Array>();
const profileOf = (path: SpacePath): Float64Array => {
  let p = profiles.get(path);
  if (!p) profiles.set(path, (p = speedProfile(path)));
  return p;
};

/** What the plot draws for a path at the ride's time. */
function plotData(theme: FigureTheme, path: SpacePath, at: number): SpeedPlotData {
  return {
    dt: profileOf(path),
    constant: path.length / RIDE_SECONDS,
    at,
    seconds: RIDE_SECONDS,
    segments: path.segments.length,
    colors: { dt: rideColor(theme, 'constant-dt'), constant: rideColor(theme, 'constant-speed') },
    dtDash: DT_DASH,
  };
}

/** One line per dart: its speed now (in `data-speed` too), and where it is along the loop. */
function createReadouts() {
  const rows = RIDE_MODES.map((mode) => {
    const value = h('output', { class: 'paths-speed-value', 'aria-live': 'off' });
    const detail = h('span', { class: 'paths-speed-detail' });
    const row = h(
      'p',
      { class: `paths-speed-row ${mode}`, 'data-ride': mode },
      h('span', { class: 'paths-swatch', 'aria-hidden': 'true' }),
      h('span', { class: 'paths-speed-name', text: `${RIDE_NAMES[mode]}:` }),
      ' ',
      value,
      ' ',
      detail,
    );
    return { mode, row, value, detail };
  });
  return {
    elements: rows.map((r) => r.row),
    show(path: SpacePath, glyphs: readonly Glyph[]): void {
      for (const r of rows) {
        const g = glyphs.find((x) => x.mode === r.mode);
        if (!g) continue;
        r.value.textContent = `${formatDecimal(g.speed)} units/s`;
        r.row.dataset.speed = String(g.speed);
        r.row.dataset.distance = String(g.sample.s);
        r.detail.textContent = `(${formatDecimal(g.sample.s)} of ${formatDecimal(path.length)} units along, t = ${formatDecimal(g.sample.t)} in segment ${g.sample.segment + 1})`;
      }
    },
  };
}

/** The sentence under the readouts: how far the constant-dt speed swings. */
function summaryOf(path: SpacePath): string {
  const profile = profileOf(path);
  // A loop, not Math.min(...profile): spreading the typed array boxes its 241 numbers.
  let [slowest, fastest] = [Infinity, -Infinity];
  for (let i = 0; i < profile.length; i++) {
    slowest = Math.min(slowest, profile[i]!);
    fastest = Math.max(fastest, profile[i]!);
  }
  return `At constant dt the speed runs from ${formatDecimal(slowest)} to ${formatDecimal(fastest)} units/s; at constant speed it stays ${formatDecimal(path.length / RIDE_SECONDS)} units/s. Both darts take ${RIDE_SECONDS} s for the loop of ${formatDecimal(path.length)} units.`;
}

export function createSpeedPanel(theme: FigureTheme): SpeedPanel {
  const disposer = new Disposer();
  const canvas = h('canvas', { class: 'plot-canvas paths-speed-canvas', 'aria-hidden': 'true' });
  const readouts = createReadouts();
  const summary = h('p', { class: 'paths-speed-summary' });
  const element = h(
    'section',
    { class: 'part paths-speed', 'aria-labelledby': 'paths-speed-title' },
    h('h2', { class: 'part-title', id: 'paths-speed-title', text: 'Speed over one loop' }),
    h('div', { class: 'paths-speed-stage' }, canvas),
    ...readouts.elements,
    summary,
  );
  let last: { path: SpacePath; at: number } | undefined;
  const surface = createSurface(canvas, () => paint());
  disposer.add(() => surface.destroy());
  registerFigurePart(canvas, {
    size: () => ({ width: surface.width, height: surface.height }),
    draw: (pen) =>
      last &&
      drawSpeedPlot(
        pen,
        surface.width,
        surface.height,
        theme.current(),
        plotData(theme, last.path, last.at),
      ),
  });
  // The grid, axes and labels change with the size, the theme and the speeds' range only.
  const backdrop = createBackdropCache();
  disposer.add(() => backdrop.destroy());
  function paint(): void {
    if (!last || surface.width < 2) return;
    const pen = surface.begin();
    const th = theme.current();
    const d = plotData(theme, last.path, last.at);
    const { width, height } = surface;
    const box = speedPlotBox(width, height, th, d);
    const key = JSON.stringify([
      box,
      d.segments,
      d.colors,
      th.background,
      th.fontSize,
      th.strokeScale,
    ]);
    backdrop.paint(pen, key, surface.dpr, (p) =>
      drawSpeedPlotBackdrop(p, width, height, th, d, box),
    );
    drawSpeedPlotLines(pen, th, d, box);
  }
  disposer.add(theme.onChange(() => paint()));

  let shownPath: SpacePath | undefined;
  return {
    element,
    show(path, at, glyphs) {
      last = { path, at };
      paint();
      readouts.show(path, glyphs);
      if (path !== shownPath) summary.textContent = summaryOf((shownPath = path));
    },
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
