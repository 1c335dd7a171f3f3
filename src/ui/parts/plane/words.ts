/**
 * A plane in words: the live region that says "P1 moved to (2, 3)" after a move, and the text
 * alternative that describes the figure once the hand rests — never on every frame of a drag
 * or a held arrow key.
 */
import { formatPoint } from '../../../math';
import { LABEL_LIMIT } from '../../../render/handles';
import type { PlaneHandle, PlaneOptions } from './types';

/**
 * Quiet time before the text alternative is rewritten: a screen reader hears the
 * figure once the hand rests, never on every frame of a drag or a held arrow key.
 */
export const DESCRIBE_PAUSE_MS = 500;

/** After a move, the announcement waits for the frame, so it reads the new numbers. */
const ANNOUNCE_DELAY_MS = 60;

/** A handle's accessible name: the figure's own, or "P1 at (2, 3)". */
export const handleName = (hd: PlaneHandle): string =>
  hd.description ?? `${hd.label} at ${formatPoint(hd.position)}`;

/** The text alternative of a figure that gives none: its handles and their places. */
export function describeHandles(handles: readonly PlaneHandle[]): string {
  return handles.length <= LABEL_LIMIT
    ? handles.map((hd) => `${hd.label} at ${formatPoint(hd.position)}`).join(', ') + '.'
    : `${handles.length} points.`;
}

export interface PlaneWords {
  /** Says, after the frame, where handle `index` went. */
  announce(index: number): void;
  /** A point was let go: the next paint describes the figure at once. */
  released(): void;
  /** After a paint: describes now, after a pause, or (a point in hand) not yet. */
  painted(holding: boolean): void;
  destroy(): void;
}

export function createPlaneWords(
  live: HTMLElement,
  description: HTMLElement,
  options: Pick<PlaneOptions, 'handles' | 'announce' | 'describe'>,
): PlaneWords {
  let announceTimer = 0;
  let describeTimer = 0;
  let released = false;

  function describeNow(): void {
    describeTimer = 0;
    const text = options.describe?.() ?? describeHandles(options.handles());
    // Unchanged words are not said again (a pan or a zoom changes no number).
    if (description.textContent !== text) description.textContent = text;
  }

  return {
    announce(index) {
      window.clearTimeout(announceTimer);
      announceTimer = window.setTimeout(() => {
        const hd = options.handles()[index];
        if (!hd) return;
        live.textContent =
          options.announce?.(index) ?? `${hd.label} moved to ${formatPoint(hd.position)}`;
      }, ANNOUNCE_DELAY_MS);
    },
    released() {
      released = true;
    },
    painted(holding) {
      // A point in hand is described when it is let go, not while it moves.
      if (holding) window.clearTimeout(describeTimer);
      else if (released || description.textContent === '') describeNow();
      else {
        window.clearTimeout(describeTimer);
        describeTimer = window.setTimeout(describeNow, DESCRIBE_PAUSE_MS);
      }
      released = false;
    },
    destroy() {
      window.clearTimeout(announceTimer);
      window.clearTimeout(describeTimer);
    },
  };
}
