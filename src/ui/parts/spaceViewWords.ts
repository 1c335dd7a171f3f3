/**
 * The 3D view in words: a polite live region after a move ("P2 moved to (1, 2, 3)"), and the
 * figure's text alternative — how it is seen, then the figure's own description — rewritten when
 * a point is let go or the hand rests, never on every frame of a drag.
 */
import type { OrbitCamera } from '../../render/camera3d';
import { Disposer } from '../kit/dom';
import { describeOrbit } from './spaceMoves';
import type { SpaceViewOptions } from './spaceStage';
import { fmtPoint3 } from './spaceStage';

/** Quiet time before the text alternative is rewritten (as the plane). */
const DESCRIBE_PAUSE_MS = 500;

export interface SpaceWords {
  announce(index: number): void;
  /** A point was let go: the next frame describes the figure at once. */
  released(): void;
  /** After a frame: describe now (let go, or never yet), later (a pause), or not while held. */
  rendered(holding: boolean): void;
  /** Describe after `ms` without another change. */
  later(ms: number): void;
  destroy(): void;
}

export function createSpaceWords(
  options: SpaceViewOptions,
  live: HTMLElement,
  description: HTMLElement,
  view: () => { camera: OrbitCamera | undefined; three: boolean },
): SpaceWords {
  const disposer = new Disposer();
  let announceTimer = 0;
  let describeTimer = 0;
  let released = false;
  disposer.add(() => window.clearTimeout(announceTimer));
  disposer.add(() => window.clearTimeout(describeTimer));

  function describeNow(): void {
    describeTimer = 0;
    const { camera, three } = view();
    const seen = camera ? describeOrbit(camera) : 'perspective';
    const beside = three ? '; beside it the top (x, y), front (x, z) and side (y, z) views' : '';
    const content =
      options.describe?.() ??
      options
        .handles()
        .map((hd) => `${hd.label} at ${fmtPoint3(hd.position)}`)
        .join(', ') + '.';
    const text = `Seen ${seen}${beside}. ${content}`;
    // Unchanged words are not said again (a turn of the view changes no number).
    if (description.textContent !== text) description.textContent = text;
  }
  function later(ms: number): void {
    window.clearTimeout(describeTimer);
    describeTimer = window.setTimeout(describeNow, ms);
  }

  return {
    announce(index) {
      // After the frame, so the message reads the new numbers.
      window.clearTimeout(announceTimer);
      announceTimer = window.setTimeout(() => {
        const hd = options.handles()[index];
        if (!hd) return;
        live.textContent =
          options.announce?.(index) ?? `${hd.label} moved to ${fmtPoint3(hd.position)}`;
      }, 60);
    },
    released: () => (released = true),
    rendered(holding) {
      if (holding) window.clearTimeout(describeTimer);
      else if (released || description.textContent === '') describeNow();
      else later(DESCRIBE_PAUSE_MS);
      released = false;
    },
    later,
    destroy: () => disposer.dispose(),
  };
}
