/**
 * Scene `hermite`: the lecture's first basis. Endpoints P1, P4 and tangents
 * R1, R4 to drag; the blending functions with a t cursor; every factor of
 * Q(t) = T · M_h · G_h live.
 */
import type { CurveFigureState } from '../../parts/curveState';
import { CURVE_HISTORY, defaultCurveState } from '../../parts/curveState';
import { createCurveWorkbench } from '../../parts/curveWorkbench';
import { Disposer, h } from '../../kit/dom';
import type { Scene } from '../../kit/scene';
import { addControl, createSceneFrame } from '../../kit/sceneFrame';
import { createStore } from '../../kit/store';
import { createTControl } from '../../parts/tControl';
import { storeHistory } from '../../kit/undo';
import { curveParams } from '../../kit/urlState';
import { HERMITE_DEFAULT, initialCurveState, stateCheckbox } from '../../parts/curveScene';

const hermiteDefaults = (): CurveFigureState => ({
  ...defaultCurveState('hermite'),
  geometry: HERMITE_DEFAULT,
});

export const hermiteScene: Scene = {
  id: 'hermite',
  title: 'Hermite curves',
  summary:
    'Endpoints P1, P4 and tangents R1, R4; the blending functions and the live matrices T, M_h, G_h.',
  mount(host, context) {
    const disposer = new Disposer();
    // This scene is Hermite by definition: a `basis` in its URL is not asked for.
    const params = new URLSearchParams(context.params);
    params.delete('basis');
    const { state, messages } = initialCurveState(params, 'hermite', hermiteDefaults);
    context.notify(messages);
    const store = createStore(state);
    disposer.add(() => store.destroy());
    const history = storeHistory(store, CURVE_HISTORY);
    disposer.add(() => history.destroy());

    const frame = createSceneFrame({
      title: 'Hermite curves',
      history,
      practice: [{ kind: 'hermite-point', label: 'a point Q(t)' }],
      intro: [
        'A Hermite segment is fixed by its endpoints $P_1, P_4$ and the tangent vectors $R_1, R_4$ there: $\\mathbf{Q}(t) = \\mathbf{T}\\cdot\\mathbf{M}_h\\cdot\\mathbf{G}_h$.',
        'Drag a tangent handle and watch one row of $\\mathbf{G}_h$ change — and with it all of $\\mathbf{C} = \\mathbf{M}_h\\mathbf{G}_h$. The weight of $R_1$ and $R_4$ is small and can go negative: tangents pull, they are not visited.',
      ],
      notes: [
        {
          text: "The slide writes $Q'(0) = [0\\;0\\;1\\;1]\\cdot\\mathbf{M}_h\\cdot\\mathbf{G}_h$. Since $\\mathbf{T}'(t) = [3t^2\\;2t\\;1\\;0]$, the row is $\\mathbf{T}'(0) = [0\\;0\\;1\\;0]$ — and only that row gives the $\\mathbf{M}_h$ shown here. (The constraints scene lets you try the slide's row.)",
        },
      ],
      onReset: () => {
        store.set(hermiteDefaults());
        requestAnimationFrame(() => bench.curve.fit());
      },
    });
    const tControl = createTControl(store);
    disposer.add(() => tControl.destroy());
    const velocity = stateCheckbox(store, disposer, 'Velocity', 'showVelocity');
    const compare = h('input', { type: 'checkbox' });
    disposer.listen(compare, 'change', () => bench.setCompare(compare.checked));
    addControl(
      frame,
      tControl.element,
      velocity.label,
      h('label', { class: 'check' }, compare, ' Compare with Bernstein'),
    );

    const bench = createCurveWorkbench(store);
    disposer.add(() => bench.destroy());
    frame.body.append(bench.element);
    host.append(frame.element);

    const sync = (s: CurveFigureState): void => {
      const p = curveParams(s.basis, s.geometry, s.t);
      context.setParams({ g: p.g ?? '', t: p.t ?? '' });
    };
    disposer.add(store.subscribe(sync));

    return {
      history,
      destroy() {
        disposer.dispose();
        frame.element.remove();
      },
    };
  },
};
