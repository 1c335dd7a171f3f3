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
import type { Vec3 } from '../../math';
import type { OrbitCamera } from '../../render/camera3d';
import { dollyBy, panBy3d, pickNearest, screenRay } from '../../render/camera3d';
import { markRadius } from '../../render/space';
import { Disposer, h } from '../kit/dom';
import type { FigureTheme } from '../kit/figureTheme';
import { emitGesture } from '../kit/undo';
import type { DragAnchor, DragMode, SpaceViewId } from './spaceMoves';
import {
  dragAnchor,
  dragQuantum,
  dragTo,
  keyMove,
  keyStep,
  orbitDrag,
  orbitKey,
} from './spaceMoves';
import type { SpaceViewOptions, Stage } from './spaceView';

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

interface HandleDrag {
  readonly stage: Stage;
  readonly index: number;
  readonly pointerId: number;
  readonly button: HTMLButtonElement;
  readonly undo: (() => void) | void;
  readonly left: number;
  readonly top: number;
  anchor: DragAnchor;
  mode: DragMode;
  quantum: number;
}

/** Pointers down on a canvas's background, and the pinch distance of two. */
interface BackgroundGesture {
  readonly pointers: Map<number, [number, number]>;
  pinch: number;
}

/** How far from a handle a press still takes it (px): a touch is less precise than a mouse. */
const REACH = { touch: 26, other: 14 } as const;

export function attachSpaceInput(ctx: SpaceInputContext): SpaceInput {
  const disposer = new Disposer();
  let drag: HandleDrag | undefined;
  let hovered: { view: SpaceViewId; index: number } | undefined;
  const backgrounds = new Map<Stage, BackgroundGesture>();

  const local = (s: Stage, e: PointerEvent | WheelEvent): [number, number] => {
    const r = s.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };

  function begin(s: Stage, index: number, e: PointerEvent, at: [number, number]): void {
    const cam = ctx.cameraOf(s);
    const hd = ctx.options.handles()[index];
    const button = s.buttons[index];
    if (!cam || !hd || !button) return;
    button.focus({ preventScroll: true });
    const r = s.canvas.getBoundingClientRect();
    const th = ctx.theme.current();
    drag = {
      stage: s,
      index,
      pointerId: e.pointerId,
      button,
      undo: ctx.options.beginDrag?.(index),
      left: r.left,
      top: r.top,
      anchor: dragAnchor(cam, hd.position, at),
      mode: modeOf(s, e),
      quantum: dragQuantum(cam, hd.position, th),
    };
    emitGesture(button, 'begin', hd.label);
    s.canvas.classList.add('dragging');
    ctx.requestRender();
  }

  const modeOf = (s: Stage, e: { shiftKey: boolean }): DragMode =>
    s.id === 'main' && e.shiftKey !== ctx.heightMode() ? 'height' : 'plane';

  function moveDrag(e: PointerEvent): void {
    if (!drag || e.pointerId !== drag.pointerId) return;
    const cam = ctx.cameraOf(drag.stage);
    if (!cam) return;
    // Inside the canvas, a little in: a point let go past the edge would be out of reach.
    const m = 12;
    const at: [number, number] = [
      Math.min(cam.width - m, Math.max(m, e.clientX - drag.left)),
      Math.min(cam.height - m, Math.max(m, e.clientY - drag.top)),
    ];
    const mode = modeOf(drag.stage, e);
    if (mode !== drag.mode) {
      // Shift pressed or let go mid-drag: the new way of moving starts from where the point is.
      const now = ctx.options.handles()[drag.index]?.position ?? drag.anchor.world;
      drag.anchor = dragAnchor(cam, now, at);
      drag.mode = mode;
    }
    const to = dragTo(cam, drag.stage.id, drag.mode, drag.anchor, at, drag.quantum);
    ctx.options.moveHandle(drag.index, to);
  }

  function end(): void {
    const d = drag;
    if (!d) return;
    drag = undefined;
    if (d.stage.canvas.hasPointerCapture(d.pointerId))
      d.stage.canvas.releasePointerCapture(d.pointerId);
    d.stage.canvas.classList.remove('dragging');
    ctx.released();
    ctx.requestRender();
    ctx.announce(d.index);
    // The whole drag is one step of the scene's undo history.
    emitGesture(d.button, 'end', d.button.dataset.handle ?? '');
  }

  function cancel(): void {
    if (!drag) return;
    // Put back first: the drag then ends having changed nothing, and makes no step.
    drag.undo?.();
    end();
  }

  /** A one-pointer drag of the background: turn (or pan) the 3D view, pan a draughtsman's view. */
  function moveBackground(s: Stage, e: PointerEvent, g: BackgroundGesture): void {
    const last = g.pointers.get(e.pointerId);
    const cam = ctx.cameraOf(s);
    if (!last || !cam) return;
    const now = local(s, e);
    const [dx, dy] = [now[0] - last[0], now[1] - last[1]];
    g.pointers.set(e.pointerId, now);
    if (g.pointers.size === 1) {
      if (s.id === 'main' && !e.shiftKey) ctx.setMain(orbitDrag(cam, dx, dy));
      else apply(s, panBy3d(cam, dx, dy));
      return;
    }
    if (g.pointers.size !== 2) return;
    const [a, b] = [...g.pointers.values()] as [[number, number], [number, number]];
    const dist = Math.hypot(a[0] - b[0], a[1] - b[1]);
    // Two fingers: the pair's move pans (each finger moves the midpoint by half its own move).
    let next = panBy3d(cam, dx / 2, dy / 2);
    if (g.pinch > 0 && dist > 0)
      next = zoomAt(s, next, (a[0] + b[0]) / 2, (a[1] + b[1]) / 2, g.pinch / dist);
    g.pinch = dist;
    apply(s, next);
  }

  const apply = (s: Stage, cam: OrbitCamera): void =>
    s.id === 'main' ? ctx.setMain(cam) : ctx.setOrtho(cam);

  /**
   * The camera zoomed by `factor` (> 1 away): the 3D view towards its target; a draughtsman's
   * view about the pointer, the point under it staying there.
   */
  function zoomAt(s: Stage, cam: OrbitCamera, x: number, y: number, factor: number): OrbitCamera {
    const next = dollyBy(cam, factor);
    if (s.id === 'main') return next;
    const before = screenRay(cam, x, y).origin;
    const after = screenRay(next, x, y).origin;
    const t = next.target;
    const shift: Vec3 = [before[0] - after[0], before[1] - after[1], before[2] - after[2]];
    return { ...next, target: [t[0] + shift[0], t[1] + shift[1], t[2] + shift[2]] };
  }

  function hover(s: Stage, e: PointerEvent): void {
    const at = local(s, e);
    const reach = e.pointerType === 'touch' ? REACH.touch : REACH.other;
    const i = pickNearest(s.screen, at[0], at[1], reach, markRadius(ctx.theme.current()) + 2);
    s.canvas.classList.toggle('over-handle', i >= 0);
    const next = i >= 0 ? { view: s.id, index: i } : undefined;
    if (next?.view !== hovered?.view || next?.index !== hovered?.index) {
      hovered = next;
      ctx.requestRender();
    }
  }

  for (const s of ctx.stages) {
    const g: BackgroundGesture = { pointers: new Map(), pinch: 0 };
    backgrounds.set(s, g);
    const canvas = s.canvas;
    disposer.listen(canvas, 'pointerdown', (ev) => {
      const e = ev as PointerEvent;
      if (e.button !== 0 || drag) return;
      e.preventDefault();
      const at = local(s, e);
      const reach = e.pointerType === 'touch' ? REACH.touch : REACH.other;
      const i =
        g.pointers.size === 0
          ? pickNearest(s.screen, at[0], at[1], reach, markRadius(ctx.theme.current()) + 2)
          : -1;
      canvas.setPointerCapture(e.pointerId);
      if (i >= 0) {
        begin(s, i, e, at);
        return;
      }
      g.pointers.set(e.pointerId, at);
      if (g.pointers.size === 2) {
        const [a, b] = [...g.pointers.values()] as [[number, number], [number, number]];
        g.pinch = Math.hypot(a[0] - b[0], a[1] - b[1]);
      }
      canvas.classList.add('turning');
    });
    disposer.listen(canvas, 'pointermove', (ev) => {
      const e = ev as PointerEvent;
      if (drag) return moveDrag(e);
      if (g.pointers.has(e.pointerId)) return moveBackground(s, e, g);
      if (e.buttons === 0) hover(s, e);
    });
    const release = (ev: Event): void => {
      const e = ev as PointerEvent;
      if (drag && e.pointerId === drag.pointerId) {
        end();
        return;
      }
      g.pointers.delete(e.pointerId);
      if (g.pointers.size < 2) g.pinch = 0;
      if (g.pointers.size === 0) canvas.classList.remove('turning');
    };
    disposer.listen(canvas, 'pointerup', release);
    disposer.listen(canvas, 'pointercancel', release);
    disposer.listen(canvas, 'lostpointercapture', release);
    disposer.listen(canvas, 'pointerleave', () => {
      if (hovered?.view === s.id && !drag) {
        hovered = undefined;
        canvas.classList.remove('over-handle');
        ctx.requestRender();
      }
    });
    disposer.listen(
      canvas,
      'wheel',
      (ev) => {
        const e = ev as WheelEvent;
        const cam = ctx.cameraOf(s);
        if (!cam) return;
        e.preventDefault();
        const factor = Math.exp(e.deltaY * (e.deltaMode === 1 ? 0.05 : 0.0015));
        const [x, y] = local(s, e);
        apply(s, zoomAt(s, cam, x, y, factor));
      },
      { passive: false },
    );
    disposer.listen(canvas, 'dblclick', () => ctx.fit());
    if (s.id === 'main') {
      disposer.listen(s.element, 'keydown', (ev) => {
        const e = ev as KeyboardEvent;
        // The view's own keys; a handle's keys are its button's.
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
  }

  // A drag whose release may never come here: the window lost focus or the tab was hidden.
  disposer.listen(window, 'blur', () => end());
  disposer.listen(document, 'visibilitychange', () => {
    if (document.visibilityState === 'hidden') end();
  });

  function createButton(s: Stage, index: number): HTMLButtonElement {
    const b = h('button', {
      type: 'button',
      class: 'handle space-handle',
      'aria-roledescription': 'movable point',
      // The draughtsman's views repeat the 3D view's points: one tab stop each is enough.
      tabindex: s.id === 'main' ? undefined : -1,
    });
    b.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') {
        cancel();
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
    b.addEventListener('focus', () => {
      hovered = { view: s.id, index };
      ctx.requestRender();
    });
    b.addEventListener('blur', () => {
      if (drag?.button === b) end();
      if (hovered?.view === s.id && hovered.index === index) hovered = undefined;
      ctx.requestRender();
    });
    return b;
  }

  return {
    holding: () => drag !== undefined,
    emphasis: (view) => (i) =>
      drag?.index === i
        ? 'active'
        : hovered?.view === view && hovered.index === i
          ? 'hover'
          : 'none',
    createButton,
    destroy: () => {
      end();
      disposer.dispose();
    },
  };
}
