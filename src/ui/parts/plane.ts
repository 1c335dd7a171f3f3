/**
 * A y-up world plane on a canvas with draggable, focusable control points: the
 * shared stage of every figure that lets a student move points (the curve view,
 * the spline's ducks, joined segments, …). The figure says what the handles
 * are, what moving one means, and what to draw; the plane does the rest —
 * camera (fit, pan, wheel and pinch zoom), Pointer Events with capture, the
 * keyboard, a polite live region, and crisp high-DPI drawing.
 */
import type { Vec2 } from '../../math';
import { formatPoint } from '../../math';
import type { Camera } from '../../render/camera';
import {
  boundsOf,
  fitCamera,
  panBy,
  resizeCamera,
  screenToWorld,
  worldToScreen,
  zoomAt,
} from '../../render/camera';
import { axisNameBoxes, drawGrid, gridSpacing } from '../../render/drawGrid';
import type { Box } from '../../render/labelPlacement';
import type { Theme } from '../../render/palette';
import type { Pen } from '../../render/pen';
import type { HandleShape } from '../../render/shapes';
import { drawHandle, drawHandles } from '../../render/shapes';
import { createSurface } from '../../render/surface';
import { Disposer, h } from '../kit/dom';
import { registerFigurePart } from '../kit/exportSources';
import { emitGesture } from '../kit/undo';
import { drawHandleLabel } from './handleLabel';
import type { FigureTheme } from '../kit/figureTheme';

export interface PlaneHandle {
  /** Short name drawn beside it and read aloud ("P1", "R4", "duck 3"). */
  readonly label: string;
  readonly position: Vec2;
  readonly color: string;
  readonly shape?: HandleShape;
  /** Accessible name; defaults to "label at (x, y)". */
  readonly description?: string;
}

export interface PlaneOptions {
  /** Accessible name of the figure. */
  readonly label: string;
  /** The handles as they are now. */
  handles(): readonly PlaneHandle[];
  /** Moves handle `index` to world point `to` (already rounded to the view's precision). */
  moveHandle(index: number, to: Vec2): void;
  /** Called when a drag starts; the returned function undoes the drag (Escape). */
  beginDrag?(index: number): (() => void) | void;
  /** Draws the figure's content between the grid and the handles. */
  draw(pen: Pen, camera: Camera, theme: Theme): void;
  /** World points the view must show when it fits. */
  fitPoints(): readonly Vec2[];
  /** What the live region says after a move ("P1 moved to (2, 3)"). */
  announce?(index: number): string;
  /**
   * The figure's text alternative: its geometry (and Q(t)) in words. Defaults to the
   * handles and their positions.
   */
  describe?(): string;
  /** Draw the grid (default true). */
  readonly grid?: boolean;
  /** The theme to draw with: the scene's (SceneContext.theme). */
  readonly theme: FigureTheme;
  /** A title for the picture in an export, where the page titles it apart from its neighbours. */
  readonly caption?: string;
}

export interface Plane {
  /** The stage: canvas, handle buttons and the fit button. Put it in a figure. */
  readonly element: HTMLElement;
  /** The live region; place it anywhere in the figure. */
  readonly live: HTMLElement;
  /** The text alternative (inside `element`), polite, rewritten on release or after a pause. */
  readonly description: HTMLElement;
  /** Draws now (call from the figure's store frame). */
  render(): void;
  /** Draws in the next frame (camera or settings changed). */
  requestRender(): void;
  fit(): void;
  /**
   * The figure changed which points it shows (a new basis, new constraints): refits the view
   * if one of them is off the canvas; otherwise just draws, the picture staying where it was.
   */
  keepInView(): void;
  camera(): Camera | undefined;
  /** Draws the whole picture onto another pen (exports). */
  drawTo(pen: Pen, width: number, height: number): void;
  destroy(): void;
}

/** How far inside the canvas's edges a handle must be to count as in view (CSS px). */
const IN_VIEW_MARGIN = 8;

/** Above this many handles only the hovered or dragged one is labelled. */
export const LABEL_LIMIT = 40;

/**
 * Quiet time before the text alternative is rewritten: a screen reader hears the
 * figure once the hand rests, never on every frame of a drag or a held arrow key.
 */
export const DESCRIBE_PAUSE_MS = 500;

let planeCounter = 0;

/** A box in a plane's CSS px: left, top, right, bottom. */
type Reach = [number, number, number, number];

/** How far inside the visible canvas a dragged (or key-moved) handle's centre stays (CSS px). */
const DRAG_MARGIN = 12;

/**
 * Where a dragged handle may go, in the plane's px: the canvas, cut to the part inside the
 * window (a figure scrolled half off the page keeps its points on the half one can see),
 * `DRAG_MARGIN` inside. A canvas hardly on screen at all keeps the whole canvas.
 */
function reachOf(rect: DOMRect): Reach {
  const doc = document.documentElement;
  const box: Reach = [
    Math.max(0, -rect.left),
    Math.max(0, -rect.top),
    Math.min(rect.width, doc.clientWidth - rect.left),
    Math.min(rect.height, doc.clientHeight - rect.top),
  ];
  const m = DRAG_MARGIN;
  const usable = (b: Reach): boolean => b[2] - b[0] > 2 * m && b[3] - b[1] > 2 * m;
  const [x0, y0, x1, y1] = usable(box) ? box : [0, 0, rect.width, rect.height];
  return [x0 + m, y0 + m, Math.max(x0 + m, x1 - m), Math.max(y0 + m, y1 - m)];
}

/** Position precision while dragging: a hundredth of the grid step, so numbers stay short. */
function roundTo(value: number, quantum: number): number {
  const r = Math.round(value / quantum) * quantum;
  // Strip binary noise (0.30000000000000004) so the URL and inputs read cleanly.
  return Number(r.toPrecision(12)) || 0;
}

export function createPlane(options: PlaneOptions): Plane {
  const disposer = new Disposer();
  const figureTheme = options.theme;
  const canvas = h('canvas', { class: 'plane-canvas', 'aria-hidden': 'true' });
  const handleLayer = h('div', { class: 'handle-layer' });
  const live = h('div', { class: 'visually-hidden', 'aria-live': 'polite', role: 'status' });
  const descriptionId = `plane-description-${++planeCounter}`;
  // role=status: polite and atomic by definition (an explicit aria-live would make it
  // one more `[aria-live]` beside the move announcements).
  const description = h('p', {
    id: descriptionId,
    class: 'visually-hidden plane-description',
    role: 'status',
  });
  const fitButton = h('button', {
    class: 'chip fit-button',
    type: 'button',
    title: 'Show the whole figure',
    text: 'Fit view',
  });
  const element = h(
    'div',
    {
      class: 'plane',
      role: 'group',
      'aria-label': options.label,
      'aria-describedby': descriptionId,
    },
    canvas,
    handleLayer,
    fitButton,
    description,
  );

  let cam: Camera | undefined;
  let hovered = -1;
  let active = -1;
  const buttons: HTMLButtonElement[] = [];

  /** Ends the drag in progress, keeping the point where it is (faults: blur, hidden tab). */
  let endDrag: (() => void) | undefined;
  /** The plane's place on the page changed since the drag read it (resize, scroll, new ratio). */
  let layoutStale = false;

  /**
   * The view is still a fitted one: the student has not panned or zoomed since. Such a view
   * refits when the window, the type size or the stroke scale changes (projector mode), so the
   * whole figure stays framed. The page's own reflow (a legend a line longer after a basis
   * switch) keeps the picture where it is, unless it would cut a handle off. A view the
   * student panned or zoomed keeps their scale and corner.
   */
  let fitted = false;
  /** The type size and stroke scale of the last fit. */
  let fittedType = '';
  const typeOf = (th: Theme): string => `${th.fontSize} ${th.strokeScale}`;
  /** What the canvas's last size was laid out for: the window's size and the type. */
  let sizedFor = '';
  const outerKey = (): string =>
    `${window.innerWidth}x${window.innerHeight} ${typeOf(figureTheme.current())}`;
  /** A point is in hand: the view stays put under the pointer until it is let go. */
  const holding = (): boolean => active !== -1;

  const surface = createSurface(canvas, () => {
    layoutStale = true;
    const outer = outerKey();
    const outerChanged = outer !== sizedFor;
    sizedFor = outer;
    // fit() paints; painting again here drew every new figure twice.
    if (!cam) {
      fit();
      return;
    }
    cam = resizeCamera(cam, surface.width, surface.height);
    if (fitted && !holding() && (outerChanged || !handlesInView(IN_VIEW_MARGIN))) fit();
    else render();
  });
  disposer.add(() => surface.destroy());

  function fit(): void {
    if (surface.width < 2) return;
    fitCam();
    render();
  }
  /** The camera that shows the whole figure, without painting. */
  function fitCam(): void {
    const pad = Math.max(36, Math.min(surface.width, surface.height) * 0.08);
    cam = fitCamera(boundsOf(options.fitPoints()), surface.width, surface.height, pad);
    fitted = true;
    fittedType = typeOf(figureTheme.current());
  }

  /** A handle moved by the keys, to be kept in view at the next paint (-1: none). */
  let following = -1;
  /** The view follows handle `i` out of it: a fitted view refits, another one pans. */
  function follow(i: number): void {
    const hd = options.handles()[i];
    if (!hd || !cam) return;
    const [x, y] = worldToScreen(cam, hd.position[0], hd.position[1]);
    const m = DRAG_MARGIN;
    const dx = x < m ? m - x : x > cam.width - m ? cam.width - m - x : 0;
    const dy = y < m ? m - y : y > cam.height - m ? cam.height - m - y : 0;
    if ((dx === 0 && dy === 0) || !Number.isFinite(dx) || !Number.isFinite(dy)) return;
    if (fitted) fitCam();
    else cam = panBy(cam, dx, dy);
  }

  /** Whether every handle is on the canvas, at least `margin` px inside its edges. */
  function handlesInView(margin: number): boolean {
    if (!cam) return true;
    const c = cam;
    return options.handles().every((hd) => {
      const [x, y] = worldToScreen(c, hd.position[0], hd.position[1]);
      return x >= margin && y >= margin && x <= c.width - margin && y <= c.height - margin;
    });
  }

  // What each button was last given, so a render writes only what changed; a button whose
  // handle object and camera are the ones it was last given needs nothing at all.
  const shown: {
    color: string;
    transform: string;
    label: string;
    name: string;
    handle?: PlaneHandle;
    cam?: Camera;
  }[] = [];

  function syncButtons(handles: readonly PlaneHandle[]): void {
    while (buttons.length > handles.length) {
      buttons.pop()?.remove();
      shown.pop();
    }
    while (buttons.length < handles.length) {
      const b = h('button', {
        type: 'button',
        class: 'handle',
        'aria-roledescription': 'movable point',
      });
      attach(b);
      handleLayer.append(b);
      buttons.push(b);
      shown.push({ color: '', transform: '', label: '', name: '' });
    }
    handles.forEach((hd, i) => {
      const b = buttons[i]!;
      const was = shown[i]!;
      if (was.handle === hd && was.cam === cam) return;
      was.handle = hd;
      was.cam = cam;
      if (was.label !== hd.label) b.dataset.handle = was.label = hd.label;
      if (was.color !== hd.color) b.style.setProperty('--handle-color', (was.color = hd.color));
      const name = hd.description ?? `${hd.label} at ${formatPoint(hd.position)}`;
      if (was.name !== name) b.setAttribute('aria-label', (was.name = name));
      if (cam) {
        const [x, y] = worldToScreen(cam, hd.position[0], hd.position[1]);
        const ok = Number.isFinite(x) && Number.isFinite(y);
        const transform = `translate(${ok ? x : -9999}px, ${ok ? y : -9999}px)`;
        if (was.transform !== transform) b.style.transform = was.transform = transform;
      }
    });
  }

  function drawTo(pen: Pen, width: number, height: number): void {
    paint(pen, width, height, options.handles());
  }
  const caption = options.caption;
  registerFigurePart(canvas, {
    size: () => ({ width: surface.width, height: surface.height }),
    draw: (pen) => drawTo(pen, surface.width, surface.height),
    caption: caption === undefined ? undefined : () => caption,
  });

  // The grid changes with the camera, the size and the theme only: while a point is dragged
  // it is copied from a bitmap drawn once, instead of stroking and labelling every line again.
  // A grid painted only once (a figure opened and looked at) is drawn straight on screen: the
  // bitmap, as large as the canvas, is made when the same grid is painted a second time.
  let gridBitmap: OffscreenCanvas | undefined;
  let gridKey = '';
  let lastGridKey = '';
  function drawGridOnScreen(pen: CanvasRenderingContext2D, c: Camera, th: Theme): void {
    const dpr = surface.dpr;
    // An OffscreenCanvas is no DOM node, so a figure holds no detached element for it.
    if (typeof OffscreenCanvas === 'undefined' || canvas.width === 0 || canvas.height === 0) {
      drawGrid(pen, c, th);
      return;
    }
    const key = [
      c.scale,
      c.centerX,
      c.centerY,
      c.width,
      c.height,
      dpr,
      canvas.width,
      canvas.height,
      th.background,
      th.gridMinor,
      th.gridMajor,
      th.axis,
      th.label,
      th.fontSize,
      th.fontFamily,
      th.strokeScale,
    ].join(' ');
    if (key !== gridKey || !gridBitmap) {
      if (key !== lastGridKey) {
        lastGridKey = key;
        drawGrid(pen, c, th);
        return;
      }
      gridBitmap ??= new OffscreenCanvas(canvas.width, canvas.height);
      // Resized only when the canvas was (drawGrid paints every pixel, so no clear is needed).
      if (gridBitmap.width !== canvas.width) gridBitmap.width = canvas.width;
      if (gridBitmap.height !== canvas.height) gridBitmap.height = canvas.height;
      const g = gridBitmap.getContext('2d');
      if (!g) {
        drawGrid(pen, c, th);
        return;
      }
      g.setTransform(dpr, 0, 0, dpr, 0, 0);
      drawGrid(g as unknown as Pen, c, th);
      gridKey = key;
    }
    pen.save();
    pen.setTransform(1, 0, 0, 1, 0, 0);
    pen.drawImage(gridBitmap, 0, 0);
    pen.restore();
  }
  disposer.add(() => {
    // Let the bitmap's pixels go with the figure.
    if (gridBitmap) gridBitmap.width = gridBitmap.height = 0;
    gridBitmap = undefined;
  });

  function paint(
    pen: Pen,
    width: number,
    height: number,
    handles: readonly PlaneHandle[],
    screen?: CanvasRenderingContext2D,
  ): void {
    const c = cam
      ? resizeCamera(cam, width, height)
      : fitCamera(boundsOf(options.fitPoints()), width, height);
    const th = figureTheme.current();
    // The stroke scale in use, for tests and for authors checking the projector setting.
    const scale = String(th.strokeScale);
    if (canvas.dataset.strokeScale !== scale) canvas.dataset.strokeScale = scale;
    if (options.grid !== false) {
      if (screen) drawGridOnScreen(screen, c, th);
      else drawGrid(pen, c, th);
    } else {
      pen.fillStyle = th.background;
      pen.fillRect(0, 0, width, height);
    }
    options.draw(pen, c, th);
    const k = th.strokeScale;
    // Past a few dozen points, names would only clutter: label the one in hand.
    const labelAll = handles.length <= LABEL_LIMIT;
    // Names keep off the axis names (and inside the canvas): handleLabel.
    const avoid = options.grid !== false ? axisNameBoxes(c, th) : [];
    if (!labelAll) {
      paintMany(pen, c, th, handles, width, height, avoid);
      return;
    }
    handles.forEach((hd, i) => {
      const at = worldToScreen(c, hd.position[0], hd.position[1]);
      drawHandle(pen, at, {
        color: hd.color,
        ring: th.handleRing,
        radius: (hd.shape === 'tangent' ? 6 : 7) * Math.sqrt(k),
        shape: hd.shape ?? 'point',
        emphasis: i === active ? 'active' : i === hovered ? 'hover' : 'none',
      });
      if (!labelAll && i !== active && i !== hovered) return;
      drawHandleLabel(pen, c, th, { text: hd.label, color: hd.color }, at, avoid);
    });
  }

  // Screen points of the handles drawn together, grouped by colour and shape; reused.
  let batch = new Float64Array(0);

  /**
   * Many handles: those on the canvas in batches of one style (one path each), then the one
   * hovered or in hand on top, emphasised and labelled.
   */
  function paintMany(
    pen: Pen,
    c: Camera,
    th: Theme,
    handles: readonly PlaneHandle[],
    width: number,
    height: number,
    avoid: readonly Box[],
  ): void {
    const k = th.strokeScale;
    const radius = (hd: PlaneHandle): number => (hd.shape === 'tangent' ? 6 : 7) * Math.sqrt(k);
    const margin = 16 * k;
    const groups = new Map<string, number[]>();
    handles.forEach((hd, i) => {
      if (i === active || i === hovered) return;
      const [x, y] = worldToScreen(c, hd.position[0], hd.position[1]);
      if (!(x > -margin && x < width + margin && y > -margin && y < height + margin)) return;
      const key = `${hd.shape ?? 'point'} ${hd.color}`;
      let group = groups.get(key);
      if (!group) groups.set(key, (group = []));
      group.push(i);
    });
    for (const group of groups.values()) {
      const first = handles[group[0]!]!;
      if (batch.length < 2 * group.length) batch = new Float64Array(4 * group.length);
      group.forEach((i, j) => {
        const hd = handles[i]!;
        const [x, y] = worldToScreen(c, hd.position[0], hd.position[1]);
        batch[2 * j] = x;
        batch[2 * j + 1] = y;
      });
      drawHandles(pen, batch, group.length, {
        color: first.color,
        ring: th.handleRing,
        radius: radius(first),
        shape: first.shape ?? 'point',
      });
    }
    for (const i of new Set([hovered, active])) {
      const hd = handles[i];
      if (!hd) continue;
      const at = worldToScreen(c, hd.position[0], hd.position[1]);
      drawHandle(pen, at, {
        color: hd.color,
        ring: th.handleRing,
        radius: radius(hd),
        shape: hd.shape ?? 'point',
        emphasis: i === active ? 'active' : 'hover',
      });
      drawHandleLabel(pen, c, th, { text: hd.label, color: hd.color }, at, avoid);
    }
  }

  function render(): void {
    if (!cam) return;
    if (following !== -1) {
      follow(following);
      following = -1;
    }
    const pen = surface.begin();
    pen.clearRect(0, 0, surface.width, surface.height);
    const handles = options.handles();
    paint(pen, surface.width, surface.height, handles, pen);
    syncButtons(handles);
    // A point in hand is described when it is let go, not while it moves.
    if (active !== -1) window.clearTimeout(describeTimer);
    else if (released || description.textContent === '') describeNow();
    else describeAfter(DESCRIBE_PAUSE_MS);
    released = false;
  }

  let frame = 0;
  const requestRender = (): void => {
    if (!frame) frame = requestAnimationFrame(() => ((frame = 0), render()));
  };
  disposer.add(() => cancelAnimationFrame(frame));
  // Larger type or thicker strokes (projector mode) need more room: a fitted view refits in the
  // frame, and again when the canvas reports the size the new type gave it (in that frame, if
  // any). A frame later the size is the new type's, whether or not it changed.
  let refitFrame = 0;
  disposer.add(
    figureTheme.onChange(() => {
      if (!fitted || holding() || typeOf(figureTheme.current()) === fittedType) {
        requestRender();
        return;
      }
      cancelAnimationFrame(refitFrame);
      refitFrame = requestAnimationFrame(() => {
        if (fitted && !holding()) fit();
        else render();
        refitFrame = requestAnimationFrame(() => {
          refitFrame = 0;
          sizedFor = outerKey();
        });
      });
    }),
  );
  disposer.add(() => cancelAnimationFrame(refitFrame));

  let announceTimer = 0;
  function announce(index: number): void {
    // After the frame, so the message reads the new numbers.
    window.clearTimeout(announceTimer);
    announceTimer = window.setTimeout(() => {
      const hd = options.handles()[index];
      if (!hd) return;
      live.textContent =
        options.announce?.(index) ?? `${hd.label} moved to ${formatPoint(hd.position)}`;
    }, 60);
  }
  disposer.add(() => window.clearTimeout(announceTimer));

  let describeTimer = 0;
  /** A point was let go: the next frame describes the figure at once. */
  let released = false;
  function describeNow(): void {
    describeTimer = 0;
    const handles = options.handles();
    const text =
      options.describe?.() ??
      (handles.length <= LABEL_LIMIT
        ? handles.map((hd) => `${hd.label} at ${formatPoint(hd.position)}`).join(', ') + '.'
        : `${handles.length} points.`);
    // Unchanged words are not said again (a pan or a zoom changes no number).
    if (description.textContent !== text) description.textContent = text;
  }
  /** Rewrites the text alternative after `ms` without another change. */
  function describeAfter(ms: number): void {
    window.clearTimeout(describeTimer);
    describeTimer = window.setTimeout(describeNow, ms);
  }
  disposer.add(() => window.clearTimeout(describeTimer));

  function attach(button: HTMLButtonElement): void {
    let pointerId = -1;
    /** From the pointer to the handle's centre, in CSS px (where it was grabbed). */
    let grab: Vec2 = [0, 0];
    let undo: (() => void) | void;
    let left = 0;
    let top = 0;
    /** Where the handle may go, in the plane's px: the part of the canvas on screen. */
    let reach: Reach = [0, 0, 0, 0];
    /**
     * The "Fit view" chip, half a handle larger on every side (and a label's height more below
     * it): no place to leave a point.
     */
    let chip: Reach | undefined;
    const index = (): number => buttons.indexOf(button);
    const readLayout = (): void => {
      const rect = element.getBoundingClientRect();
      left = rect.left;
      top = rect.top;
      reach = reachOf(rect);
      const fit = fitButton.getBoundingClientRect();
      const m = button.offsetWidth / 2;
      chip =
        fit.width > 0
          ? [fit.left - left - m, fit.top - top - m, fit.right - left + m, fit.bottom - top + 2 * m]
          : undefined;
      layoutStale = false;
    };

    const end = (): void => {
      if (pointerId === -1) return;
      if (button.hasPointerCapture(pointerId)) button.releasePointerCapture(pointerId);
      pointerId = -1;
      endDrag = undefined;
      active = -1;
      undo = undefined;
      button.classList.remove('dragging');
      requestRender();
      announce(index());
      released = true;
      // The whole drag is one step of the scene's undo history.
      emitGesture(button, 'end', button.dataset.handle ?? '');
    };

    button.addEventListener('pointerdown', (e) => {
      if (!cam || e.button !== 0 || pointerId !== -1) return;
      e.preventDefault();
      button.focus({ preventScroll: true });
      pointerId = e.pointerId;
      button.setPointerCapture(e.pointerId);
      // Layout is read once per drag, never on a move (again only if the page moved under it).
      readLayout();
      endDrag = end;
      const hd = options.handles()[index()];
      const at = hd ? worldToScreen(cam, hd.position[0], hd.position[1]) : undefined;
      const x = e.clientX - left;
      const y = e.clientY - top;
      grab =
        at && Number.isFinite(at[0]) && Number.isFinite(at[1]) ? [at[0] - x, at[1] - y] : [0, 0];
      undo = options.beginDrag?.(index());
      emitGesture(button, 'begin', hd?.label ?? '');
      active = index();
      button.classList.add('dragging');
      requestRender();
    });
    button.addEventListener('pointermove', (e) => {
      if (e.pointerId !== pointerId || !cam) return;
      if (layoutStale) readLayout();
      // The handle stays on the visible canvas, however far the pointer goes: a point let go
      // past the edge (or above the page's top) would be out of reach until "Fit view".
      const [x0, y0, x1, y1] = reach;
      let x = Math.min(x1, Math.max(x0, e.clientX - left + grab[0]));
      let y = Math.min(y1, Math.max(y0, e.clientY - top + grab[1]));
      // Pushed into the corner, it stops beside the chip or under it, where it can be picked up.
      if (chip && x > chip[0] && x < chip[2] && y > chip[1] && y < chip[3]) {
        if (x - chip[0] < chip[3] - y) x = chip[0];
        else y = chip[3];
      }
      const at = screenToWorld(cam, x, y);
      const q = gridSpacing(cam.scale, figureTheme.current()) / 100;
      options.moveHandle(index(), [roundTo(at[0], q), roundTo(at[1], q)]);
    });
    button.addEventListener('pointerup', (e) => e.pointerId === pointerId && end());
    button.addEventListener('pointercancel', (e) => e.pointerId === pointerId && end());
    button.addEventListener('lostpointercapture', (e) => e.pointerId === pointerId && end());
    button.addEventListener('pointerenter', () => ((hovered = index()), requestRender()));
    button.addEventListener('pointerleave', () => ((hovered = -1), requestRender()));
    button.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') {
        if (pointerId !== -1) {
          // Put back first: the drag then ends having changed nothing, and makes no step.
          undo?.();
          end();
        }
        button.blur();
        return;
      }
      const dir: Record<string, Vec2> = {
        ArrowLeft: [-1, 0],
        ArrowRight: [1, 0],
        ArrowUp: [0, 1],
        ArrowDown: [0, -1],
      };
      const d = dir[e.key];
      if (!d || !cam) return;
      e.preventDefault();
      const step =
        (gridSpacing(cam.scale, figureTheme.current()) / 10) *
        (e.shiftKey ? 10 : e.altKey ? 0.1 : 1);
      const hd = options.handles()[index()];
      if (!hd) return;
      const q = step / 10;
      // Only the axis of the key is rounded: a Shift step must not snap the other one.
      const [x, y] = hd.position;
      // Before the move: a run of presses on one handle is one step of the undo history.
      emitGesture(button, 'step', hd.label);
      options.moveHandle(index(), [
        d[0] ? roundTo(x + d[0] * step, q) : x,
        d[1] ? roundTo(y + d[1] * step, q) : y,
      ]);
      // A point walked off the canvas with the keys is followed, never lost (at the paint
      // the move brings).
      following = index();
      announce(index());
    });
    button.addEventListener('focus', () => ((hovered = index()), requestRender()));
    button.addEventListener('blur', () => {
      end();
      if (hovered === index()) hovered = -1;
      requestRender();
    });
  }

  // A drag whose release may never come here: the window lost focus (the release lands in
  // another window) or the tab was hidden. The point stays where it was; nothing follows the
  // cursor afterwards. A page that scrolls or resizes mid-drag only moves the plane under it.
  disposer.listen(window, 'blur', () => endDrag?.());
  disposer.listen(document, 'visibilitychange', () => {
    if (document.visibilityState === 'hidden') endDrag?.();
  });
  const restale = (): void => {
    if (endDrag) layoutStale = true;
  };
  disposer.listen(window, 'resize', restale);
  disposer.listen(window, 'scroll', restale, { capture: true, passive: true });

  // Background: drag to pan, wheel or pinch to zoom, double-click to fit.
  const pointers = new Map<number, Vec2>();
  let pinch = 0;
  disposer.listen(canvas, 'pointerdown', (e) => {
    const ev = e as PointerEvent;
    if (!cam) return;
    canvas.setPointerCapture(ev.pointerId);
    pointers.set(ev.pointerId, [ev.clientX, ev.clientY]);
    if (pointers.size === 2) {
      const [a, b] = [...pointers.values()] as [Vec2, Vec2];
      pinch = Math.hypot(a[0] - b[0], a[1] - b[1]);
    }
    canvas.classList.add('panning');
  });
  disposer.listen(canvas, 'pointermove', (e) => {
    const ev = e as PointerEvent;
    const last = pointers.get(ev.pointerId);
    if (!last || !cam) return;
    const now: Vec2 = [ev.clientX, ev.clientY];
    pointers.set(ev.pointerId, now);
    fitted = false;
    if (pointers.size === 1) {
      cam = panBy(cam, now[0] - last[0], now[1] - last[1]);
    } else if (pointers.size === 2) {
      const [a, b] = [...pointers.values()] as [Vec2, Vec2];
      const dist = Math.hypot(a[0] - b[0], a[1] - b[1]);
      const rect = element.getBoundingClientRect();
      if (pinch > 0 && dist > 0)
        cam = zoomAt(
          cam,
          (a[0] + b[0]) / 2 - rect.left,
          (a[1] + b[1]) / 2 - rect.top,
          dist / pinch,
        );
      pinch = dist;
    }
    requestRender();
  });
  const release = (e: Event): void => {
    pointers.delete((e as PointerEvent).pointerId);
    if (pointers.size < 2) pinch = 0;
    if (pointers.size === 0) canvas.classList.remove('panning');
  };
  disposer.listen(canvas, 'pointerup', release);
  disposer.listen(canvas, 'pointercancel', release);
  disposer.listen(canvas, 'lostpointercapture', release);
  disposer.listen(
    canvas,
    'wheel',
    (e) => {
      const ev = e as WheelEvent;
      if (!cam) return;
      ev.preventDefault();
      const rect = element.getBoundingClientRect();
      const factor = Math.exp(-ev.deltaY * (ev.deltaMode === 1 ? 0.05 : 0.0015));
      cam = zoomAt(cam, ev.clientX - rect.left, ev.clientY - rect.top, factor);
      fitted = false;
      requestRender();
    },
    { passive: false },
  );
  disposer.listen(canvas, 'dblclick', () => fit());
  disposer.listen(fitButton, 'click', () => fit());

  return {
    element,
    live,
    description,
    render,
    requestRender,
    fit,
    keepInView() {
      if (!handlesInView(IN_VIEW_MARGIN)) fit();
      else render();
    },
    camera: () => cam,
    drawTo,
    destroy() {
      endDrag?.();
      disposer.dispose();
      element.remove();
    },
  };
}
