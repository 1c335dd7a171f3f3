/**
 * The lofting bench: the strip through the ducks on a plane (drawn by
 * render/pictures/splineStrip.ts), each duck a handle to drag or move by keys, the chosen duck
 * ringed with the strip's velocity there.
 */
import type { Matrix, Vec2 } from '../../../math';
import { evaluate, formatPoint, velocity } from '../../../math';
import { boundsOf } from '../../../render/camera';
import {
  createStripPainter,
  drawChosenDuck,
  duckColors,
} from '../../../render/pictures/splineStrip';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
import { createPlane } from '../../parts/plane';
import type { Plane, PlaneHandle } from '../../parts/plane';
import type { SplineState } from './ducks';
import { duckLabel } from './ducks';
import { duckSides, fmtVector } from './readout';

/** Up to this many ducks, the text alternative names each one. */
const DESCRIBED_DUCKS = 12;

/** The bench in words: the ducks, and Q, Q′, Q″ of the strip at the chosen duck. */
function describeSpline(s: SplineState, pieces: readonly Matrix[]): string {
  const n = s.ducks.length;
  const list =
    n <= DESCRIBED_DUCKS
      ? `: ${s.ducks.map((d, i) => `${duckLabel(i)} at ${formatPoint(d)}`).join(', ')}`
      : '';
  const sides = duckSides(pieces, s.selected);
  const at = sides.left ?? sides.right;
  if (!at) return `Natural cubic spline through ${n} ducks${list}.`;
  const [q, v, a] = at.map(fmtVector);
  const where = sides.left && sides.right ? 'the same on both sides' : 'a free end, where Q″ = 0';
  return `Natural cubic spline through ${n} ducks${list}. At duck ${duckLabel(s.selected)}, ${where}: Q = ${q}, Q′ = ${v}, Q″ = ${a}.`;
}

/** The strip's velocity Q′ at duck i: where piece i starts, or the last piece ends. */
function velocityAt(pieces: readonly Matrix[], i: number): Vec2 | undefined {
  const c = pieces[i] ?? pieces[i - 1];
  if (!c) return undefined;
  const v = velocity(c, pieces[i] ? 0 : 1);
  return [v[0] ?? 0, v[1] ?? 0];
}

export interface Bench {
  readonly plane: Plane;
  /** Forgets the handles, to colour them again (a new scheme). */
  recolor(): void;
}

export function createBench(
  store: Store<SplineState>,
  theme: FigureTheme,
  piecesFor: (ducks: readonly Vec2[]) => Matrix[],
): Bench {
  const painter = createStripPainter();
  let handlesOf: SplineState | undefined;
  let handles: PlaneHandle[] = [];
  // A drag replaces one duck; the others keep their tuples, so their handles are reused.
  let handleCache = new WeakMap<Vec2, PlaneHandle>();
  const plane = createPlane({
    label:
      'Lofting bench: the strip and its ducks. Focus a duck and use the arrow keys to move it.',
    theme,
    handles() {
      const s = store.get();
      if (s !== handlesOf) {
        handlesOf = s;
        const colors = duckColors(theme.current());
        handles = s.ducks.map((d, i) => {
          const label = duckLabel(i);
          const color = i === s.selected ? colors.chosen : colors.duck;
          const cached = handleCache.get(d);
          if (cached && cached.label === label && cached.color === color) return cached;
          const fresh = {
            label,
            position: d,
            color,
            description: `Duck ${label} at ${formatPoint(d)}`,
          };
          handleCache.set(d, fresh);
          return fresh;
        });
      }
      return handles;
    },
    moveHandle(index, to) {
      store.set((s) => ({
        ...s,
        selected: index,
        ducks: s.ducks.map((d, i) => (i === index ? to : d)),
      }));
    },
    beginDrag() {
      const before = store.get().ducks;
      return () => store.set((s) => ({ ...s, ducks: before }));
    },
    draw(pen, cam, th) {
      const s = store.get();
      const ps = piecesFor(s.ducks);
      painter.draw(pen, cam, th, ps, s.ducks, s.comb);
      const duck = s.ducks[s.selected];
      if (duck) drawChosenDuck(pen, cam, th, duck, velocityAt(ps, s.selected));
    },
    describe: () => describeSpline(store.get(), piecesFor(store.get().ducks)),
    fitPoints() {
      const s = store.get();
      const pts: Vec2[] = [...s.ducks];
      for (const c of piecesFor(s.ducks)) pts.push(evaluate(c, 0.5) as unknown as Vec2);
      // Room around the strip for the ducks' bodies, which rest beside it.
      const b = boundsOf(pts);
      const m = 0.07 * Math.max(b.maxX - b.minX, b.maxY - b.minY);
      pts.push([b.minX - m, b.minY - m], [b.maxX + m, b.maxY + m]);
      return pts;
    },
  });
  return {
    plane,
    recolor() {
      handlesOf = undefined;
      handleCache = new WeakMap();
      plane.requestRender();
    },
  };
}
