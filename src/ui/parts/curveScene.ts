/**
 * What the single-curve scenes (hermite, bezier, lab) and the embedded curve figure share:
 * reading a curve's state from a URL, the Hermite scene's default arch, and checkboxes bound
 * to the state's display flags.
 */
import type { BasisId, GeometryVector } from '../../math';
import { Disposer, h } from '../kit/dom';
import type { createStore } from '../kit/store';
import { parseCurveParams } from '../kit/urlState';
import type { CurveFigureState } from './curveState';
import { defaultCurveState } from './curveState';

/** An arch whose tangents are easy to read: P1 = (0, 0), P4 = (4, 0), R1 = (3, 6), R4 = (3, −6). */
export const HERMITE_DEFAULT: GeometryVector = [
  [0, 0],
  [4, 0],
  [3, 6],
  [3, -6],
];

/** The state a URL asks for, with defaults (for `fallbackBasis`) for whatever it lacks or garbles. */
export function initialCurveState(
  params: URLSearchParams,
  fallbackBasis: BasisId,
  defaults: (id: BasisId) => CurveFigureState = defaultCurveState,
): { state: CurveFigureState; messages: readonly string[] } {
  const parsed = parseCurveParams(params);
  const { basis: id = fallbackBasis, geometry, t } = parsed.value;
  const base = defaults(id);
  return {
    state: { ...base, geometry: geometry ?? base.geometry, t: t ?? base.t },
    messages: parsed.messages,
  };
}

/** A labelled checkbox bound to a boolean of the state. */
export function stateCheckbox(
  store: ReturnType<typeof createStore<CurveFigureState>>,
  disposer: Disposer,
  text: string,
  key: 'showVelocity' | 'showHull',
): { label: HTMLLabelElement; input: HTMLInputElement } {
  const input = h('input', { type: 'checkbox' });
  input.checked = store.get()[key];
  disposer.listen(input, 'change', () => store.set((s) => ({ ...s, [key]: input.checked })));
  disposer.add(store.subscribe((s) => (input.checked = s[key])));
  return { label: h('label', { class: 'check' }, input, ` ${text}`), input };
}
