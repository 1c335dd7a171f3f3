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
import { appendChildren, h } from '../kit/dom';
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
        appendChildren(element, comparePlot.element);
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

/** A part of the workbench: its element, and what lets it go. */
interface WorkbenchPart {
  readonly element: HTMLElement;
  destroy(): void;
}

/** The parts of a workbench, in the plane or in space (scenes/lab/spaceWorkbench.ts). */
export interface WorkbenchParts {
  readonly curve: WorkbenchPart;
  readonly plots: BlendingPlots;
  /** More of the side area, under the plots (the 3D lab's sentence on the weights). */
  readonly side?: readonly HTMLElement[];
  readonly table: WorkbenchPart;
  readonly matrices: WorkbenchPart;
  /** A class beside `lab-grid` (`lab-space`). */
  readonly className?: string;
}

/** The parts laid out in the lab's grid, and one destroy for them all. */
export function layOutWorkbench(parts: WorkbenchParts): {
  readonly element: HTMLElement;
  setCompare(on: boolean): void;
  destroy(): void;
} {
  const { curve, plots, table, matrices } = parts;
  const element = h(
    'div',
    { class: parts.className ? `lab-grid ${parts.className}` : 'lab-grid' },
    h('div', { class: 'area-curve' }, curve.element),
    h('div', { class: 'area-side' }, plots.element, ...(parts.side ?? [])),
    h('div', { class: 'area-table' }, table.element),
    h('div', { class: 'area-matrices' }, matrices.element),
  );
  return {
    element,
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
  return { ...layOutWorkbench({ curve, plots, table, matrices }), curve };
}
