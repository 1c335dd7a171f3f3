/**
 * The 3D view's input: pointers (mouse, touch and pen alike, through Pointer Events with
 * capture) and keys. What each gesture does to a point or a camera is spaceMoves.ts.
 *
 * - Pressing a canvas picks the handle under the pointer — of those drawn there, the nearest to
 *   the viewer, as it is drawn on top (camera3d pickNearest) — and drags it; in the 3D view Shift
 *   (or the bar's "Drag: height" switch) moves it up and down. Elsewhere the press turns the 3D
 *   view (Shift-drag or two fingers: pan) or pans a draughtsman's view; wheel and pinch zoom;
 *   a double click fits.
 * - Each handle is also a button (focusable in the 3D view; a draughtsman's view's are reached by
 *   grabbing them): arrows and Page Up / Page Down move it (Shift larger, Alt finer steps),
 *   Escape puts a dragged point back and lets go. The focused 3D view turns with the arrows.
 */
import type { OrbitCamera } from '../../render/camera3d';
import { pickNearest } from '../../render/camera3d';
import { markRadius } from '../../render/space';
import { Disposer, h } from '../kit/dom';
import type { FigureTheme } from '../kit/figureTheme';
import { emitGesture } from '../kit/undo';
import type { BackgroundGesture } from './spaceBackground';
import { backgroundDown, backgroundMove, backgroundUp, zoomAt } from './spaceBackground';
import type { HandleDrag } from './spaceHandleDrag';
import { createHandleDrag } from './spaceHandleDrag';
import type { SpaceViewId } from './spaceMoves';
import { keyMove, keyStep, orbitKey } from './spaceMoves';
import type { SpaceViewOptions, Stage } from './spaceStage';

export interface SpaceInputContext {
  readonly stages: readonly Stage[];
  readonly options: SpaceViewOptions;
  readonly theme: FigureTheme;
  cameraOf(s: Stage): OrbitCamera | undefined;
  heightMode(): boolean;
  /** The 3D view's camera after a turn, pan or zoom. */
  setMain(cam: OrbitCamera): void;
  /** A draughtsman's view's camera after a pan or zoom: its target and scale are all three's. */
  setOrtho(cam: OrbitCamera): void;
  fit(): void;
  reset(): void;
  requestRender(): void;
  announce(index: number): void;
  /** A point was let go: describe the figure at the next frame. */
  released(): void;
  /** A key moved a point: keep it in view. */
  followed(): void;
}

export interface SpaceInput {
  /** A point is in hand. */
  holding(): boolean;
  /** How handle i is emphasised in a view: in hand (every view), hovered or focused (its own). */
  emphasis(view: SpaceViewId): (index: number) => 'none' | 'hover' | 'active';
  createButton(s: Stage, index: number): HTMLButtonElement;
  destroy(): void;
}

/** How far from a handle a press still takes it (px): a touch is less precise than a mouse. */
const REACH = { touch: 26, other: 14 } as const;

/** A point in a view's canvas, CSS px. */
const local = (s: Stage, e: PointerEvent | WheelEvent): [number, number] => {
  const r = s.canvas.getBoundingClientRect();
  return [e.clientX - r.left, e.clientY - r.top];
};

/** The handle a press at `at` takes in view `s`: the nearest drawn there, or -1. */
function picked(ctx: SpaceInputContext, s: Stage, at: [number, number], e: PointerEvent): number {
  const reach = e.pointerType === 'touch' ? REACH.touch : REACH.other;
  return pickNearest(s.screen, at[0], at[1], reach, markRadius(ctx.theme.current()) + 2);
}

/** Hover and focus: which handle of which view is emphasised (besides the one in hand). */
interface Hover {
  at?: { view: SpaceViewId; index: number };
  set(view: SpaceViewId, index: number): void;
}

/** The pointer's listeners on one view's canvas. */
function listenStage(
  ctx: SpaceInputContext,
  disposer: Disposer,
  s: Stage,
  drag: HandleDrag,
  hover: Hover,
): void {
  const g: BackgroundGesture = { pointers: new Map(), pinch: 0 };
  // Where the canvas was when the view was taken: read once a turn, never on a move.
  let origin: [number, number] = [0, 0];
  const canvas = s.canvas;
  const apply = (cam: OrbitCamera): void =>
    s.id === 'main' ? ctx.setMain(cam) : ctx.setOrtho(cam);
  disposer.listen(canvas, 'pointerdown', (ev) => {
    const e = ev as PointerEvent;
    if (e.button !== 0 || drag.held()) return;
    e.preventDefault();
    const at = local(s, e);
    origin = [e.clientX - at[0], e.clientY - at[1]];
    const i = g.pointers.size === 0 ? picked(ctx, s, at, e) : -1;
    canvas.setPointerCapture(e.pointerId);
    if (i >= 0) return drag.begin(s, i, e, at);
    backgroundDown(g, e.pointerId, at);
    canvas.classList.add('turning');
  });
  disposer.listen(canvas, 'pointermove', (ev) => {
    const e = ev as PointerEvent;
    if (drag.held()) return drag.move(e);
    const cam = ctx.cameraOf(s);
    if (g.pointers.has(e.pointerId) && cam) {
      const at: [number, number] = [e.clientX - origin[0], e.clientY - origin[1]];
      const next = backgroundMove(s.id, cam, g, e.pointerId, at, e.shiftKey);
      if (next) apply(next);
    } else if (e.buttons === 0) {
      const i = picked(ctx, s, local(s, e), e);
      canvas.classList.toggle('over-handle', i >= 0);
      hover.set(s.id, i);
    }
  });
  const release = (ev: Event): void => {
    const e = ev as PointerEvent;
    if (drag.held()?.pointerId === e.pointerId) return drag.end();
    backgroundUp(g, e.pointerId);
    if (g.pointers.size === 0) canvas.classList.remove('turning');
  };
  for (const type of ['pointerup', 'pointercancel', 'lostpointercapture'])
    disposer.listen(canvas, type, release);
  disposer.listen(canvas, 'pointerleave', () => {
    canvas.classList.remove('over-handle');
    if (hover.at?.view === s.id && !drag.held()) hover.set(s.id, -1);
  });
  disposer.listen(
    canvas,
    'wheel',
    (ev) => {
      const e = ev as WheelEvent;
      const cam = ctx.cameraOf(s);
      if (!cam) return;
      e.preventDefault();
      const [x, y] = local(s, e);
      apply(zoomAt(s.id, cam, x, y, Math.exp(e.deltaY * (e.deltaMode === 1 ? 0.05 : 0.0015))));
    },
    { passive: false },
  );
  disposer.listen(canvas, 'dblclick', () => ctx.fit());
}

/** The focused 3D view's own keys: arrows turn it, + and − zoom, 0 resets (a handle's are its button's). */
function listenOrbitKeys(ctx: SpaceInputContext, disposer: Disposer, s: Stage): void {
  disposer.listen(s.element, 'keydown', (ev) => {
    const e = ev as KeyboardEvent;
    if (e.target !== s.element || e.ctrlKey || e.metaKey) return;
    const cam = ctx.cameraOf(s);
    const action = cam && orbitKey(cam, e);
    if (!action) return;
    e.preventDefault();
    if ('camera' in action) ctx.setMain(action.camera);
    else if ('reset' in action) ctx.reset();
    else ctx.fit();
  });
}

/** A handle's button: focus, and the keys that move it (Escape puts a dragged point back). */
function handleButton(
  ctx: SpaceInputContext,
  s: Stage,
  index: number,
  drag: HandleDrag,
  hover: Hover,
): HTMLButtonElement {
  const b = h('button', {
    type: 'button',
    class: 'handle space-handle',
    'aria-roledescription': 'movable point',
    // The draughtsman's views repeat the 3D view's points: one tab stop each is enough.
    tabindex: s.id === 'main' ? undefined : -1,
  });
  b.addEventListener('keydown', (e) => {
    if (e.key === 'Escape') {
      drag.cancel();
      b.blur();
      return;
    }
    const cam = ctx.cameraOf(s);
    const hd = ctx.options.handles()[index];
    if (!cam || !hd || e.ctrlKey || e.metaKey) return;
    const to = keyMove(cam, e, hd.position, keyStep(cam, hd.position, ctx.theme.current(), e));
    if (!to) return;
    // Handled here: neither the page nor the lecture navigation sees an arrow or Page key.
    e.preventDefault();
    // Before the move: a run of presses on one handle is one step of the undo history.
    emitGesture(b, 'step', hd.label);
    ctx.options.moveHandle(index, to);
    ctx.announce(index);
    requestAnimationFrame(() => ctx.followed());
  });
  b.addEventListener('focus', () => hover.set(s.id, index));
  b.addEventListener('blur', () => {
    if (drag.held()?.button === b) drag.end();
    if (hover.at?.view === s.id && hover.at.index === index) hover.set(s.id, -1);
  });
  return b;
}

export function attachSpaceInput(ctx: SpaceInputContext): SpaceInput {
  const disposer = new Disposer();
  const drag = createHandleDrag(ctx);
  const hover: Hover = {
    set(view, index) {
      const next = index >= 0 ? { view, index } : undefined;
      if (next?.view === this.at?.view && next?.index === this.at?.index) return;
      this.at = next;
      ctx.requestRender();
    },
  };
  for (const s of ctx.stages) {
    listenStage(ctx, disposer, s, drag, hover);
    if (s.id === 'main') listenOrbitKeys(ctx, disposer, s);
  }
  // A drag whose release may never come here: the window lost focus or the tab was hidden.
  disposer.listen(window, 'blur', () => drag.end());
  disposer.listen(document, 'visibilitychange', () => {
    if (document.visibilityState === 'hidden') drag.end();
  });
  return {
    holding: () => drag.held() !== undefined,
    emphasis: (view) => (i) => {
      if (drag.held()?.index === i) return 'active';
      return hover.at?.view === view && hover.at.index === i ? 'hover' : 'none';
    },
    createButton: (s, index) => handleButton(ctx, s, index, drag, hover),
    destroy: () => {
      drag.end();
      disposer.dispose();
    },
  };
}
