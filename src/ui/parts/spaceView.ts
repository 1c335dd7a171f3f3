/**
 * A 3D view: points in space on canvases, seen through an orbit camera (perspective or
 * orthographic) and, on request, beside the draughtsman's three views — top (x, y), front
 * (x, z) and side (y, z), in the third-angle layout (the top view above the front view, the
 * side view to its right: each pair shares an axis, drawn at one scale). The figure says what
 * its handles are, what moving one means and what to draw; the view does the rest: the ground
 * grid and the axes, drop lines, the handles in depth order, picking the nearest under the
 * pointer, dragging in any view (the others follow), orbit, zoom, fit and reset, focusable
 * handles with their keys, a polite live region, a text description, crisp high-DPI canvases
 * and the PNG/SVG export of what is shown.
 *
 * The pieces: how a gesture moves a point and the keys (spaceMoves.ts), the pointer and key
 * wiring (spaceViewInput.ts), the cameras and their fits (spaceViewCameras.ts), painting a view
 * and its buttons (spaceViewPaint.ts, drawing in render/space.ts), the words (spaceViewWords.ts),
 * the bar (spaceViewBar.ts), a view's canvas and what a figure gives (spaceStage.ts).
 *
 * Options (what a figure gives; the lab's 3D mode is one such figure, spaceCurve.ts another):
 * - `label`: the figure's accessible name ("Space curve").
 * - `handles()`: the handles as they are now — label, position (x, y, z), colour, shape, and an
 *   accessible name (default "P1 at (x, y, z)").
 * - `moveHandle(index, to)`: a drag or a key moved handle `index` to `to` (already rounded).
 * - `beginDrag(index)`: a drag starts; returns what puts it back (Escape).
 * - `draw(pen, frame)`: the figure's own lines (curve, polygon, arrows), between the ground and
 *   the handles; `frame` has the view's kind, camera, projector and theme.
 * - `marks(frame)`: more things drawn in depth order with the handles (Q(t), a glyph).
 * - `dropPoints()`: points besides the handles that drop a line to the ground (Q(t)).
 * - `fitPoints()`: what "Fit view" must show.
 * - `describe()`: the figure in words (points in three coordinates); the view adds how it is seen.
 * - `announce(index)`: what the live region says after a move ("P2 moved to (1, 2, 3)").
 * - `theme`: the figure's theme (default the app's); `threeViews`: open with the three views;
 *   `onThreeViews(on)`: the student switched them (a scene may keep it in its URL).
 */
import type { OrbitCamera, Projection } from '../../render/camera3d';
import { createSurface } from '../../render/surface';
import { Disposer, h } from '../kit/dom';
import { registerFigurePart } from '../kit/exportSources';
import { APP_THEME } from '../kit/figureTheme';
import type { HandleView } from './handleFigure';
import type { SpaceViewId } from './spaceMoves';
import { DRAUGHTSMAN_VIEWS } from './spaceMoves';
import type { SpaceHandle, SpaceViewOptions, Stage } from './spaceStage';
import { createStage } from './spaceStage';
import type { ViewCameras } from './spaceViewCameras';
import { createViewCameras } from './spaceViewCameras';
import { createSpaceViewBar } from './spaceViewBar';
import { attachSpaceInput } from './spaceViewInput';
import type { SpacePainter } from './spaceViewPaint';
import { createSpacePainter } from './spaceViewPaint';
import { createSpaceWords } from './spaceViewWords';
import './spaceView.css';

export type { SpaceHandle, SpaceViewOptions } from './spaceStage';
export { VIEW_NAMES, fmtPoint3 } from './spaceStage';

export interface SpaceView extends HandleView {
  /** The standard view (from the front left, 30° up), fitted. */
  resetView(): void;
  setThreeViews(on: boolean): void;
  threeViews(): boolean;
  setProjection(projection: Projection): void;
  /** The camera of a view as last drawn (undefined before its first size). */
  camera(view?: SpaceViewId): OrbitCamera | undefined;
}

/** How far inside a canvas a handle must be to count as in view (px). */
const IN_VIEW_MARGIN = 8;

let viewCounter = 0;

/** The views' DOM: the live region, the description, and the four stages in their layout. */
function createViews(label: string, three: boolean) {
  const n = ++viewCounter;
  const descriptionId = `space-description-${n}`;
  const live = h('div', { class: 'visually-hidden', 'aria-live': 'polite', role: 'status' });
  const description = h('p', {
    id: descriptionId,
    class: 'visually-hidden space-description',
    role: 'status',
  });
  const stages = (['main', ...DRAUGHTSMAN_VIEWS] as const).map((id) =>
    createStage(id, label, descriptionId),
  );
  // The third-angle layout: top above front, side right of front, the 3D view top right.
  const grid = h(
    'div',
    { class: 'space-grid', 'data-views': three ? 'four' : 'one' },
    ...[stages[1]!, stages[0]!, stages[2]!, stages[3]!].map((s) => s.element),
  );
  return { n, live, description, stages, grid };
}

/**
 * One animation frame for every request until it comes, remembering which views it must redraw:
 * a turn of the 3D view redraws that view alone, any other change all of them.
 */
function frameScheduler(render: (only?: ReadonlySet<SpaceViewId>) => void) {
  let frame = 0;
  let pending: Set<SpaceViewId> | undefined;
  return {
    request(views?: readonly SpaceViewId[]): void {
      if (!frame) pending = views && new Set(views);
      else if (!views) pending = undefined;
      else if (pending) for (const v of views) pending.add(v);
      if (frame) return;
      frame = requestAnimationFrame(() => {
        frame = 0;
        const only = pending;
        pending = undefined;
        render(only);
      });
    },
    destroy: () => cancelAnimationFrame(frame),
  };
}

const sizeOf = (s: Stage) => ({ width: s.surface?.width ?? 0, height: s.surface?.height ?? 0 });
const cameraStage = (s: Stage) => ({ id: s.id, size: () => sizeOf(s) });

/**
 * Paints each view (of `only`, when given), then places its buttons: every canvas first, as a
 * change of a canvas's font after a write to the page makes the browser bring the page's style
 * up to date there and then (a drag's buttons move in every view, and each view has two fonts).
 */
function paintViews(
  views: readonly Stage[],
  cameraOf: (s: Stage) => OrbitCamera | undefined,
  painter: SpacePainter,
  handles: readonly SpaceHandle[],
  only?: ReadonlySet<SpaceViewId>,
): void {
  const painted: [Stage, OrbitCamera][] = [];
  for (const s of views) {
    const cam = cameraOf(s);
    if (!cam || !s.surface || cam.width < 2 || (only && !only.has(s.id))) continue;
    const pen = s.surface.begin();
    pen.clearRect(0, 0, cam.width, cam.height);
    s.screen = painter.paint(pen, s, cam, handles, pen);
    painted.push([s, cam]);
  }
  for (const [s, cam] of painted) {
    painter.syncButtons(s, handles, s.screen);
    // The camera drawn with, for tests and authors: target, angles, distance, projection, size.
    const camera = JSON.stringify(cam);
    if (s.element.dataset.camera !== camera) s.element.dataset.camera = camera;
  }
}

/** PNG and SVG export a view as it is shown: its painter, through the exporter's pen. */
function exportable(
  s: Stage,
  cameraOf: (s: Stage) => OrbitCamera | undefined,
  painter: SpacePainter,
  options: SpaceViewOptions,
): void {
  registerFigurePart(s.canvas, {
    size: () => sizeOf(s),
    draw: (pen) => {
      const cam = cameraOf(s);
      if (cam) painter.paint(pen, s, cam, options.handles());
    },
  });
}

/** Whether every handle is on every shown canvas, `margin` px inside it. */
function handlesInView(
  cameras: ViewCameras,
  options: SpaceViewOptions,
  shown: readonly Stage[],
  margin: number,
): boolean {
  const points = options.handles().map((hd) => hd.position);
  return cameras.inView(points, shown.map(cameraStage), margin);
}

/**
 * Each view's crisp canvas: a new size refits a fitted camera and redraws; the export draws it
 * with the same painter.
 */
function mountSurfaces(
  stages: readonly Stage[],
  view: {
    cameras: ViewCameras;
    painter: SpacePainter;
    options: SpaceViewOptions;
    three(): boolean;
    holding(): boolean;
    render(): void;
  },
  disposer: Disposer,
): void {
  const cameraOf = (s: Stage) => view.cameras.cameraOf(cameraStage(s));
  for (const s of stages) {
    s.surface = createSurface(s.canvas, () => {
      view.cameras.resized(cameraStage(s), view.three(), view.holding());
      view.render();
    });
    disposer.add(() => (s.surface?.destroy(), s.backdrop.destroy(), s.nameStamp.destroy()));
    exportable(s, cameraOf, view.painter, view.options);
  }
}

/**
 * How the views are laid out and seen — the bar's projection, the three views on or off, Fit and
 * Reset — and what each changes: the cameras, the grid's layout, the bar itself.
 */
function viewLayout(
  n: number,
  grid: HTMLElement,
  cameras: ViewCameras,
  options: SpaceViewOptions,
  hooks: { render(): void; relaid(): void },
) {
  let three = options.threeViews ?? false;
  const fit = (): void => (cameras.fit(three), hooks.render());
  const reset = (): void => (cameras.reset(three), hooks.render());
  const setProjection = (p: Projection): void => {
    if (cameras.setProjection(p)) hooks.render();
    bar.sync();
  };
  const setThreeViews = (on: boolean): void => {
    if (three === on) return;
    three = on;
    grid.dataset.views = on ? 'four' : 'one';
    bar.sync();
    // The canvases report their new sizes; each fitted view refits then.
    cameras.relayout(on);
    hooks.relaid();
  };
  const bar = createSpaceViewBar(n, {
    projection: () => cameras.projection(),
    setProjection,
    threeViews: () => three,
    setThreeViews: (on) => (setThreeViews(on), options.onThreeViews?.(on)),
    fit,
    reset,
  });
  return { bar, three: () => three, fit, reset, setProjection, setThreeViews };
}

/** The view composed of its pieces, in the order they need each other. */
export function createSpaceView(options: SpaceViewOptions): SpaceView {
  const disposer = new Disposer();
  const figureTheme = options.theme ?? APP_THEME;
  const { n, live, description, stages, grid } = createViews(
    options.label,
    options.threeViews ?? false,
  );
  const cameras = createViewCameras(stages.map(cameraStage), () => options.fitPoints());
  const cameraOf = (s: Stage) => cameras.cameraOf(cameraStage(s));
  const layout = viewLayout(n, grid, cameras, options, {
    render: () => render(),
    relaid: () => words.later(0),
  });
  const { bar, three, fit, reset } = layout;
  const shown = () => stages.filter((s) => s.id === 'main' || three());
  const inView = (margin: number) => handlesInView(cameras, options, shown(), margin);
  const element = h('div', { class: 'space-view' }, bar.element, grid, description);
  const words = createSpaceWords(options, live, description, () => ({
    camera: cameraOf(stages[0]!),
    three: three(),
  }));
  const input = attachSpaceInput({
    stages,
    options,
    theme: figureTheme,
    cameraOf,
    heightMode: () => bar.heightMode(),
    setMain: (cam) => (cameras.setMain(cam), frames.request(['main'])),
    setOrtho: (cam) => (cameras.setOrtho(cam), frames.request(DRAUGHTSMAN_VIEWS)),
    fit,
    reset,
    requestRender: () => frames.request(),
    announce: (index) => words.announce(index),
    released: () => words.released(),
    followed: () => (inView(0) ? undefined : fit()),
  });
  const holding = () => input.holding();
  const painter = createSpacePainter({
    options,
    theme: figureTheme,
    holding,
    emphasis: (view) => input.emphasis(view),
    threeViews: three,
    createButton: (s, index) => input.createButton(s, index),
  });
  const frames = frameScheduler((only) => render(only));
  disposer.add(() => (frames.destroy(), input.destroy(), words.destroy()));
  mountSurfaces(stages, { cameras, painter, options, three, holding, render }, disposer);
  // Projector type and strokes need more room: fitted views refit.
  disposer.add(figureTheme.onChange(() => (cameras.restyled(three()), frames.request())));

  /** Draws the views (`only`: these, for a change of their camera alone; else all). */
  function render(only?: ReadonlySet<SpaceViewId>): void {
    paintViews(shown(), cameraOf, painter, options.handles(), only);
    // A point in hand is described when it is let go, not while it moves.
    words.painted(input.holding());
  }

  return {
    element,
    live,
    description,
    render: () => render(),
    requestRender: () => frames.request(),
    fit,
    resetView: reset,
    keepInView: () => (inView(IN_VIEW_MARGIN) ? render() : fit()),
    setThreeViews: layout.setThreeViews,
    threeViews: three,
    setProjection: layout.setProjection,
    camera: (view = 'main') => {
      const s = stages.find((st) => st.id === view);
      return s && cameraOf(s);
    },
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
