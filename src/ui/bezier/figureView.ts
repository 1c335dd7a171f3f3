/**
 * A curve view with room for a scene's own marks: the shared plane, the shared
 * handles (handlesOf / moveHandle) and the shared picture (drawCurveFigure),
 * plus an underlay and an overlay drawn with the same camera. createCurveView
 * does not expose its camera, so a scene that draws de Casteljau's levels or a
 * tip-to-tail sum on the curve composes the same parts here instead.
 * (Recommended shared change: an `overlay`/`underlay` option on createCurveView.)
 */
import type { Vec2 } from '../../math';
import { basis } from '../../math';
import type { Camera } from '../../render/camera';
import type { Theme } from '../../render/palette';
import { GEOMETRY_COLORS } from '../../render/palette';
import type { Pen } from '../../render/pen';
import type { CurveFigureState } from '../curveState';
import { derive, handlesOf, moveHandle } from '../curveState';
import type { CurveView } from '../curveView';
import { drawCurveFigure } from '../curveView';
import { Disposer, h } from '../dom';
import { createPlane, fmtPoint } from '../plane';
import type { Store } from '../store';

export type FigureLayer = (pen: Pen, cam: Camera, th: Theme, s: CurveFigureState) => void;

export interface FigureViewOptions {
  /** Accessible name of the figure. */
  readonly label: string;
  /** Drawn after the grid, before the curve figure. */
  readonly underlay?: FigureLayer;
  /** Drawn after the curve figure, before the handles. */
  readonly overlay?: FigureLayer;
  /** World points, beyond the curve and its handles, that fitting must keep in view. */
  readonly fitPoints?: (s: CurveFigureState) => readonly Vec2[];
  /** The legend under the picture (plain text); none when the scene captions it itself. */
  readonly legend?: (s: CurveFigureState) => string;
}

export interface FigureView extends CurveView {
  /** Redraws now, for options the scene keeps outside the store. */
  render(): void;
}

export function createFigureView(
  store: Store<CurveFigureState>,
  options: FigureViewOptions,
): FigureView {
  const disposer = new Disposer();
  const legend = h('p', { class: 'curve-legend' });

  const plane = createPlane({
    label: options.label,
    handles() {
      const s = store.get();
      return handlesOf(s.basis, s.geometry).map((hd) => ({
        label: hd.label,
        position: hd.position,
        color: GEOMETRY_COLORS[hd.row] ?? '#333',
        shape: hd.role === 'tangent' ? 'tangent' : 'point',
        description:
          hd.role === 'tangent'
            ? `Tangent ${hd.label} = ${fmtPoint(s.geometry[hd.row as 0])}, handle`
            : `${hd.label} at ${fmtPoint(hd.position)}`,
      }));
    },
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
      drawCurveFigure(pen, cam, th, s);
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
      return `${basis(s.basis).labels[index as 0]} moved to ${fmtPoint(s.geometry[index as 0])}`;
    },
  });
  const element = h(
    'figure',
    { class: 'part curve-view' },
    plane.element,
    options.legend ? legend : undefined,
    plane.live,
  );

  function render(): void {
    const text = options.legend?.(store.get()) ?? '';
    if (legend.textContent !== text) legend.textContent = text;
    plane.render();
  }
  render();
  disposer.add(store.subscribe(() => render()));

  return {
    element,
    render,
    fit: () => plane.fit(),
    drawTo: (pen, w, hgt) => plane.drawTo(pen, w, hgt),
    destroy() {
      disposer.dispose();
      plane.destroy();
      element.remove();
    },
  };
}
