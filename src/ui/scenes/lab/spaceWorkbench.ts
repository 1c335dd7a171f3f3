/**
 * The lab in 3D: the curve in the 3D view (orbit and, on request, the draughtsman's three views),
 * the blending plot as in 2D — its weights do not depend on the dimension, and the page says so —
 * G's table with z inputs, and the live matrices with G and C 4×3 and Q(t) 1×3, in the same
 * `data-matrix` elements as in 2D. Laid out in the 2D workbench's grid.
 */
import { basis } from '../../../math';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
import { texParagraph } from '../../kit/texText';
import { createBlendingPlots, layOutWorkbench } from '../../parts/curveWorkbench';
import type { SpaceRows } from '../../parts/geometryTable';
import { createGeometryTable } from '../../parts/geometryTable';
import { createMatrixPanel } from '../../parts/matrixPanel';
import type { SpaceCurveLens } from '../../parts/spaceCurve';
import { createSpaceCurveView } from '../../parts/spaceCurve';
import type { LabState } from './labState';
import { labGeometry3, withGeometry3 } from './labState';

/** What the lab scene needs of either workbench. */
export interface LabWorkbench {
  readonly element: HTMLElement;
  setCompare(on: boolean): void;
  fit(): void;
  destroy(): void;
}

/** The lab's state as the 3D view reads and writes a curve in space. */
const LAB_LENS: SpaceCurveLens<LabState> = {
  read: (s) => ({
    basis: s.basis,
    geometry: labGeometry3(s),
    t: s.t,
    showVelocity: s.showVelocity,
  }),
  withGeometry: withGeometry3,
};

/** G's rows in three columns, one number typed. */
const SPACE_ROWS: SpaceRows<LabState> = {
  read: labGeometry3,
  write(s, row, col, value) {
    const g = labGeometry3(s).map((p) => [...p]);
    g[row]![col] = value;
    return withGeometry3(s, g as unknown as ReturnType<typeof labGeometry3>);
  },
};

export function createSpaceWorkbench(store: Store<LabState>, theme: FigureTheme): LabWorkbench {
  const curve = createSpaceCurveView(
    store,
    {
      label: `${basis(store.get().basis).name} curve in space: drag the handles, or focus one and use the arrow keys and Page Up / Page Down`,
      theme,
    },
    LAB_LENS,
  );
  const plots = createBlendingPlots(store, theme);
  const sameWeights = texParagraph(
    'The weights do not depend on the dimension: the same four $B_i(t)$ weigh the $x$, $y$ and $z$ of each row of $\\mathbf{G}$ alike, so this plot is the one the lab shows in 2D.',
    'lab-same-weights',
  );
  const matrices = createMatrixPanel(store, theme, (s) => ({
    basis: s.basis,
    geometry: labGeometry3(s),
    t: s.t,
  }));
  const table = createGeometryTable(store, SPACE_ROWS);
  const bench = layOutWorkbench({
    curve,
    plots,
    side: [sameWeights],
    table,
    matrices,
    className: 'lab-space',
  });
  return { ...bench, fit: () => curve.fit() };
}
