/**
 * What a handle's button does: a drag with pointer capture, clamped to the visible canvas
 * (gestureMath.ts), that is one step of the undo history; the arrow keys; Escape, which puts a
 * dragged point back; hover and focus, which emphasise it. A drag whose release may never come
 * (the window lost focus, the tab was hidden) ends where the point is.
 */
import type { Vec2 } from '../../../math';
import { worldToScreen } from '../../../render/camera';
import { gridSpacing } from '../../../render/drawGrid';
import type { Disposer } from '../../kit/dom';
import type { FigureTheme } from '../../kit/figureTheme';
import { emitGesture } from '../../kit/undo';
import type { Reach } from './gestureMath';
import {
  chipZone,
  clampDrag,
  dragPoint,
  grabOffset,
  isArrowKey,
  keyMove,
  reachOf,
} from './gestureMath';
import type { HandleFocus, PlaneOptions } from './types';
import type { PlaneView } from './view';
import type { PlaneWords } from './words';

/** The drag in progress, if any, as the page's faults see it. */
export interface DragSession {
  /** Ends the drag in progress, keeping the point where it is (faults: blur, hidden tab). */
  end?: () => void;
  /** The plane's place on the page changed since the drag read it (resize, scroll, new ratio). */
  layoutStale: boolean;
}

/** What a handle's gestures share with the rest of its plane. */
export interface HandleContext {
  readonly options: Pick<PlaneOptions, 'handles' | 'moveHandle' | 'beginDrag'>;
  readonly theme: FigureTheme;
  /** The plane's stage, whose corner the drag measures from. */
  readonly element: HTMLElement;
  readonly fitButton: HTMLElement;
  readonly view: PlaneView;
  readonly focus: HandleFocus;
  readonly session: DragSession;
  readonly words: PlaneWords;
  requestRender(): void;
}

/**
 * The session of a plane's drags. A drag whose release may never come here ends: the window
 * lost focus (the release lands in another window) or the tab was hidden. The point stays where
 * it was; nothing follows the cursor afterwards. A page that scrolls or resizes mid-drag only
 * moves the plane under it.
 */
export function createDragSession(disposer: Disposer): DragSession {
  const session: DragSession = { layoutStale: false };
  disposer.listen(window, 'blur', () => session.end?.());
  disposer.listen(document, 'visibilitychange', () => {
    if (document.visibilityState === 'hidden') session.end?.();
  });
  const restale = (): void => {
    if (session.end) session.layoutStale = true;
  };
  disposer.listen(window, 'resize', restale);
  disposer.listen(window, 'scroll', restale, { capture: true, passive: true });
  return session;
}

/** A drag of one handle's button. */
interface HandleDrag {
  /** Escape: puts the point back first, so the drag ends having changed nothing. */
  cancel(): void;
  /** Ends the drag, if one is in progress, keeping the point where it is. */
  end(): void;
}

/** Gives `button`, standing for handle `index()`, its gestures. */
export function attachHandle(
  button: HTMLButtonElement,
  index: () => number,
  ctx: HandleContext,
): void {
  const drag = attachDrag(button, index, ctx);
  button.addEventListener('keydown', (e) => onKey(e, button, index(), ctx, drag));
  const hover = (i: number): void => {
    ctx.focus.hovered = i;
    ctx.requestRender();
  };
  button.addEventListener('pointerenter', () => hover(index()));
  button.addEventListener('pointerleave', () => hover(-1));
  button.addEventListener('focus', () => hover(index()));
  button.addEventListener('blur', () => {
    drag.end();
    if (ctx.focus.hovered === index()) ctx.focus.hovered = -1;
    ctx.requestRender();
  });
}

/** The arrow keys move the handle a tenth of a grid step; Escape cancels a drag and lets go. */
function onKey(
  e: KeyboardEvent,
  button: HTMLButtonElement,
  i: number,
  ctx: HandleContext,
  drag: HandleDrag,
): void {
  if (e.key === 'Escape') {
    drag.cancel();
    button.blur();
    return;
  }
  const cam = ctx.view.camera();
  if (!isArrowKey(e.key) || !cam) return;
  e.preventDefault();
  const hd = ctx.options.handles()[i];
  if (!hd) return;
  // Before the move: a run of presses on one handle is one step of the undo history.
  emitGesture(button, 'step', hd.label);
  const spacing = gridSpacing(cam.scale, ctx.theme.current());
  ctx.options.moveHandle(i, keyMove(e.key, e, hd.position, spacing)!);
  // A point walked off the canvas with the keys is followed, never lost (at the paint the move
  // brings).
  ctx.view.follow(i);
  ctx.words.announce(i);
}

/** Where a drag measures from, read once per drag (again only if the page moved under it). */
interface DragLayout {
  /** The plane's corner in the viewport. */
  origin: Vec2;
  /** Where the handle may go, in the plane's px: the part of the canvas on screen. */
  reach: Reach;
  /** The "Fit view" chip, grown by half a handle: no place to leave a point. */
  chip?: Reach;
}

function readLayout(button: HTMLButtonElement, ctx: HandleContext): DragLayout {
  const rect = ctx.element.getBoundingClientRect();
  const doc = document.documentElement;
  const origin: Vec2 = [rect.left, rect.top];
  const chip = chipZone(ctx.fitButton.getBoundingClientRect(), origin, button.offsetWidth / 2);
  ctx.session.layoutStale = false;
  return { origin, reach: reachOf(rect, doc.clientWidth, doc.clientHeight), chip };
}

/** Pointer Events on the button: capture on press, the point follows, one undo step a drag. */
function attachDrag(
  button: HTMLButtonElement,
  index: () => number,
  ctx: HandleContext,
): HandleDrag {
  const { options, focus, session } = ctx;
  let pointerId = -1;
  /** From the pointer to the handle's centre, in CSS px (where it was grabbed). */
  let grab: Vec2 = [0, 0];
  let undo: (() => void) | void;
  let layout: DragLayout = { origin: [0, 0], reach: [0, 0, 0, 0] };

  const end = (): void => {
    if (pointerId === -1) return;
    if (button.hasPointerCapture(pointerId)) button.releasePointerCapture(pointerId);
    pointerId = -1;
    session.end = undefined;
    focus.active = -1;
    undo = undefined;
    button.classList.remove('dragging');
    ctx.requestRender();
    ctx.words.announce(index());
    ctx.words.released();
    // The whole drag is one step of the scene's undo history.
    emitGesture(button, 'end', button.dataset.handle ?? '');
  };

  button.addEventListener('pointerdown', (e) => {
    const cam = ctx.view.camera();
    if (!cam || e.button !== 0 || pointerId !== -1) return;
    e.preventDefault();
    button.focus({ preventScroll: true });
    pointerId = e.pointerId;
    button.setPointerCapture(e.pointerId);
    layout = readLayout(button, ctx);
    session.end = end;
    const hd = options.handles()[index()];
    const at = hd ? worldToScreen(cam, hd.position[0], hd.position[1]) : undefined;
    grab = grabOffset(at, e.clientX - layout.origin[0], e.clientY - layout.origin[1]);
    undo = options.beginDrag?.(index());
    emitGesture(button, 'begin', hd?.label ?? '');
    focus.active = index();
    button.classList.add('dragging');
    ctx.requestRender();
  });
  button.addEventListener('pointermove', (e) => {
    const cam = ctx.view.camera();
    if (e.pointerId !== pointerId || !cam) return;
    if (session.layoutStale) layout = readLayout(button, ctx);
    const { origin, reach, chip } = layout;
    const [x, y] = clampDrag(
      e.clientX - origin[0] + grab[0],
      e.clientY - origin[1] + grab[1],
      reach,
      chip,
    );
    const spacing = gridSpacing(cam.scale, ctx.theme.current());
    options.moveHandle(index(), dragPoint(cam, x, y, spacing));
  });
  const release = (e: PointerEvent): void => {
    if (e.pointerId === pointerId) end();
  };
  button.addEventListener('pointerup', release);
  button.addEventListener('pointercancel', release);
  button.addEventListener('lostpointercapture', release);

  return {
    cancel() {
      if (pointerId === -1) return;
      // Put back first: the drag then ends having changed nothing, and makes no step.
      undo?.();
      end();
    },
    end,
  };
}
