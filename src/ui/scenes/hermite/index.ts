/**
 * Scene `hermite`: the lecture's first basis. Endpoints P1, P4 and tangents
 * R1, R4 to drag; the blending functions with a t cursor; every factor of
 * Q(t) = T · M_h · G_h live.
 */
import type { CurveFigureState } from '../../parts/curveState';
import { CURVE_HISTORY } from '../../parts/curveState';
import { createCurveWorkbench } from '../../parts/curveWorkbench';
import { appendChildren, h } from '../../kit/dom';
import { defineScene } from '../../kit/scene';
import { createTControl } from '../../parts/tControl';
import { curveParams } from '../../kit/urlState';
import { curveSceneRules, parseCurveScene, stateCheckbox } from '../../parts/curveScene';
import { onScreen } from '../../kit/texText';

export const scene = defineScene<CurveFigureState>({
  intro: [
    'A Hermite segment is fixed by its endpoints $P_1, P_4$ and the tangent vectors $R_1, R_4$ there: $\\mathbf{Q}(t) = \\mathbf{T}\\cdot\\mathbf{M}_h\\cdot\\mathbf{G}_h$.',
    [
      onScreen(
        'Drag a tangent handle and watch one row of $\\mathbf{G}_h$ change',
        'A tangent handle is one row of $\\mathbf{G}_h$: moving it changes that row',
      ),
      ' — and with it all of $\\mathbf{C} = \\mathbf{M}_h\\mathbf{G}_h$. The weight of $R_1$ and $R_4$ is small and can go negative: tangents pull, they are not visited.',
    ],
  ],
  notes: [
    {
      text: "The slide writes $Q'(0) = [0\\;0\\;1\\;1]\\cdot\\mathbf{M}_h\\cdot\\mathbf{G}_h$. Since $\\mathbf{T}'(t) = [3t^2\\;2t\\;1\\;0]$, the row is $\\mathbf{T}'(0) = [0\\;0\\;1\\;0]$ — and only that row gives the $\\mathbf{M}_h$ shown here. (The constraints scene lets you try the slide's row.)",
    },
  ],
  practice: [{ kind: 'hermite-point', label: 'a point Q(t)' }],
  // This scene is Hermite by definition: a `basis` in its URL is not asked for.
  parse: (params) => parseCurveScene('hermite', params),
  defaults: () => curveSceneRules('hermite').defaults('hermite'),
  params(s) {
    const p = curveParams(s.basis, s.geometry, s.t);
    return { g: p.g ?? '', t: p.t ?? '' };
  },
  paramsOnOpen: false,
  history: CURVE_HISTORY,
  build({ store, frame, theme, disposer, controls, own }) {
    const tControl = own(createTControl(store));
    const velocity = stateCheckbox(store, disposer, 'Velocity', 'showVelocity');
    const compare = h('input', { type: 'checkbox' });
    const bench = own(createCurveWorkbench(store, theme));
    disposer.listen(compare, 'change', () => bench.setCompare(compare.checked));
    controls(
      tControl.element,
      velocity.label,
      h('label', { class: 'check' }, compare, ' Compare with Bernstein'),
    );
    appendChildren(frame.body, bench.element);
    return { fit: () => bench.curve.fit() };
  },
});
