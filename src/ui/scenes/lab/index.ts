/**
 * The lab: one curve, any basis. Switching basis converts G so the shape stays
 * put; the handles, the blending functions and the matrices change around it.
 */
import { BASIS_IDS, basis } from '../../../math';
import type { BasisId } from '../../../math';
import { createCurveWorkbench } from '../../parts/curveWorkbench';
import type { CurveFigureState } from '../../parts/curveState';
import { CURVE_HISTORY, defaultCurveState, withBasis } from '../../parts/curveState';
import { h } from '../../kit/dom';
import { defineScene } from '../../kit/scene';
import { createTControl } from '../../parts/tControl';
import { curveParams } from '../../kit/urlState';
import { parseCurveScene, stateCheckbox } from '../../parts/curveScene';

export const scene = defineScene<CurveFigureState>({
  intro: [
    'Free play with one curve $\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{M}\\,\\mathbf{G}$ in any basis: switch it and the shape stays, while $\\mathbf{G}$ and $\\mathbf{M}$ change.',
  ],
  parse: (params) => parseCurveScene('lab', params),
  // Reset keeps the basis.
  defaults: (s) => defaultCurveState(s.basis),
  params: (s) => curveParams(s.basis, s.geometry, s.t),
  history: CURVE_HISTORY,
  build({ store, frame, theme, disposer, controls, own }) {
    const basisSelect = h(
      'select',
      { id: 'lab-basis', class: 'select' },
      ...BASIS_IDS.map((id) => h('option', { value: id, text: basis(id).name })),
    );
    basisSelect.value = store.get().basis;
    const velocity = stateCheckbox(store, disposer, 'Velocity', 'showVelocity');
    const hull = stateCheckbox(store, disposer, 'Convex hull', 'showHull');
    const compare = h('input', { type: 'checkbox' });
    const tControl = own(createTControl(store));
    controls(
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
    const bench = own(createCurveWorkbench(store, theme));
    frame.body.append(bench.element);

    const sync = (s: CurveFigureState): void => {
      if (basisSelect.value !== s.basis) basisSelect.value = s.basis;
      // The hull property belongs to bases whose geometry is all points.
      hull.input.disabled = s.basis === 'hermite';
      hull.label.classList.toggle('disabled', s.basis === 'hermite');
    };
    sync(store.get());
    disposer.add(store.subscribe(sync));
    disposer.listen(basisSelect, 'change', () => {
      const id = basisSelect.value;
      if (BASIS_IDS.includes(id as BasisId)) store.set((s) => withBasis(s, id as BasisId));
    });
    disposer.listen(compare, 'change', () => bench.setCompare(compare.checked));
    return { fit: () => bench.curve.fit() };
  },
});
