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
 * How a gesture moves a point, and the keys: spaceMoves.ts. The pointer and key wiring:
 * spaceViewInput.ts. Drawing: render/space.ts.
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
import type { Vec3 } from '../../math';
import { formatDecimal } from '../../math';
import type { OrbitCamera, Projection } from '../../render/camera3d';
import {
  defaultOrbitCamera,
  draughtsmanView,
  fitOrbitCamera,
  project,
} from '../../render/camera3d';
import type { Pen } from '../../render/pen';
import type {
  DepthItem,
  DropPoint,
  Ground,
  SpaceFrame,
  SpaceLabel,
  SpaceViewKind,
} from '../../render/space';
import {
  VIEW_AXIS_NAMES,
  drawDropLines,
  drawInDepthOrder,
  drawLabels,
  drawSpaceBackdrop,
  drawViewName,
  groundFor,
  markItem,
  spaceFrame,
} from '../../render/space';
import type { HandleShape } from '../../render/shapes';
import type { Surface } from '../../render/surface';
import { createSurface } from '../../render/surface';
import { Disposer, h } from '../kit/dom';
import { registerFigurePart } from '../kit/exportSources';
import type { FigureTheme } from '../kit/figureTheme';
import { APP_THEME } from '../kit/figureTheme';
import { textWidth } from '../kit/textWidth';
import type { SpaceViewId } from './spaceMoves';
import { DRAUGHTSMAN_VIEWS, describeOrbit, fitBalanced, standardCamera } from './spaceMoves';
import type { BackdropCache } from './backdropCache';
import { createBackdropCache } from './backdropCache';
import { createSpaceViewBar } from './spaceViewBar';
import { attachSpaceInput } from './spaceViewInput';
import './spaceView.css';

export interface SpaceHandle {
  /** Short name drawn beside it and read aloud ("P1"). */
  readonly label: string;
  readonly position: Vec3;
  readonly color: string;
  readonly shape?: HandleShape;
  /** Accessible name; defaults to "P1 at (x, y, z)". */
  readonly description?: string;
  /** Named on the canvas only while hovered, focused or in hand (a figure with many handles). */
  readonly quiet?: boolean;
}

export interface SpaceViewOptions {
  readonly label: string;
  handles(): readonly SpaceHandle[];
  moveHandle(index: number, to: Vec3): void;
  beginDrag?(index: number): (() => void) | void;
  draw(pen: Pen, frame: SpaceFrame): void;
  marks?(frame: SpaceFrame): readonly DepthItem[];
  dropPoints?(): readonly DropPoint[];
  fitPoints(): readonly Vec3[];
  describe?(): string;
  announce?(index: number): string;
  readonly theme?: FigureTheme;
  readonly threeViews?: boolean;
  onThreeViews?(on: boolean): void;
}

export interface SpaceView {
  /** The bar (projection, three views, drag mode, fit, reset) and the views; put it in a figure. */
  readonly element: HTMLElement;
  /** The live region; place it anywhere in the figure. */
  readonly live: HTMLElement;
  /** The text alternative (inside `element`). */
  readonly description: HTMLElement;
  /** Draws now (call from the figure's store frame). */
  render(): void;
  /** Draws in the next frame. */
  requestRender(): void;
  /** Frames every view around the figure. */
  fit(): void;
  /** The standard view (from the front left, 30° up), fitted. */
  resetView(): void;
  /** The figure changed which points it shows: refits if one is off a canvas, else draws. */
  keepInView(): void;
  setThreeViews(on: boolean): void;
  threeViews(): boolean;
  setProjection(projection: Projection): void;
  /** The camera of a view as last drawn (undefined before its first size). */
  camera(view?: SpaceViewId): OrbitCamera | undefined;
  destroy(): void;
}

/** A point in three coordinates as the page writes it: "(1, 2.5, 0)". */
export const fmtPoint3 = (p: Vec3): string =>
  `(${formatDecimal(p[0])}, ${formatDecimal(p[1])}, ${formatDecimal(p[2])})`;

/** A view's name, drawn in its corner and read aloud. */
export const VIEW_NAMES: Readonly<Record<SpaceViewId, string>> = {
  main: '3D view',
  top: `Top (${VIEW_AXIS_NAMES.top.join(', ')})`,
  front: `Front (${VIEW_AXIS_NAMES.front.join(', ')})`,
  side: `Side (${VIEW_AXIS_NAMES.side.join(', ')})`,
};

/** Quiet time before the text alternative is rewritten (as the plane). */
const DESCRIBE_PAUSE_MS = 500;
/** How far inside a canvas a handle must be to count as in view (px). */
const IN_VIEW_MARGIN = 8;

/** One canvas of the view and its handle buttons. */
export interface Stage {
  readonly id: SpaceViewId;
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly layer: HTMLElement;
  surface?: Surface;
  readonly buttons: HTMLButtonElement[];
  /** What each button was last given, so a render writes only what changed. */
  readonly shown: { name: string; transform: string; world: string; color: string }[];
  /** The handles' screen points as last painted: what the pointer picks from. */
  screen: ReturnType<typeof project>[];
  /** The grid or ground as a bitmap while it stays the same (a drag of a point). */
  readonly backdrop: BackdropCache;
}

let viewCounter = 0;

function createStage(id: SpaceViewId, label: string, describedBy: string): Stage {
  const canvas = h('canvas', { class: 'space-canvas', 'aria-hidden': 'true' });
  const layer = h('div', { class: 'handle-layer' });
  const main = id === 'main';
  const element = h(
    'div',
    {
      class: `space-stage space-stage-${id}`,
      'data-view': id,
      role: 'group',
      'aria-label': main ? `${label}: 3D view` : `${label}: ${VIEW_NAMES[id]} view`,
      // The orbit view takes the keys that turn it; the draughtsman's views have none.
      tabindex: main ? 0 : undefined,
      'aria-describedby': main ? describedBy : undefined,
      title: main ? 'Drag to turn the view; arrow keys turn it, + and − zoom, 0 resets' : undefined,
    },
    canvas,
    layer,
  );
  return {
    id,
    element,
    canvas,
    layer,
    buttons: [],
    shown: [],
    screen: [],
    backdrop: createBackdropCache(),
  };
}

export function createSpaceView(options: SpaceViewOptions): SpaceView {
  const disposer = new Disposer();
  const figureTheme = options.theme ?? APP_THEME;
  const n = ++viewCounter;
  const descriptionId = `space-description-${n}`;
  const live = h('div', { class: 'visually-hidden', 'aria-live': 'polite', role: 'status' });
  const description = h('p', {
    id: descriptionId,
    class: 'visually-hidden space-description',
    role: 'status',
  });
  const stages = (['main', ...DRAUGHTSMAN_VIEWS] as const).map((id) =>
    createStage(id, options.label, descriptionId),
  );
  const mainStage = stages[0]!;
  let three = options.threeViews ?? false;
  /** The orbit camera, and the one target and scale the three draughtsman's views share. */
  let main: OrbitCamera | undefined;
  let ortho: OrbitCamera | undefined;
  /** Not panned or zoomed since the last fit: such a view refits when its canvas resizes. */
  let mainFitted = false;
  let orthoFitted = false;
  let ground: Ground | undefined;

  // The third-angle layout: top above front, side right of front, the 3D view top right.
  const grid = h(
    'div',
    { class: 'space-grid', 'data-views': three ? 'four' : 'one' },
    ...[stages[1]!, mainStage, stages[2]!, stages[3]!].map((s) => s.element),
  );
  const bar = createSpaceViewBar(n, {
    projection: () => main?.projection ?? 'perspective',
    setProjection: (p) => setProjection(p),
    threeViews: () => three,
    setThreeViews: (on) => {
      setThreeViews(on);
      options.onThreeViews?.(on);
    },
    fit: () => fit(),
    reset: () => resetView(),
  });
  const element = h('div', { class: 'space-view' }, bar.element, grid, description);

  // Labels are measured once per text and font: a drag redraws every name in every view.
  const widths = new Map<string, number>();
  const measure = (text: string, font: string): number => {
    const key = `${font}|${text}`;
    let w = widths.get(key);
    if (w === undefined) {
      if (widths.size > 512) widths.clear();
      widths.set(key, (w = textWidth(text, font)));
    }
    return w;
  };

  const sizeOf = (s: Stage) => ({ width: s.surface?.width ?? 0, height: s.surface?.height ?? 0 });
  const shown = (s: Stage) => s.id === 'main' || three;

  /** A view's camera at its canvas's size. */
  function cameraOf(s: Stage, size = sizeOf(s)): OrbitCamera | undefined {
    if (s.id === 'main') return main && { ...main, ...size };
    return ortho && { ...draughtsmanView(ortho, s.id), ...size };
  }

  const padding = (w: number, hgt: number) => Math.max(36, Math.min(w, hgt) * 0.08);

  /** What a fit frames: the figure's points and where their drop lines land on the ground. */
  function framed(): Vec3[] {
    const points = options.fitPoints();
    return [...points, ...points.map((p): Vec3 => [p[0], p[1], 0])];
  }

  function fitMain(): void {
    const { width, height } = sizeOf(mainStage);
    if (width < 2) return;
    const base = main ?? defaultOrbitCamera(width, height);
    main = fitBalanced({ ...base, width, height }, framed(), padding(width, height));
    mainFitted = true;
  }
  function fitOrtho(): void {
    const points = framed();
    const fits = stages.slice(1).flatMap((s) => {
      const { width, height } = sizeOf(s);
      if (width < 2 || s.id === 'main') return [];
      const base = ortho ?? defaultOrbitCamera(width, height);
      const cam = { ...draughtsmanView(base, s.id), width, height };
      return [fitOrbitCamera(cam, points, padding(width, height))];
    });
    if (fits.length === 0) return;
    // One scale for all three, so the views line up: the one the widest needs.
    const widest = fits.reduce((a, b) => (b.distance > a.distance ? b : a));
    ortho = { ...widest, yaw: 0, pitch: 0 };
    orthoFitted = true;
  }

  function fit(): void {
    fitMain();
    if (three) fitOrtho();
    render();
  }

  function resetView(): void {
    const { width, height } = sizeOf(mainStage);
    if (main) main = standardCamera(main);
    else if (width >= 2) main = defaultOrbitCamera(width, height);
    fit();
  }

  function setProjection(p: Projection): void {
    if (!main || main.projection === p) return;
    main = { ...main, projection: p };
    // The same size at the target either way (camera3d.ts); the ends may need room.
    if (mainFitted) fitMain();
    bar.sync();
    render();
  }

  function setThreeViews(on: boolean): void {
    if (three === on) return;
    three = on;
    grid.dataset.views = on ? 'four' : 'one';
    bar.sync();
    // The canvases report their new sizes; each fitted view refits then.
    if (on) orthoFitted = true;
    mainFitted = true;
    describeAfter(0);
  }

  /** Whether every handle is on every shown canvas, `margin` px inside it. */
  function handlesInView(margin: number): boolean {
    const handles = options.handles();
    return stages.filter(shown).every((s) => {
      const cam = cameraOf(s);
      if (!cam || cam.width < 2) return true;
      return handles.every((hd) => {
        const p = project(cam, hd.position);
        return (
          p.visible &&
          p.x >= margin &&
          p.y >= margin &&
          p.x <= cam.width - margin &&
          p.y <= cam.height - margin
        );
      });
    });
  }

  const input = attachSpaceInput({
    stages,
    options,
    theme: figureTheme,
    cameraOf,
    heightMode: () => bar.heightMode(),
    // A turn or a zoom redraws only the views whose camera it changed.
    setMain: (cam) => ((main = cam), (mainFitted = false), requestRender(['main'])),
    setOrtho: (cam) => (
      (ortho = { ...cam, yaw: 0, pitch: 0 }),
      (orthoFitted = false),
      requestRender(DRAUGHTSMAN_VIEWS)
    ),
    fit: () => fit(),
    reset: () => resetView(),
    requestRender: () => requestRender(),
    announce: (index) => announce(index),
    released: () => (released = true),
    followed: () => {
      if (!handlesInView(0)) fit();
    },
  });
  disposer.add(() => input.destroy());

  for (const s of stages) {
    s.surface = createSurface(s.canvas, () => {
      if (s.id === 'main') {
        if (!main || (mainFitted && !input.holding())) fitMain();
      } else if (three && (!ortho || (orthoFitted && !input.holding()))) fitOrtho();
      render();
    });
    disposer.add(() => s.surface?.destroy());
    disposer.add(() => s.backdrop.destroy());
    registerFigurePart(s.canvas, {
      size: () => sizeOf(s),
      draw: (pen) => {
        const cam = cameraOf(s);
        if (cam) paint(pen, s, cam, options.handles());
      },
    });
  }

  function paint(
    pen: Pen,
    s: Stage,
    cam: OrbitCamera,
    handles: readonly SpaceHandle[],
    screen?: CanvasRenderingContext2D,
  ): ReturnType<typeof project>[] {
    const th = figureTheme.current();
    const kind: SpaceViewKind = s.id === 'main' ? 'orbit' : s.id;
    const frame = spaceFrame(kind, cam, th, measure);
    // The ground stays put while a point is in hand (its lines would jump under the pointer).
    if (!ground || !input.holding()) ground = groundFor(options.fitPoints());
    const g = ground;
    if (screen) {
      const look = [th.background, th.gridMinor, th.gridMajor, th.axis, th.label, th.fontSize];
      const key = JSON.stringify([cam, g, look, th.fontFamily, th.strokeScale]);
      s.backdrop.paint(screen, key, s.surface?.dpr ?? 1, (p) => drawSpaceBackdrop(p, frame, g));
    } else drawSpaceBackdrop(pen, frame, g);
    drawDropLines(pen, frame, [
      ...handles.map((hd) => ({ position: hd.position, color: hd.color })),
      ...(options.dropPoints?.() ?? []),
    ]);
    options.draw(pen, frame);
    const emphasis = input.emphasis(s.id);
    const labels: SpaceLabel[] = [];
    const items = handles.map((hd, i) => {
      const e = emphasis(i);
      const mark = {
        position: hd.position,
        label: hd.label,
        color: hd.color,
        shape: hd.shape,
        emphasis: e,
        unlabelled: hd.quiet === true && e === 'none',
      };
      return markItem(frame, mark, labels);
    });
    drawInDepthOrder(pen, frame, [...items, ...(options.marks?.(frame) ?? [])]);
    drawLabels(pen, frame, labels);
    if (s.id !== 'main') drawViewName(pen, frame, VIEW_NAMES[s.id]);
    else if (three) drawViewName(pen, frame, VIEW_NAMES.main);
    return handles.map((hd) => frame.project(hd.position));
  }

  function syncButtons(s: Stage, handles: readonly SpaceHandle[], cam: OrbitCamera): void {
    while (s.buttons.length > handles.length) {
      s.buttons.pop()?.remove();
      s.shown.pop();
    }
    while (s.buttons.length < handles.length) {
      const b = input.createButton(s, s.buttons.length);
      s.layer.append(b);
      s.buttons.push(b);
      s.shown.push({ name: '', transform: '', world: '', color: '' });
    }
    const where = s.id === 'main' ? '' : ` in the ${s.id} view`;
    handles.forEach((hd, i) => {
      const b = s.buttons[i]!;
      const was = s.shown[i]!;
      if (b.dataset.handle !== hd.label) b.dataset.handle = hd.label;
      if (was.color !== hd.color) b.style.setProperty('--handle-color', (was.color = hd.color));
      const name = `${hd.description ?? `${hd.label} at ${fmtPoint3(hd.position)}`}${where}`;
      if (was.name !== name) b.setAttribute('aria-label', (was.name = name));
      // The exact coordinates, for tests and for authors reading the page.
      const world = hd.position.join(',');
      if (was.world !== world) b.dataset.world = was.world = world;
      const p = project(cam, hd.position);
      const ok = p.visible && Number.isFinite(p.x) && Number.isFinite(p.y);
      const transform = `translate(${ok ? p.x : -9999}px, ${ok ? p.y : -9999}px)`;
      if (was.transform !== transform) b.style.transform = was.transform = transform;
    });
  }

  /** Draws the views (`only`: these, for a change of their camera alone; else all). */
  function render(only?: ReadonlySet<SpaceViewId>): void {
    const handles = options.handles();
    for (const s of stages) {
      const cam = cameraOf(s);
      if (!shown(s) || !cam || !s.surface || cam.width < 2) continue;
      if (only && !only.has(s.id)) continue;
      const pen = s.surface.begin();
      pen.clearRect(0, 0, cam.width, cam.height);
      s.screen = paint(pen, s, cam, handles, pen);
      syncButtons(s, handles, cam);
      // The camera drawn with, for tests and authors: target, angles, distance, projection, size.
      const camera = JSON.stringify(cam);
      if (s.element.dataset.camera !== camera) s.element.dataset.camera = camera;
    }
    // A point in hand is described when it is let go, not while it moves.
    if (input.holding()) window.clearTimeout(describeTimer);
    else if (released || description.textContent === '') describeNow();
    else describeAfter(DESCRIBE_PAUSE_MS);
    released = false;
  }

  let frame = 0;
  /** The views a pending frame redraws; undefined: all of them. */
  let pending: Set<SpaceViewId> | undefined;
  function requestRender(views?: readonly SpaceViewId[]): void {
    if (!frame) pending = views && new Set(views);
    else if (!views) pending = undefined;
    else if (pending) for (const v of views) pending.add(v);
    if (!frame)
      frame = requestAnimationFrame(() => {
        frame = 0;
        const only = pending;
        pending = undefined;
        render(only);
      });
  }
  disposer.add(() => cancelAnimationFrame(frame));
  disposer.add(
    figureTheme.onChange(() => {
      // Projector type and strokes need more room: fitted views refit.
      if (mainFitted) fitMain();
      if (three && orthoFitted) fitOrtho();
      requestRender();
    }),
  );

  let announceTimer = 0;
  function announce(index: number): void {
    // After the frame, so the message reads the new numbers.
    window.clearTimeout(announceTimer);
    announceTimer = window.setTimeout(() => {
      const hd = options.handles()[index];
      if (!hd) return;
      live.textContent =
        options.announce?.(index) ?? `${hd.label} moved to ${fmtPoint3(hd.position)}`;
    }, 60);
  }
  disposer.add(() => window.clearTimeout(announceTimer));

  let describeTimer = 0;
  let released = false;
  function describeNow(): void {
    describeTimer = 0;
    const view = main ? describeOrbit(main) : 'perspective';
    const beside = three ? '; beside it the top (x, y), front (x, z) and side (y, z) views' : '';
    const content =
      options.describe?.() ??
      options
        .handles()
        .map((hd) => `${hd.label} at ${fmtPoint3(hd.position)}`)
        .join(', ') + '.';
    const text = `Seen ${view}${beside}. ${content}`;
    if (description.textContent !== text) description.textContent = text;
  }
  function describeAfter(ms: number): void {
    window.clearTimeout(describeTimer);
    describeTimer = window.setTimeout(describeNow, ms);
  }
  disposer.add(() => window.clearTimeout(describeTimer));

  return {
    element,
    live,
    description,
    render: () => render(),
    requestRender: () => requestRender(),
    fit,
    resetView,
    keepInView() {
      if (!handlesInView(IN_VIEW_MARGIN)) fit();
      else render();
    },
    setThreeViews,
    threeViews: () => three,
    setProjection,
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
