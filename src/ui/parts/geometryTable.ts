/**
 * The geometry vector G as a table of labelled number inputs ("P1 x", "R1 y", …),
 * two-way with dragging: typing a valid number moves the point at once; an
 * invalid one is refused beside the field and the last good value stays (numberGrid).
 */
import { basis } from '../../math';
import type { Vec2 } from '../../math';
import type { CurveFigureState } from './curveState';
import { withRow } from './curveState';
import { createNumberGrid } from './numberGrid';
import type { Store } from '../kit/store';

export interface GeometryTable {
  readonly element: HTMLElement;
  destroy(): void;
}

export function createGeometryTable(store: Store<CurveFigureState>): GeometryTable {
  const rowLabel = (row: number): string =>
    basis(store.get().basis).labels[row as 0 | 1 | 2 | 3] ?? `G${row + 1}`;
  const grid = createNumberGrid({
    className: 'geometry-vector',
    caption: '',
    rows: 4,
    rowHeader: (row) => [rowLabel(row)],
    rowColor: (row) => `var(--geometry-${row})`,
    label: (row, col) => `${rowLabel(row)} ${col === 0 ? 'x' : 'y'}`,
    read: (row, col) => store.get().geometry[row as 0]![col],
    write(row, col, value) {
      const s = store.get();
      const old = s.geometry[row as 0]!;
      const next: Vec2 = col === 0 ? [value, old[1]] : [old[0], value];
      if (next[0] !== old[0] || next[1] !== old[1]) store.set(withRow(s, row, next));
    },
  });
  const caption = (s: CurveFigureState): void => {
    grid.caption.textContent = `Geometry vector G (${basis(s.basis).name})`;
  };
  caption(store.get());
  const unsubscribe = store.subscribe((s, prev) => {
    if (s.basis !== prev.basis) {
      caption(s);
      grid.relabel();
    }
    if (s.geometry !== prev.geometry || s.basis !== prev.basis) grid.show();
  });

  return {
    element: grid.element,
    destroy() {
      unsubscribe();
      grid.destroy();
    },
  };
}
