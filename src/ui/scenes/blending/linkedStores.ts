/**
 * Two figures of one curve, the Hermite figure and the Bezier figure, held in one state
 * (state.ts) and each seen through a store of its own. Whatever sets one (a drag, the t
 * slider, a plot cursor, Escape's undo) sets the other in the same call — G converted with
 * convertGeometry, t and play copied — so both render in the same animation frame.
 */
import { convertGeometry } from '../../../math';
import type { CurveFigureState } from '../../parts/curveState';
import type { Store } from '../../kit/store';
import type { BlendingState } from './state';

/** Figure `other` following a change of `s`: the same G in its own basis, the same t and play. */
function follow(other: CurveFigureState, s: CurveFigureState, moved: boolean): CurveFigureState {
  let next = other;
  if (moved) next = { ...next, geometry: convertGeometry(s.basis, other.basis, s.geometry) };
  if (s.t !== other.t || s.playing !== other.playing)
    next = { ...next, t: s.t, playing: s.playing };
  return next;
}

/** Figure `i` of the linked state as a store (the parts take one); the scene owns `root`. */
export function figureStore(root: Store<BlendingState>, i: number): Store<CurveFigureState> {
  const own = (s: BlendingState): CurveFigureState => s.figures[i]!;
  return {
    get: () => own(root.get()),
    set(next) {
      const current = root.get();
      const before = own(current);
      const after = typeof next === 'function' ? next(before) : next;
      if (Object.is(after, before)) return;
      const moved = after.geometry !== before.geometry;
      root.set({
        figures: current.figures.map((f, j) => (j === i ? after : follow(f, after, moved))),
        edited: moved ? after.basis : current.edited,
      });
    },
    // As a store of its own would: its listeners hear only the frames that changed it.
    subscribe: (listener) =>
      root.subscribe((s, prev) => {
        if (own(s) !== own(prev)) listener(own(s), own(prev));
      }),
    flush: () => root.flush(),
    destroy: () => undefined,
  };
}
