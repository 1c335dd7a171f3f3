/**
 * The lab: one curve, any basis. Switching basis converts G so the shape stays
 * put; the handles, the blending functions and the matrices change around it.
 */
import { BASIS_IDS, basis } from '../../../math';
import type { BasisId } from '../../../math';
import { createCurveWorkbench } from '../../parts/curveWorkbench';
import type { CurveFigureState } from '../../parts/curveState';
import { CURVE_HISTORY, defaultCurveState, withBasis } from '../../parts/curveState';
import { Disposer, h } from '../../kit/dom';
import type { Scene } from '../../kit/scene';
import { addControl, createSceneFrame } from '../../kit/sceneFrame';
import { createStore } from '../../kit/store';
import { createTControl } from '../../parts/tControl';
import { storeHistory } from '../../kit/undo';
import { curveParams } from '../../kit/urlState';
import { initialCurveState, stateCheckbox } from '../../parts/curveScene';

export const labScene: Scene = {
  id: 'lab',
  title: 'Lab',
  summary:
    'Free play: one curve in any basis; switch bases and the shape stays while G is converted.',
  mount(host, context) {
    const disposer = new Disposer();
    const { state, messages } = initialCurveState(context.params, 'bezier');
    context.notify(messages);
    const store = createStore(state);
    disposer.add(() => store.destroy());
    const history = storeHistory(store, CURVE_HISTORY);
    disposer.add(() => history.destroy());

    const basisSelect = h(
      'select',
      { id: 'lab-basis', class: 'select' },
      ...BASIS_IDS.map((id) => h('option', { value: id, text: basis(id).name })),
    );
    basisSelect.value = state.basis;
    const velocity = stateCheckbox(store, disposer, 'Velocity', 'showVelocity');
    const hull = stateCheckbox(store, disposer, 'Convex hull', 'showHull');
    const compare = h('input', { type: 'checkbox' });
    const tControl = createTControl(store);
    disposer.add(() => tControl.destroy());
    // A heading and one line, as every scene has; Reset keeps the basis, as before.
    const frame = createSceneFrame({
      title: this.title,
      history,
      practice: [{ kind: 'matching', label: 'match a curve' }],
      intro: [
        'Free play with one curve $\\mathbf{Q}(t) = \\mathbf{T}\\,\\mathbf{M}\\,\\mathbf{G}$ in any basis: switch it and the shape stays, while $\\mathbf{G}$ and $\\mathbf{M}$ change.',
      ],
      onReset: () => {
        store.set((s) => defaultCurveState(s.basis));
        requestAnimationFrame(() => bench.curve.fit());
      },
    });
    addControl(
      frame,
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
    const bench = createCurveWorkbench(store);
    disposer.add(() => bench.destroy());
    frame.body.append(bench.element);
    host.append(frame.element);

    const sync = (s: CurveFigureState): void => {
      if (basisSelect.value !== s.basis) basisSelect.value = s.basis;
      // The hull property belongs to bases whose geometry is all points.
      hull.input.disabled = s.basis === 'hermite';
      hull.label.classList.toggle('disabled', s.basis === 'hermite');
      context.setParams(curveParams(s.basis, s.geometry, s.t));
    };
    sync(state);
    disposer.add(store.subscribe(sync));

    disposer.listen(basisSelect, 'change', () => {
      const id = basisSelect.value;
      if (BASIS_IDS.includes(id as BasisId)) store.set((s) => withBasis(s, id as BasisId));
    });
    disposer.listen(compare, 'change', () => bench.setCompare(compare.checked));

    return {
      history,
      destroy() {
        disposer.dispose();
        frame.element.remove();
      },
    };
  },
};
