/**
 * Scene `constraints`: the lecture's general procedure. Four constraints become four rows
 * of A; M = A^-1 is computed exactly, one Gauss-Jordan step at a time; the basis draws its
 * curve and blending functions at once. Singular choices are explained, not crashed on.
 *
 * URL: `c=v0,v1,d0,d1` — one token per slot: v (value Q), d (velocity Q′) or dd (second
 * derivative Q″) followed by t (0, 1/3, 0.25 …), or `slide` for the slide's row [0 0 1 1];
 * the written form `c=Q(0),Q(1),Q'(0),Q'(1)` is read too. `g=x1,y1;…;x4,y4` holds G in the
 * slots' order, `step=k` the Gauss-Jordan step shown.
 */
import './constraints.css';
import { Disposer, h } from '../../kit/dom';
import type { Scene } from '../../kit/scene';
import { addControl, createSceneFrame } from '../../kit/sceneFrame';
import { createStore } from '../../kit/store';
import { storeHistory } from '../../kit/undo';
import { curveParams } from '../../kit/urlState';
import { createBasisCurve } from './basisCurve';
import { createBasisPlot } from './basisPlot';
import { PRESETS, sameSlots, slotsParam } from './constraintSet';
import { createGeometryRows } from './geometryRows';
import { parseConstraintsParams } from './urlParams';
import { createInversionView } from './inversionView';
import { createSlotPicker } from './slotPicker';
import { createStepsView } from './stepsView';
import type { ConstraintsState } from './state';
import { defaultState, withSlots } from './state';

export const constraintsScene: Scene = {
  id: 'constraints',
  title: 'From constraints to a basis matrix',
  summary:
    'Pick four constraints; see each as a row of A, and M = A⁻¹ computed exactly in fractions.',
  mount(host, context) {
    const disposer = new Disposer();
    const { state, messages } = parseConstraintsParams(context.params);
    context.notify(messages);
    const store = createStore(state);
    disposer.add(() => store.destroy());
    // Undo tracks the constraints and G (with the curve they last made); the Gauss-Jordan
    // step shown is how one reads them, and starts again at 0 for other constraints.
    const history = storeHistory(store, {
      pick: (s) => ({ slots: s.slots, geometry: s.geometry, curve: s.curve }),
      put: (s, v) => ({ ...s, ...v, step: sameSlots(s.slots, v.slots) ? s.step : 0 }),
      describe: (a, b) => (sameSlots(a.slots, b.slots) ? 'change' : 'change the constraints'),
    });
    disposer.add(() => history.destroy());

    const frame = createSceneFrame({
      title: this.title,
      history,
      practice: [
        { kind: 'constraint-row', label: 'a constraint as a row' },
        { kind: 'basis-matrix', label: 'M from four constraints' },
      ],
      intro: [
        "Each constraint is a row — $\\mathbf{T}(t)$, $\\mathbf{T}'(t)$ or $\\mathbf{T}''(t)$ at its $t$ — times $\\mathbf{M}\\mathbf{G}$. Stack four: $\\mathbf{A}\\mathbf{M}\\mathbf{G} = \\mathbf{G}$, so $\\mathbf{M} = \\mathbf{A}^{-1}$, computed here in exact fractions.",
        'Change one and the curve keeps its shape while $\\mathbf{G}$ takes on the new meaning; four that repeat each other determine no cubic.',
      ],
      onReset: () => {
        store.set(defaultState());
        requestAnimationFrame(() => curve.fit());
      },
    });
    frame.element.classList.add('cs-scene');

    const presets = PRESETS.map((p) => {
      const button = h('button', {
        type: 'button',
        class: 'chip cs-preset',
        'aria-pressed': 'false',
        'data-preset': p.id,
        text: p.label,
      });
      disposer.listen(button, 'click', () => store.set((s) => withSlots(s, p.slots)));
      return { p, button };
    });
    addControl(
      frame,
      h(
        'div',
        { class: 'control cs-presets', role: 'group', 'aria-label': 'Constraint sets to try' },
        h('span', { class: 'control-label', text: 'Try' }),
        ...presets.map((x) => x.button),
      ),
    );

    const picker = createSlotPicker(store);
    const inversion = createInversionView(store);
    const curve = createBasisCurve(store);
    const steps = createStepsView(store);
    const plot = createBasisPlot(store);
    const geometry = createGeometryRows(store);

    frame.body.append(
      h(
        'div',
        { class: 'cs-grid' },
        h('div', { class: 'cs-area-slots' }, picker.element),
        h('div', { class: 'cs-area-matrices' }, inversion.element),
        h('div', { class: 'cs-area-curve' }, curve.element),
        h('div', { class: 'cs-area-steps' }, steps.element),
        h('div', { class: 'cs-area-side' }, plot.element, geometry.element),
      ),
    );
    host.append(frame.element);

    const sync = (s: ConstraintsState): void => {
      for (const { p, button } of presets)
        button.setAttribute('aria-pressed', String(sameSlots(s.slots, p.slots)));
      const params: Record<string, string> = {
        c: slotsParam(s.slots),
        g: curveParams('hermite', s.geometry, 0).g ?? '',
      };
      if (s.step > 0) params.step = String(s.step);
      context.setParams(params);
    };
    sync(state);
    disposer.add(store.subscribe(sync));

    return {
      history,
      destroy() {
        picker.destroy();
        inversion.destroy();
        curve.destroy();
        steps.destroy();
        plot.destroy();
        geometry.destroy();
        disposer.dispose();
        host.replaceChildren();
      },
    };
  },
};
