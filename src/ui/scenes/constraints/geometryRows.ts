/**
 * G for the student's basis as labelled inputs ("G1 x", "G3 y"), each row named by its
 * constraint. Two-way with dragging; refused input is explained beside the table. With a
 * singular A there is no curve for G to shape, so the inputs are disabled.
 */
import type { Vec2 } from '../../../math';
import { GEOMETRY_COLORS } from '../../../render/palette';
import { h } from '../../kit/dom';
import { createNumberGrid } from '../../parts/numberGrid';
import type { Store } from '../../kit/store';
import { slotDerivative, slotLabel } from './constraintSet';
import type { ConstraintsState } from './state';
import { derive, withGeometry } from './state';

export interface GeometryRows {
  readonly element: HTMLElement;
  destroy(): void;
}

export function createGeometryRows(store: Store<ConstraintsState>): GeometryRows {
  const slotOf = (row: number) => store.get().slots[row as 0];
  const grid = createNumberGrid({
    className: 'cs-geometry',
    caption: 'Geometry vector G: one row per constraint',
    rows: 4,
    rowHeader: (row) => [
      `G${row + 1} `,
      h('span', { class: 'cs-g-name', text: `= ${slotLabel(slotOf(row))}` }),
      h('span', {
        class: 'cs-g-kind',
        text: slotDerivative(slotOf(row)) === 0 ? ' (point)' : ' (vector)',
      }),
    ],
    rowColor: (row) => GEOMETRY_COLORS[row] ?? '#333',
    label: (row, col) => `G${row + 1} ${col === 0 ? 'x' : 'y'}`,
    read: (row, col) => store.get().geometry[row as 0][col]!,
    write(row, col, value) {
      const s = store.get();
      const old = s.geometry[row as 0];
      const next: Vec2 = col === 0 ? [value, old[1]] : [old[0], value];
      if (next[0] === old[0] && next[1] === old[1]) return;
      const g = s.geometry.slice() as Vec2[];
      g[row] = next;
      store.set(withGeometry(s, g as unknown as ConstraintsState['geometry']));
    },
  });
  // With a singular A there is no curve for G to shape: the fields wait for a basis.
  const sync = (s: ConstraintsState): void => grid.setDisabled(!derive(s).c);
  sync(store.get());
  const unsubscribe = store.subscribe((s, prev) => {
    if (s.slots !== prev.slots) {
      grid.relabel();
      sync(s);
    }
    if (s.geometry !== prev.geometry || s.slots !== prev.slots) grid.show();
  });

  return {
    element: grid.element,
    destroy() {
      unsubscribe();
      grid.destroy();
    },
  };
}
