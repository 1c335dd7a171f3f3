/**
 * What the single-curve scenes (lab, hermite, bezier) share with the embedded curve figure:
 * each scene's rules for reading a curve from a URL (so `?scene=hermite&g=…` and
 * `<curves-figure scene="hermite" g="…">` show the same curve), the Hermite scene's default
 * arch, and checkboxes bound to the state's display flags.
 */
import type { BasisId, GeometryVector } from '../../math';
import { basis } from '../../math';
import { Disposer, h } from '../kit/dom';
import type { Store } from '../kit/store';
import type { Parsed } from '../kit/urlState';
import { parseCurveParams } from '../kit/urlState';
import type { CurveFigureState } from './curveState';
import { defaultCurveState, withBasis } from './curveState';

/** An arch whose tangents are easy to read: P1 = (0, 0), P4 = (4, 0), R1 = (3, 6), R4 = (3, −6). */
export const HERMITE_DEFAULT: GeometryVector = [
  [0, 0],
  [4, 0],
  [3, 6],
  [3, -6],
];

export type CurveSceneId = 'lab' | 'hermite' | 'bezier';

export interface CurveSceneRules {
  /** The basis when the URL names none. */
  readonly fallbackBasis: BasisId;
  /** The one basis the scene shows, converting geometry given in another; none for the lab. */
  readonly fixedBasis?: BasisId;
  /** What that basis's G is called, for the message about a converted one. */
  readonly geometryName?: string;
  /** The state the scene opens in (and Reset puts back) for a basis. */
  defaults(id: BasisId): CurveFigureState;
}

const RULES: Readonly<Record<CurveSceneId, CurveSceneRules>> = {
  lab: { fallbackBasis: 'bezier', defaults: defaultCurveState },
  hermite: {
    fallbackBasis: 'hermite',
    fixedBasis: 'hermite',
    geometryName: 'Hermite geometry',
    defaults: (id) =>
      id === 'hermite'
        ? { ...defaultCurveState('hermite'), geometry: HERMITE_DEFAULT }
        : defaultCurveState(id),
  },
  bezier: {
    fallbackBasis: 'bezier',
    fixedBasis: 'bezier',
    geometryName: 'Bezier points',
    defaults: (id) => ({ ...defaultCurveState(id), showHull: true, showVelocity: false }),
  },
};

export const curveSceneRules = (scene: CurveSceneId): CurveSceneRules => RULES[scene];

/**
 * The state a single-curve scene opens in for a URL: its defaults for whatever the URL lacks
 * or garbles, and polite messages. The Hermite scene is Hermite by definition (it reads no
 * `basis`); a scene with a basis of its own shows G given in another as the same curve.
 */
export function parseCurveScene(
  scene: CurveSceneId,
  params: URLSearchParams,
): Parsed<CurveFigureState> {
  const rules = RULES[scene];
  const own = new URLSearchParams(params);
  if (scene === 'hermite') own.delete('basis');
  const parsed = parseCurveParams(own);
  const { basis: id = rules.fallbackBasis, geometry, t } = parsed.value;
  const base = rules.defaults(id);
  const state = { ...base, geometry: geometry ?? base.geometry, t: t ?? base.t };
  const fixed = rules.fixedBasis;
  if (!fixed || state.basis === fixed) return { value: state, messages: parsed.messages };
  const converted =
    own.get('g') === null
      ? []
      : [
          `The geometry was given in ${basis(state.basis).name} terms; it is shown as the same curve’s ${rules.geometryName}.`,
        ];
  return { value: withBasis(state, fixed), messages: [...parsed.messages, ...converted] };
}

/** A labelled checkbox bound to a boolean of the state. */
export function stateCheckbox<S extends CurveFigureState>(
  store: Store<S>,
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
