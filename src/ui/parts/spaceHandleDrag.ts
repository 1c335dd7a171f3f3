/**
 * A handle in hand in the 3D view: grabbed on a canvas, moved with the pointer (spaceMoves.ts
 * dragTo: across the 3D view, up and down with Shift or the height switch, in a draughtsman's
 * view's plane), let go, or put back with Escape. The whole drag is one step of the undo history.
 */
import type { SpaceViewId } from './spaceMoves';
import type { DragAnchor, DragMode } from './spaceMoves';
import { dragAnchor, dragQuantum, dragTo } from './spaceMoves';
import type { SpaceInputContext } from './spaceViewInput';
import type { Stage } from './spaceStage';
import { emitGesture } from '../kit/undo';

interface Held {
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

export interface HandleDrag {
  /** The handle in hand and its view, if any. */
  held():
    | {
        readonly index: number;
        readonly view: SpaceViewId;
        readonly pointerId: number;
        readonly button: HTMLButtonElement;
      }
    | undefined;
  begin(s: Stage, index: number, e: PointerEvent, at: [number, number]): void;
  move(e: PointerEvent): void;
  /** Lets go, the point where it is. */
  end(): void;
  /** Puts the point back where the drag began, then lets go (no step of the history). */
  cancel(): void;
}

/** Inside the canvas, a little in: a point let go past the edge would be out of reach (px). */
const EDGE = 12;

export function createHandleDrag(ctx: SpaceInputContext): HandleDrag {
  let held: Held | undefined;
  const modeOf = (s: Stage, e: { shiftKey: boolean }): DragMode =>
    s.id === 'main' && e.shiftKey !== ctx.heightMode() ? 'height' : 'plane';

  function end(): void {
    const d = held;
    if (!d) return;
    held = undefined;
    if (d.stage.canvas.hasPointerCapture(d.pointerId))
      d.stage.canvas.releasePointerCapture(d.pointerId);
    d.stage.canvas.classList.remove('dragging');
    ctx.released();
    ctx.requestRender();
    ctx.announce(d.index);
    emitGesture(d.button, 'end', d.button.dataset.handle ?? '');
  }

  return {
    held: () =>
      held && {
        index: held.index,
        view: held.stage.id,
        pointerId: held.pointerId,
        button: held.button,
      },
    begin(s, index, e, at) {
      const cam = ctx.cameraOf(s);
      const hd = ctx.options.handles()[index];
      const button = s.buttons[index];
      if (!cam || !hd || !button) return;
      button.focus({ preventScroll: true });
      // The canvas's place is read once a drag, never on a move.
      const r = s.canvas.getBoundingClientRect();
      held = {
        stage: s,
        index,
        pointerId: e.pointerId,
        button,
        undo: ctx.options.beginDrag?.(index),
        left: r.left,
        top: r.top,
        anchor: dragAnchor(cam, hd.position, at),
        mode: modeOf(s, e),
        quantum: dragQuantum(cam, hd.position, ctx.theme.current()),
      };
      emitGesture(button, 'begin', hd.label);
      s.canvas.classList.add('dragging');
      ctx.requestRender();
    },
    move(e) {
      const d = held;
      if (!d || e.pointerId !== d.pointerId) return;
      const cam = ctx.cameraOf(d.stage);
      if (!cam) return;
      const at: [number, number] = [
        Math.min(cam.width - EDGE, Math.max(EDGE, e.clientX - d.left)),
        Math.min(cam.height - EDGE, Math.max(EDGE, e.clientY - d.top)),
      ];
      const mode = modeOf(d.stage, e);
      if (mode !== d.mode) {
        // Shift pressed or let go mid-drag: the new way of moving starts from where the point is.
        const now = ctx.options.handles()[d.index]?.position ?? d.anchor.world;
        d.anchor = dragAnchor(cam, now, at);
        d.mode = mode;
      }
      ctx.options.moveHandle(d.index, dragTo(cam, d.stage.id, d.mode, d.anchor, at, d.quantum));
    },
    end,
    cancel() {
      if (!held) return;
      held.undo?.();
      end();
    },
  };
}
