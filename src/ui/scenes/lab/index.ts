/**
 * The lab: one curve, any basis, in the plane or in space. Switching basis converts G so the
 * shape stays put; the handles, the blending functions and the matrices change around it. The
 * `2D / 3D` switch shows the same curve with G's z column (labState.ts): 4×3 in space.
 */
import './lab.css';
import { BASIS_IDS, basis } from '../../../math';
import type { BasisId } from '../../../math';
import { createCurveWorkbench } from '../../parts/curveWorkbench';
import type { Disposer } from '../../kit/dom';
import { h } from '../../kit/dom';
import type { FigureTheme } from '../../kit/figureTheme';
import { defineScene } from '../../kit/scene';
import type { Store } from '../../kit/store';
import { createTControl } from '../../parts/tControl';
import { stateCheckbox } from '../../parts/curveScene';
import type { LabDimension, LabState } from './labState';
import { LAB_HISTORY, defaultLabState, withLabBasis } from './labState';
import { labParams, parseLabParams } from './labUrl';
import type { LabWorkbench } from './spaceWorkbench';
import { createSpaceWorkbench } from './spaceWorkbench';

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
  build({ store, frame, theme, disposer, controls, own }) {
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
    let bench: LabWorkbench | undefined;
    let benchDim: LabDimension | undefined;
    const showBench = (dim: LabDimension): void => {
      if (dim === benchDim) return;
      const next = workbench(store, theme, dim);
      next.setCompare(compare.checked);
      if (bench) bench.element.replaceWith(next.element);
      else frame.body.append(next.element);
      bench?.destroy();
      bench = next;
      benchDim = dim;
    };
    disposer.add(() => bench?.destroy());

    const sync = (s: LabState): void => {
      if (basisSelect.value !== s.basis) basisSelect.value = s.basis;
      // The hull property belongs to bases whose geometry is all points, drawn in the plane.
      const noHull = s.basis === 'hermite' || s.dim === 3;
      hull.input.disabled = noHull;
      hull.label.classList.toggle('disabled', noHull);
      dimension.show(s.dim);
      showBench(s.dim);
    };
    sync(store.get());
    disposer.add(store.subscribe(sync));
    disposer.listen(basisSelect, 'change', () => {
      const id = basisSelect.value;
      if (BASIS_IDS.includes(id as BasisId)) store.set((s) => withLabBasis(s, id as BasisId));
    });
    disposer.listen(compare, 'change', () => bench?.setCompare(compare.checked));
    return { fit: () => bench?.fit() };
  },
});

/** The plane's workbench or the space one, for the lab's state. */
function workbench(store: Store<LabState>, theme: FigureTheme, dim: LabDimension): LabWorkbench {
  if (dim === 3) return createSpaceWorkbench(store, theme);
  const plane = createCurveWorkbench(store, theme);
  return {
    element: plane.element,
    setCompare: (on) => plane.setCompare(on),
    fit: () => plane.curve.fit(),
    destroy: () => plane.destroy(),
  };
}

/** The `2D / 3D` switch: two buttons, the pressed one the dimension shown. */
function dimensionSwitch(
  store: Store<LabState>,
  disposer: Disposer,
): { element: HTMLElement; show(dim: LabDimension): void } {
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
  };
}
