/**
 * A figure in words, in the plane (plane/words.ts) or in space (spaceViewWords.ts): the live
 * region that says "P1 moved to (2, 3)" after a move, and the text alternative that describes
 * the figure once the hand rests — never on every frame of a drag or a held arrow key. The
 * figure says what the words are; this says when they are written.
 */

/**
 * Quiet time before the text alternative is rewritten: a screen reader hears the
 * figure once the hand rests, never on every frame of a drag or a held arrow key.
 */
export const DESCRIBE_PAUSE_MS = 500;

/** After a move, the announcement waits for the frame, so it reads the new numbers. */
const ANNOUNCE_DELAY_MS = 60;

/** What a figure says, of points `V` (the plane's or space's). */
export interface FigureText<V> {
  /** The handles as they are now. */
  handles(): readonly { readonly label: string; readonly position: V }[];
  /** The figure's own words after handle `index` moved; undefined: "P1 moved to (2, 3)". */
  announce(index: number): string | undefined;
  /** A point as the page writes it: "(2, 3)", "(1, 2, 3)". */
  point(p: V): string;
  /** The text alternative as the figure is now. */
  description(): string;
}

export interface FigureWords {
  /** Says, after the frame, where handle `index` went. */
  announce(index: number): void;
  /** A point was let go: the next paint describes the figure at once. */
  released(): void;
  /** After a paint: describes now (let go, or never yet), after a pause, or (held) not yet. */
  painted(holding: boolean): void;
  /** Describes after `ms` without another change. */
  later(ms: number): void;
  destroy(): void;
}

export function createFigureWords<V>(
  live: HTMLElement,
  description: HTMLElement,
  text: FigureText<V>,
): FigureWords {
  let announceTimer = 0;
  let describeTimer = 0;
  let released = false;
  let described = false;

  function describeNow(): void {
    describeTimer = 0;
    described = true;
    const words = text.description();
    // Unchanged words are not said again (a pan, a zoom or a turn of the view changes no number).
    if (description.textContent !== words) description.textContent = words;
  }
  function later(ms: number): void {
    window.clearTimeout(describeTimer);
    describeTimer = window.setTimeout(describeNow, ms);
  }

  return {
    announce(index) {
      window.clearTimeout(announceTimer);
      announceTimer = window.setTimeout(() => {
        const hd = text.handles()[index];
        if (!hd) return;
        live.textContent =
          text.announce(index) ?? `${hd.label} moved to ${text.point(hd.position)}`;
      }, ANNOUNCE_DELAY_MS);
    },
    released() {
      released = true;
    },
    painted(holding) {
      // A point in hand is described when it is let go, not while it moves.
      if (holding) window.clearTimeout(describeTimer);
      // The first paint is described at once (a prerendered page's words are not the app's yet).
      else if (released || !described) describeNow();
      else later(DESCRIBE_PAUSE_MS);
      released = false;
    },
    later,
    destroy() {
      window.clearTimeout(announceTimer);
      window.clearTimeout(describeTimer);
    },
  };
}
