/**
 * The lab: one curve, any basis, in the plane or in space. Switching basis converts G so the
 * shape stays put; the handles, the blending functions and the matrices change around it. The
 * `2D / 3D` switch shows the same curve with G's z column (labState.ts): 4×3 in space.
 */
import './lab.css';
import { BASIS_IDS, basis } from '../../../math';
import { warmTypesets } from '../../kit/katexView';
import { basisPanelTex } from '../../parts/matrixPanel';
import { legendTex } from '../../parts/blendingPlot';
import type { BasisId } from '../../../math';
import type { Disposer } from '../../kit/dom';
import { h } from '../../kit/dom';
import { defineScene } from '../../kit/scene';
import type { Store } from '../../kit/store';
import { createTControl } from '../../parts/tControl';
import { stateCheckbox } from '../../parts/curveScene';
import type { LabDimension, LabState } from './labState';
import { LAB_HISTORY, defaultLabState, withLabBasis } from './labState';
import { labParams, parseLabParams } from './labUrl';
import { createLabBench, loadSpaceWorkbench } from './labBench';

export const scene = defineScene<LabState, unknown>({
  intro: [
    'Free play with one curve $\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{M}\\,\\mathbf{G}$ in any basis: switch it and the shape stays, while $\\mathbf{G}$ and $\\mathbf{M}$ change.',
  ],
  practice: [{ kind: 'matching', label: 'match a curve' }],
  parse: parseLabParams,
  // Reset keeps the basis and the dimension.
  defaults: (s) => defaultLabState(s.basis, s.dim),
  params: labParams,
  history: LAB_HISTORY,
  build({ store, frame, context, theme, disposer, controls, own }) {
    const basisSelect = h(
      'select',
      { id: 'lab-basis', class: 'select' },
      ...BASIS_IDS.map((id) => h('option', { value: id, text: basis(id).name })),
    );
    basisSelect.value = store.get().basis;
    const dimension = dimensionSwitch(store, disposer);
    const velocity = stateCheckbox(store, disposer, 'Velocity', 'showVelocity');
    const hull = stateCheckbox(store, disposer, 'Convex hull', 'showHull');
    const compare = h('input', { type: 'checkbox' });
    const tControl = own(createTControl(store));
    controls(
      dimension.element,
      h(
        'div',
        { class: 'control' },
        h('label', { for: 'lab-basis', class: 'control-label', text: 'Basis' }),
        basisSelect,
      ),
      tControl.element,
      velocity.label,
      hull.label,
      h('label', { class: 'check' }, compare, ' Compare families'),
    );
    const syncHull = (): void => {
      // The hull property belongs to bases whose geometry is all points, drawn in the plane.
      const noHull = store.get().basis === 'hermite' || bench.dim() === 3;
      hull.input.disabled = noHull;
      hull.label.classList.toggle('disabled', noHull);
    };
    const bench = own(
      createLabBench({
        store,
        theme,
        host: frame.body,
        compare: () => compare.checked,
        // The switch and the hull follow the workbench shown, not one still on its way.
        shown(dim) {
          dimension.show(dim);
          syncHull();
        },
        busy: (on) => dimension.busy(on),
        notify: (messages) => context.notify(messages),
      }),
    );
    const sync = (s: LabState): void => {
      if (basisSelect.value !== s.basis) basisSelect.value = s.basis;
      syncHull();
      void bench.show(s.dim);
    };
    // A dim=3 URL: the scene counts as mounted once its 3D view is in (SceneBuilt.ready).
    const ready = bench.show(store.get().dim);
    disposer.add(store.subscribe(sync));
    disposer.listen(basisSelect, 'change', () => {
      const id = basisSelect.value;
      if (BASIS_IDS.includes(id as BasisId)) store.set((s) => withLabBasis(s, id as BasisId));
    });
    disposer.listen(compare, 'change', () => bench.setCompare(compare.checked));
    // A basis switch copies its new TeX rather than typesetting it: the other bases' at idle.
    const stopWarming = warmTypesets(() => {
      const colors = theme.current().geometry;
      return BASIS_IDS.filter((id) => id !== store.get().basis).flatMap((id) => [
        ...basisPanelTex(basis(id), colors),
        ...legendTex(id, colors),
      ]);
    });
    disposer.add(stopWarming);
    return { fit: () => bench.fit(), ...(ready ? { ready } : {}) };
  },
});

/**
 * The `2D / 3D` switch: two buttons, the pressed one the dimension shown; 3D is busy while its
 * view is on its way. Pointing at 3D or focusing it starts fetching that view, before the click.
 */
function dimensionSwitch(
  store: Store<LabState>,
  disposer: Disposer,
): { element: HTMLElement; show(dim: LabDimension): void; busy(on: boolean): void } {
  const buttons = ([2, 3] as const).map((dim) => {
    const button = h('button', {
      type: 'button',
      class: 'chip',
      'data-dim': dim,
      'aria-pressed': 'false',
      text: `${dim}D`,
    });
    disposer.listen(button, 'click', () => store.set((s) => (s.dim === dim ? s : { ...s, dim })));
    return button;
  });
  const space = buttons[1]!;
  const warm = (): void => void loadSpaceWorkbench().catch(() => undefined);
  disposer.listen(space, 'pointerenter', warm);
  disposer.listen(space, 'focus', warm);
  const element = h(
    'div',
    { class: 'control lab-dim', role: 'group', 'aria-label': 'Dimension' },
    ...buttons,
  );
  return {
    element,
    show(dim) {
      // Called on every change of the state (each frame of a drag): write only what changed.
      buttons.forEach((b, i) => {
        const pressed = String(i + 2 === dim);
        if (b.getAttribute('aria-pressed') !== pressed) b.setAttribute('aria-pressed', pressed);
      });
    },
    busy(on) {
      if (on) space.setAttribute('aria-busy', 'true');
      else space.removeAttribute('aria-busy');
    },
  };
}
