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

/** A table's G in space: its rows of x, y, z, and the state with one number changed. */
export interface SpaceRows<S> {
  read(s: S): readonly (readonly number[])[];
  write(s: S, row: number, col: number, value: number): S;
}

/** The plane's G: x and y a row. */
const PLANE_ROWS: SpaceRows<CurveFigureState> = {
  read: (s) => s.geometry,
  write(s, row, col, value) {
    const old = s.geometry[row as 0]!;
    const next: Vec2 = col === 0 ? [value, old[1]] : [old[0], value];
    return withRow(s, row, next);
  },
};

/** G's table: x and y a row in the plane; given `space`, x, y and z ("P1 z"). */
export function createGeometryTable<S extends CurveFigureState>(
  store: Store<S>,
  space?: SpaceRows<S>,
): GeometryTable {
  const rows = (space ?? PLANE_ROWS) as SpaceRows<S>;
  const axes = space ? ['x', 'y', 'z'] : ['x', 'y'];
  const rowLabel = (row: number): string =>
    basis(store.get().basis).labels[row as 0 | 1 | 2 | 3] ?? `G${row + 1}`;
  const grid = createNumberGrid({
    className: 'geometry-vector',
    caption: '',
    rows: 4,
    columns: axes,
    rowHeader: (row) => [rowLabel(row)],
    rowColor: (row) => `var(--geometry-${row})`,
    label: (row, col) => `${rowLabel(row)} ${axes[col]}`,
    read: (row, col) => rows.read(store.get())[row]![col]!,
    write(row, col, value) {
      const s = store.get();
      if (rows.read(s)[row]![col] !== value) store.set(rows.write(s, row, col, value));
    },
  });
  const caption = (s: S): void => {
    grid.caption.textContent = `Geometry vector G (${basis(s.basis).name})`;
  };
  caption(store.get());
  const unsubscribe = store.subscribe((s, prev) => {
    if (s.basis !== prev.basis) {
      caption(s);
      grid.relabel();
    }
    if (rows.read(s) !== rows.read(prev) || s.basis !== prev.basis) grid.show();
  });

  return {
    element: grid.element,
    destroy() {
      unsubscribe();
      grid.destroy();
    },
  };
}
