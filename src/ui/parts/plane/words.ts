/**
 * A plane in words: the live region that says "P1 moved to (2, 3)" after a move, and the text
 * alternative that describes the figure once the hand rests — never on every frame of a drag
 * or a held arrow key (figureWords.ts, the 3D view's too).
 */
import { formatPoint } from '../../../math';
import { LABEL_LIMIT } from '../../../render/handles';
import type { FigureWords } from '../figureWords';
import { createFigureWords } from '../figureWords';
import type { PlaneHandle, PlaneOptions } from './types';

export { DESCRIBE_PAUSE_MS } from '../figureWords';

/** A handle's accessible name: the figure's own, or "P1 at (2, 3)". */
export const handleName = (hd: PlaneHandle): string =>
  hd.description ?? `${hd.label} at ${formatPoint(hd.position)}`;

/** The text alternative of a figure that gives none: its handles and their places. */
export function describeHandles(handles: readonly PlaneHandle[]): string {
  return handles.length <= LABEL_LIMIT
    ? handles.map((hd) => `${hd.label} at ${formatPoint(hd.position)}`).join(', ') + '.'
    : `${handles.length} points.`;
}

/** The plane's words: when they are written is figureWords.ts's rule. */
export type PlaneWords = FigureWords;

export function createPlaneWords(
  live: HTMLElement,
  description: HTMLElement,
  options: Pick<PlaneOptions, 'handles' | 'announce' | 'describe'>,
): PlaneWords {
  return createFigureWords(live, description, {
    handles: () => options.handles(),
    announce: (index) => options.announce?.(index),
    point: formatPoint,
    description: () => options.describe?.() ?? describeHandles(options.handles()),
  });
}
