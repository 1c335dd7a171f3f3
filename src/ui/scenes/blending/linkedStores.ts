/**
 * Two figures of one curve: a Hermite store and a Bezier store that follow each
 * other. Whatever sets one (a drag, the t slider, a plot cursor, Escape's undo)
 * sets the other in the same call — G converted with convertGeometry, t and
 * play copied — so both render in the same animation frame.
 */
import type { BasisId, GeometryVector } from '../../../math';
import { convertGeometry } from '../../../math';
import type { CurveFigureState } from '../../parts/curveState';
import type { Store } from '../../kit/store';
import { createStore } from '../../kit/store';

export interface LinkedStores {
  readonly stores: readonly Store<CurveFigureState>[];
  /** The basis of the figure the student last changed G in: the URL records G in it. */
  lastEdited(): BasisId;
  /** Sets every figure to `state` converted to its own basis (Reset). */
  setAll(state: CurveFigureState): void;
  /** Puts back each figure's own G and the figure last edited (undo): nothing is converted. */
  restore(geometries: readonly GeometryVector[], edited: BasisId): void;
  destroy(): void;
}

export function linkStores(initial: readonly CurveFigureState[], edited: BasisId): LinkedStores {
  const inner = initial.map((s) => createStore(s));
  let last = edited;

  function follow(from: number, s: CurveFigureState, before: CurveFigureState): void {
    if (s.geometry !== before.geometry) last = s.basis;
    inner.forEach((other, i) => {
      if (i === from) return;
      const o = other.get();
      let next = o;
      if (s.geometry !== before.geometry)
        next = { ...next, geometry: convertGeometry(s.basis, o.basis, s.geometry) };
      if (s.t !== o.t || s.playing !== o.playing) next = { ...next, t: s.t, playing: s.playing };
      other.set(next);
    });
  }

  const stores = inner.map((store, i): Store<CurveFigureState> => ({
    get: store.get,
    set(next) {
      const before = store.get();
      store.set(next);
      const after = store.get();
      if (after !== before) follow(i, after, before);
    },
    subscribe: store.subscribe,
    flush: store.flush,
    destroy: store.destroy,
  }));

  return {
    stores,
    lastEdited: () => last,
    setAll(state) {
      inner.forEach((store) => {
        const own = store.get().basis;
        store.set({
          ...state,
          basis: own,
          geometry:
            own === state.basis
              ? state.geometry
              : convertGeometry(state.basis, own, state.geometry),
        });
      });
      last = state.basis;
    },
    restore(geometries, edited) {
      inner.forEach((store, i) => {
        const geometry = geometries[i];
        if (geometry) store.set((s) => ({ ...s, geometry }));
      });
      last = edited;
    },
    destroy() {
      inner.forEach((s) => s.destroy());
    },
  };
}
