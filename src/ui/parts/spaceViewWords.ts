/**
 * The 3D view in words: a polite live region after a move ("P2 moved to (1, 2, 3)"), and the
 * figure's text alternative — how it is seen, then the figure's own description — rewritten when
 * a point is let go or the hand rests, never on every frame of a drag.
 */
import type { OrbitCamera } from '../../render/camera3d';
import type { FigureWords } from './figureWords';
import { createFigureWords } from './figureWords';
import { describeOrbit } from './spaceMoves';
import type { SpaceViewOptions } from './spaceStage';
import { fmtPoint3 } from './spaceStage';

/** The 3D view's words: when they are written is figureWords.ts's rule, as in the plane. */
export type SpaceWords = FigureWords;

export function createSpaceWords(
  options: SpaceViewOptions,
  live: HTMLElement,
  description: HTMLElement,
  view: () => { camera: OrbitCamera | undefined; three: boolean },
): SpaceWords {
  return createFigureWords(live, description, {
    handles: () => options.handles(),
    announce: (index) => options.announce?.(index),
    point: fmtPoint3,
    description() {
      const { camera, three } = view();
      const seen = camera ? describeOrbit(camera) : 'perspective';
      const beside = three ? '; beside it the top (x, y), front (x, z) and side (y, z) views' : '';
      const content =
        options.describe?.() ??
        options
          .handles()
          .map((hd) => `${hd.label} at ${fmtPoint3(hd.position)}`)
          .join(', ') + '.';
      return `Seen ${seen}${beside}. ${content}`;
    },
  });
}
