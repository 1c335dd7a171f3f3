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
import { appendChildren, h } from '../../kit/dom';
import { defineScene } from '../../kit/scene';
import type { Store } from '../../kit/store';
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
import type { Disposer } from '../../kit/dom';

export const scene = defineScene({
  intro: [
    "Each constraint is a row — $\\mathbf{T}(t)$, $\\mathbf{T}'(t)$ or $\\mathbf{T}''(t)$ at its $t$ — times $\\mathbf{M}\\mathbf{G}$. Stack four: $\\mathbf{A}\\mathbf{M}\\mathbf{G} = \\mathbf{G}$, so $\\mathbf{M} = \\mathbf{A}^{-1}$, computed here in exact fractions.",
    'Change one and the curve keeps its shape while $\\mathbf{G}$ takes on the new meaning; four that repeat each other determine no cubic.',
  ],
  practice: [
    { kind: 'constraint-row', label: 'a constraint as a row' },
    { kind: 'basis-matrix', label: 'M from four constraints' },
  ],
  parse: parseConstraintsParams,
  defaults: defaultState,
  params(s) {
    const params: Record<string, string> = {
      c: slotsParam(s.slots),
      g: curveParams('hermite', s.geometry, 0).g ?? '',
    };
    if (s.step > 0) params.step = String(s.step);
    return params;
  },
  // Undo tracks the constraints and G (with the curve they last made); the Gauss-Jordan
  // step shown is how one reads them, and starts again at 0 for other constraints.
  history: {
    pick: (s: ConstraintsState) => ({ slots: s.slots, geometry: s.geometry, curve: s.curve }),
    put: (s, v) => ({ ...s, ...v, step: sameSlots(s.slots, v.slots) ? s.step : 0 }),
    describe: (a, b) => (sameSlots(a.slots, b.slots) ? 'change' : 'change the constraints'),
  },
  build({ store, frame, theme, disposer, controls, own }) {
    frame.element.classList.add('cs-scene');
    controls(presetButtons(store, disposer));
    const picker = own(createSlotPicker(store));
    const inversion = own(createInversionView(store));
    const curve = own(createBasisCurve(store, theme));
    const steps = own(createStepsView(store));
    const plot = own(createBasisPlot(store, theme));
    const geometry = own(createGeometryRows(store));
    appendChildren(
      frame.body,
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
    return { fit: () => curve.fit() };
  },
});

/** The constraint sets to try, one button each, pressed while it is the set shown. */
function presetButtons(store: Store<ConstraintsState>, disposer: Disposer): HTMLElement {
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
  const sync = (s: ConstraintsState): void => {
    for (const { p, button } of presets)
      button.setAttribute('aria-pressed', String(sameSlots(s.slots, p.slots)));
  };
  sync(store.get());
  disposer.add(store.subscribe(sync));
  return h(
    'div',
    { class: 'control cs-presets', role: 'group', 'aria-label': 'Constraint sets to try' },
    h('span', { class: 'control-label', text: 'Try' }),
    ...presets.map((x) => x.button),
  );
}
