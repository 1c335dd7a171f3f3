/**
 * The curve view: one cubic Q(t) on the world plane, with the handles of its
 * basis — Hermite endpoints and tangent tips, or four control points — the
 * moving point Q(t) and, on request, its velocity and the convex hull.
 */
import type { Vec2 } from '../../math';
import { basis, evaluate, formatDecimal, formatPoint } from '../../math';
import type { Camera } from '../../render/camera';
import type { CurveMarks } from '../../render/curveFigure';
import { drawCurveFigure } from '../../render/curveFigure';
import type { Theme } from '../../render/palette';
import type { Pen } from '../../render/pen';
import type { CurveFigureState } from './curveState';
import { derive, handlesOf, moveHandle } from './curveState';
import { clearChildren, Disposer, h, setChildren } from '../kit/dom';
import { appendProse } from '../kit/texText';
import type { Prose } from '../kit/texText';
import type { PlaneHandle } from './plane';
import { createPlane } from './plane';
import type { FigureTheme } from '../kit/figureTheme';
import type { Store } from '../kit/store';

/** A scene's own marks, drawn with the view's camera and theme. */
export type CurveLayer = (pen: Pen, cam: Camera, th: Theme, s: CurveFigureState) => void;

export interface CurveViewOptions {
  /** Accessible name of the figure. */
  readonly label: string;
  /** The theme to draw with: the scene's (SceneContext.theme). */
  readonly theme: FigureTheme;
  /** Drawn after the grid, before the curve figure (de Casteljau's levels, tangent arrows). */
  readonly underlay?: CurveLayer;
  /** Drawn after the curve figure, before the handles (labels, a tip-to-tail sum). */
  readonly overlay?: CurveLayer;
  /** World points, beyond the curve and its handles, that fitting must keep in view. */
  readonly fitPoints?: (s: CurveFigureState) => readonly Vec2[];
  /** The legend under the picture; default: the basis's own; `null` for none. */
  readonly legend?: ((s: CurveFigureState) => Prose) | null;
  /** Draw the moving point Q(t) (default true; a curve to match has no t to show). */
  readonly movingPoint?: boolean;
}

export interface CurveView {
  readonly element: HTMLElement;
  /** Draws now, for options a scene keeps outside the store. */
  render(): void;
  /** Frames the whole curve and its handles. */
  fit(): void;
  /** Draws the current picture onto any pen (the canvas, or an export). */
  drawTo(pen: Pen, width: number, height: number): void;
  destroy(): void;
}

/** What the legend under the picture says for each basis. */
const LEGENDS: Record<CurveFigureState['basis'], string> = {
  hermite:
    'Discs: the endpoints P1 and P4. Arrows: the tangents R1 and R4, drawn at a third of their length — the diamond handles P1 + R1/3 and P4 − R4/3 are exactly the Bezier control points P2 and P3.',
  bezier:
    'Discs: the control points P1…P4, joined by the control polygon. The curve starts at P1, ends at P4 and stays inside the convex hull of the four points.',
  'catmull-rom':
    'Discs: the control points P1…P4. The segment runs from P2 to P3; its end tangents are (P3 − P1)/2 and (P4 − P2)/2.',
  bspline:
    'Discs: the control points P1…P4. The uniform B-spline segment touches none of them but stays inside their convex hull.',
};

/**
 * What the picture shows of a state: Hermite's tangents as arrows a third of their length (see
 * handlesOf: R1 leaves P1, R4 arrives at P4), or the control polygon; C, the samples and t.
 */
export function curveMarks(s: CurveFigureState): CurveMarks {
  const { c, samples } = derive(s);
  const tangents =
    s.basis === 'hermite'
      ? handlesOf(s.basis, s.geometry).flatMap(({ row, role, position, anchor }) =>
          role !== 'tangent' || !anchor
            ? []
            : [
                row === 2
                  ? { row, from: anchor, to: position }
                  : { row, from: position, to: anchor },
              ],
        )
      : undefined;
  return {
    tangents,
    polygon: s.geometry,
    hull: s.showHull,
    c,
    samples,
    t: s.t,
    velocity: s.showVelocity,
  };
}

/** The figure in words: the basis, each row of G, and Q(t) — what the picture shows. */
export function describeCurve(s: CurveFigureState): string {
  const b = basis(s.basis);
  const rows = s.geometry.map((g, i) => `${b.labels[i as 0]} = ${formatPoint(g)}`).join(', ');
  const q = evaluate(derive(s).c, s.t) as unknown as Vec2;
  return `${b.name} curve with ${rows}. Q(${formatDecimal(s.t)}) = ${formatPoint(q)}.`;
}

/** A handle per row of G in the basis: its points as discs, Hermite's tangent tips as diamonds. */
function curveHandles(s: CurveFigureState, th: Theme): PlaneHandle[] {
  return handlesOf(s.basis, s.geometry).map((hd) => ({
    label: hd.label,
    position: hd.position,
    color: th.geometry[hd.row] ?? '#333',
    shape: hd.role === 'tangent' ? 'tangent' : 'point',
    description:
      hd.role === 'tangent'
        ? `Tangent ${hd.label} = ${formatPoint(s.geometry[hd.row as 0])}, handle`
        : `${hd.label} at ${formatPoint(hd.position)}`,
  }));
}

/** The legend under the picture: the figure's own (none for `null`), else the basis's. */
function legendText(s: CurveFigureState, own: CurveViewOptions['legend']): Prose {
  if (own !== undefined) return own?.(s) ?? '';
  const velocity = ' Dashed purple arrow: the velocity Q′(t), drawn at a third of its length.';
  return LEGENDS[s.basis] + (s.showVelocity ? velocity : '');
}

export function createCurveView<S extends CurveFigureState>(
  store: Store<S>,
  options: CurveViewOptions,
): CurveView {
  const figureTheme = options.theme;
  const disposer = new Disposer();
  const legend = h('p', { class: 'curve-legend' });

  const plane = createPlane({
    label: options.label,
    theme: figureTheme,
    handles: () => curveHandles(store.get(), figureTheme.current()),
    moveHandle(index, to) {
      store.set((s) => ({ ...s, geometry: moveHandle(s.basis, s.geometry, index, to) }));
    },
    beginDrag() {
      const before = store.get().geometry;
      return () => store.set((s) => ({ ...s, geometry: before }));
    },
    draw(pen, cam, th) {
      const s = store.get();
      options.underlay?.(pen, cam, th, s);
      drawCurveFigure(pen, cam, th, {
        ...curveMarks(s),
        movingPoint: options.movingPoint ?? true,
      });
      options.overlay?.(pen, cam, th, s);
    },
    fitPoints() {
      const s = store.get();
      const { samples } = derive(s);
      const pts: Vec2[] = handlesOf(s.basis, s.geometry).map((hd) => hd.position);
      for (let i = 0; i < samples.length; i += 8) pts.push([samples[i]!, samples[i + 1]!]);
      if (options.fitPoints) pts.push(...options.fitPoints(s));
      return pts;
    },
    announce(index) {
      const s = store.get();
      return `${basis(s.basis).labels[index as 0]} moved to ${formatPoint(s.geometry[index as 0])}`;
    },
    describe: () => describeCurve(store.get()),
  });
  const element = h('figure', { class: 'part curve-view' }, plane.element, legend, plane.live);

  function updateLegend(s: CurveFigureState): void {
    const text = legendText(s, options.legend);
    if (typeof text === 'string') setChildren(legend, text);
    else {
      clearChildren(legend);
      appendProse(legend, text);
    }
    legend.hidden = options.legend === null;
  }
  updateLegend(store.get());
  disposer.add(
    store.subscribe((s, prev) => {
      if (options.legend || s.basis !== prev.basis || s.showVelocity !== prev.showVelocity)
        updateLegend(s);
      // A new basis keeps the shape but brings other handles (Catmull-Rom's and the B-spline's
      // lie far outside the curve): frame them all.
      if (s.basis !== prev.basis) plane.keepInView();
      else plane.render();
    }),
  );

  return {
    element,
    render: () => {
      updateLegend(store.get());
      plane.render();
    },
    fit: () => plane.fit(),
    drawTo: (pen, w, hgt) => plane.drawTo(pen, w, hgt),
    destroy() {
      disposer.dispose();
      plane.destroy();
      element.remove();
    },
  };
}
