/**
 * Painting one view of the 3D view, and keeping its handle buttons on the picture: the backdrop
 * (kept as a bitmap while it stays the same), the drop lines, the figure's own lines, the
 * handles and the figure's marks in depth order, the names over them, and the view's name.
 */
import { appendChildren } from '../kit/dom';
import type { OrbitCamera, ScreenPoint } from '../../render/camera3d';
import type { Theme } from '../../render/palette';
import type { Pen } from '../../render/pen';
import type { Ground, SpaceFrame, SpaceLabel, SpaceViewKind } from '../../render/space';
import {
  drawDropLines,
  drawInDepthOrder,
  drawLabels,
  drawSpaceBackdrop,
  drawViewName,
  groundFor,
  markItem,
  spaceFrame,
  viewNameInk,
  viewObstacles,
  withPoints,
} from '../../render/space';
import type { FigureTheme } from '../kit/figureTheme';
import { textWidth } from '../kit/textWidth';
import type { SpaceViewId } from './spaceMoves';
import type { SpaceHandle, SpaceViewOptions, Stage } from './spaceStage';
import { VIEW_NAMES, fmtPoint3 } from './spaceStage';

export interface SpacePainter {
  /**
   * Draws view `s` with `cam` onto `pen`; `screen` is the view's own canvas (the backdrop may then
   * come from its bitmap). Returns the handles' screen points, for picking.
   */
  paint(
    pen: Pen,
    s: Stage,
    cam: OrbitCamera,
    handles: readonly SpaceHandle[],
    screen?: CanvasRenderingContext2D,
  ): ScreenPoint[];
  /**
   * Gives each handle of view `s` its button, named and placed on the picture: at `onScreen`,
   * the handles' points as `paint` returned them.
   */
  syncButtons(s: Stage, handles: readonly SpaceHandle[], onScreen: readonly ScreenPoint[]): void;
}

export interface PainterContext {
  readonly options: SpaceViewOptions;
  readonly theme: FigureTheme;
  /** A point is in hand: the ground keeps its lines under the pointer. */
  holding(): boolean;
  emphasis(view: SpaceViewId): (index: number) => 'none' | 'hover' | 'active';
  /** Whether the draughtsman's views are shown (the 3D view is then named too). */
  threeViews(): boolean;
  createButton(s: Stage, index: number): HTMLButtonElement;
}

/** What painting remembers between frames: the ground (kept while a point is in hand), label widths. */
interface PaintMemory {
  ground?: Ground;
  measure(text: string, font: string): number;
  /** Each view's memo (viewMemo), as its last paint made it. */
  readonly views: WeakMap<Stage, ViewMemo>;
}

/** What a view's camera, ground, theme and name alone decide: its bitmaps' keys, its words. */
interface ViewMemo {
  readonly cam: OrbitCamera;
  readonly ground: Ground;
  readonly theme: Theme;
  readonly viewName: string | undefined;
  readonly backdropKey: string;
  readonly nameKey: string;
  readonly obstacles: ReturnType<typeof viewObstacles>;
}

const sameCamera = (a: OrbitCamera, b: OrbitCamera): boolean =>
  a.target[0] === b.target[0] &&
  a.target[1] === b.target[1] &&
  a.target[2] === b.target[2] &&
  a.yaw === b.yaw &&
  a.pitch === b.pitch &&
  a.distance === b.distance &&
  a.fov === b.fov &&
  a.projection === b.projection &&
  a.width === b.width &&
  a.height === b.height;

/**
 * The view's memo for this paint: the last one while nothing it depends on changed (a drag of a
 * point keeps the camera, the ground and the theme: the key and the ground's words are the same).
 */
function viewMemo(
  memory: PaintMemory,
  s: Stage,
  frame: SpaceFrame,
  g: Ground,
  viewName: string | undefined,
): ViewMemo {
  const { camera: cam, theme: th } = frame;
  const was = memory.views.get(s);
  if (
    was &&
    was.ground === g &&
    was.theme === th &&
    was.viewName === viewName &&
    sameCamera(was.cam, cam)
  )
    return was;
  const look = [th.background, th.gridMinor, th.gridMajor, th.axis, th.label, th.fontSize];
  const backdropKey = JSON.stringify([cam, g, look, th.fontFamily, th.strokeScale, viewName]);
  const nameKey = JSON.stringify([viewName, th.label, th.background, th.fontSize, th.fontFamily]);
  const memo = {
    cam,
    ground: g,
    theme: th,
    viewName,
    backdropKey,
    nameKey,
    obstacles: viewObstacles(frame, g, viewName),
  };
  memory.views.set(s, memo);
  return memo;
}

function paintView(
  ctx: PainterContext,
  memory: PaintMemory,
  pen: Pen,
  s: Stage,
  cam: OrbitCamera,
  handles: readonly SpaceHandle[],
  screen?: CanvasRenderingContext2D,
): ScreenPoint[] {
  const { options } = ctx;
  const th = ctx.theme.current();
  const kind: SpaceViewKind = s.id === 'main' ? 'orbit' : s.id;
  const frame = spaceFrame(kind, cam, th, memory.measure);
  // The ground stays put while a point is in hand (its lines would jump under the pointer).
  if (!memory.ground || !ctx.holding()) memory.ground = groundFor(options.fitPoints());
  const g = memory.ground;
  const viewName = s.id !== 'main' || ctx.threeViews() ? VIEW_NAMES[s.id] : undefined;
  const memo = viewMemo(memory, s, frame, g, viewName);
  if (screen) {
    const draw = (p: Pen) => drawSpaceBackdrop(p, frame, g, viewName);
    s.backdrop.paint(screen, memo.backdropKey, s.surface?.dpr ?? 1, draw);
  } else drawSpaceBackdrop(pen, frame, g, viewName);
  drawDropLines(pen, frame, [
    ...handles.map((hd) => ({ position: hd.position, color: hd.color })),
    ...(options.dropPoints?.() ?? []),
  ]);
  options.draw(pen, frame);
  const emphasis = ctx.emphasis(s.id);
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
    return markItem(frame, mark);
  });
  const labels: SpaceLabel[] = [];
  drawInDepthOrder(pen, frame, [...items, ...(options.marks?.(frame) ?? [])], labels);
  const onScreen = handles.map((hd) => frame.project(hd.position));
  // Names keep off each other, every point, the ground's words and the view's name.
  const points = [...onScreen.filter((p) => p.visible), ...labels];
  drawLabels(pen, frame, labels, withPoints(th, memo.obstacles, points));
  if (viewName !== undefined) paintViewName(pen, s, frame, viewName, memo.nameKey, screen);
  return onScreen;
}

/**
 * The view's name over the picture; on screen copied from its bitmap (nine halo texts and a font
 * of their own, in every view on every frame of a drag, otherwise).
 */
function paintViewName(
  pen: Pen,
  s: Stage,
  frame: SpaceFrame,
  name: string,
  key: string,
  screen?: CanvasRenderingContext2D,
): void {
  if (!screen) return drawViewName(pen, frame, name);
  const box = viewNameInk(frame, name);
  s.nameStamp.paint(screen, key, s.surface?.dpr ?? 1, (p) => drawViewName(p, frame, name), box);
}

function syncButtons(
  ctx: PainterContext,
  s: Stage,
  handles: readonly SpaceHandle[],
  onScreen: readonly ScreenPoint[],
): void {
  while (s.buttons.length > handles.length) {
    s.buttons.pop()?.remove();
    s.shown.pop();
  }
  while (s.buttons.length < handles.length) {
    const b = ctx.createButton(s, s.buttons.length);
    appendChildren(s.layer, b);
    s.buttons.push(b);
    s.shown.push({ label: '', name: '', transform: '', world: '', color: '' });
  }
  const where = s.id === 'main' ? '' : ` in the ${s.id} view`;
  handles.forEach((hd, i) => {
    const b = s.buttons[i]!;
    const was = s.shown[i]!;
    // A handle is given once: a figure that keeps its handle objects has its buttons kept too.
    if (was.of !== hd) {
      was.of = hd;
      if (was.label !== hd.label) b.dataset.handle = was.label = hd.label;
      if (was.color !== hd.color) b.style.setProperty('--handle-color', (was.color = hd.color));
      const name = `${hd.description ?? `${hd.label} at ${fmtPoint3(hd.position)}`}${where}`;
      if (was.name !== name) b.setAttribute('aria-label', (was.name = name));
      // The exact coordinates, for tests and for authors reading the page.
      const world = hd.position.join(',');
      if (was.world !== world) b.dataset.world = was.world = world;
    }
    const p = onScreen[i];
    const ok = p !== undefined && p.visible && Number.isFinite(p.x) && Number.isFinite(p.y);
    const transform = ok ? `translate(${p.x}px, ${p.y}px)` : 'translate(-9999px, -9999px)';
    if (was.transform !== transform) b.style.transform = was.transform = transform;
  });
}

export function createSpacePainter(ctx: PainterContext): SpacePainter {
  // Labels are measured once per text and font: a drag redraws every name in every view.
  const widths = new Map<string, number>();
  const memory: PaintMemory = {
    views: new WeakMap(),
    measure(text, font) {
      const key = `${font}|${text}`;
      let w = widths.get(key);
      if (w === undefined) {
        if (widths.size > 512) widths.clear();
        widths.set(key, (w = textWidth(text, font)));
      }
      return w;
    },
  };
  return {
    paint: (pen, s, cam, handles, screen) => paintView(ctx, memory, pen, s, cam, handles, screen),
    syncButtons: (s, handles, onScreen) => syncButtons(ctx, s, handles, onScreen),
  };
}
