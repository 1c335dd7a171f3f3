/**
 * The single-curve workbench: curve view, blending plot(s), geometry table and
 * the live matrices, laid out so all are visible at once on a laptop. The lab
 * and the Hermite scene compose it with their own controls.
 */
import type { BasisId } from '../../math';
import { basis } from '../../math';
import { createBlendingPlot, type BlendingPlot } from './blendingPlot';
import type { CurveFigureState } from './curveState';
import { createCurveView, type CurveView } from './curveView';
import { h } from '../kit/dom';
import type { FigureTheme } from '../kit/figureTheme';
import { createGeometryTable } from './geometryTable';
import { createMatrixPanel } from './matrixPanel';
import type { Store } from '../kit/store';

export interface CurveWorkbench {
  readonly element: HTMLElement;
  readonly curve: CurveView;
  /** Shows or hides a second blending plot of the other family (Hermite vs Bernstein). */
  setCompare(on: boolean): void;
  destroy(): void;
}

/** The other family to compare with: Hermite against Bernstein, and vice versa. */
export const compareBasis = (id: BasisId): BasisId => (id === 'hermite' ? 'bezier' : 'hermite');

/** The blending plot, and on request the other family's beside it. */
export interface BlendingPlots {
  readonly element: HTMLElement;
  setCompare(on: boolean): void;
  destroy(): void;
}

export function createBlendingPlots<S extends CurveFigureState>(
  store: Store<S>,
  theme: FigureTheme,
): BlendingPlots {
  const plot = createBlendingPlot(store, theme);
  const element = h('div', { class: 'plots' }, plot.element);
  let comparePlot: BlendingPlot | undefined;
  return {
    element,
    setCompare(on) {
      if (on && !comparePlot) {
        comparePlot = createBlendingPlot(store, theme, (s) => compareBasis(s.basis));
        element.append(comparePlot.element);
      } else if (!on && comparePlot) {
        comparePlot.destroy();
        comparePlot = undefined;
      }
      element.classList.toggle('comparing', on);
    },
    destroy() {
      comparePlot?.destroy();
      plot.destroy();
    },
  };
}

export function createCurveWorkbench<S extends CurveFigureState>(
  store: Store<S>,
  theme: FigureTheme,
): CurveWorkbench {
  const curve = createCurveView(store, {
    label: `${basis(store.get().basis).name} curve: drag the handles, or focus one and use the arrow keys`,
    theme,
  });
  const plots = createBlendingPlots(store, theme);
  const matrices = createMatrixPanel(store, theme);
  const table = createGeometryTable(store);
  const element = h(
    'div',
    { class: 'lab-grid' },
    h('div', { class: 'area-curve' }, curve.element),
    h('div', { class: 'area-side' }, plots.element),
    h('div', { class: 'area-table' }, table.element),
    h('div', { class: 'area-matrices' }, matrices.element),
  );
  return {
    element,
    curve,
    setCompare: (on) => plots.setCompare(on),
    destroy() {
      curve.destroy();
      plots.destroy();
      matrices.destroy();
      table.destroy();
      element.remove();
    },
  };
}
