/**
 * The lofting bench: the strip through the ducks on a plane, each duck a handle to drag or
 * move by keys, the chosen duck ringed with the strip's velocity there.
 */
import type { Matrix, Vec2 } from '../../../math';
import { evaluate, formatPoint, velocity } from '../../../math';
import type { Camera } from '../../../render/camera';
import { boundsOf, worldToScreen } from '../../../render/camera';
import type { Theme } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import { drawArrow } from '../../../render/shapes';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
import { createPlane } from '../../parts/plane';
import type { Plane, PlaneHandle } from '../../parts/plane';
import type { SplineState } from './ducks';
import { duckLabel } from './ducks';
import { duckSides, fmtVector } from './readout';
import { createStripPainter } from './strip';

/** Okabe–Ito blue and vermilion; their lighter kin on a dark page. */
const duckColor = (dark: boolean): string => (dark ? '#56B4E9' : '#0072B2');
const selectedColor = (dark: boolean): string => (dark ? '#E69F00' : '#D55E00');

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

/** The chosen duck's ring, and the strip's velocity there. */
function drawChosenDuck(
  pen: Pen,
  cam: Camera,
  th: Theme,
  s: SplineState,
  ps: readonly Matrix[],
): void {
  const duck = s.ducks[s.selected];
  if (!duck) return;
  const k = th.strokeScale;
  const [x, y] = worldToScreen(cam, duck[0], duck[1]);
  pen.save();
  pen.strokeStyle = selectedColor(th.dark);
  pen.lineWidth = 2.5 * k;
  pen.beginPath();
  pen.arc(x, y, 13 * Math.sqrt(k) + 3, 0, Math.PI * 2);
  pen.stroke();
  pen.restore();
  // The strip's velocity at the chosen duck (a third of it, as the curve view draws R).
  const c = ps[s.selected] ?? ps[s.selected - 1];
  if (c) {
    const v = velocity(c, ps[s.selected] ? 0 : 1);
    const tip = worldToScreen(cam, duck[0] + (v[0] ?? 0) / 3, duck[1] + (v[1] ?? 0) / 3);
    // A halo keeps the arrow readable where it lies along the wood.
    drawArrow(pen, [x, y], tip, th.background, 5 * k);
    drawArrow(pen, [x, y], tip, th.velocity, 2.5 * k);
  }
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
        const dark = theme.current().dark;
        handles = s.ducks.map((d, i) => {
          const label = duckLabel(i);
          const color = i === s.selected ? selectedColor(dark) : duckColor(dark);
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
      drawChosenDuck(pen, cam, th, s, ps);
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
