/**
 * A single-curve figure for embedding (scenes lab, hermite, bezier): the
 * curve lab's parts — curve view, blending plot, live matrices, geometry
 * table, controls — composed around one store, showing the parts asked for.
 * Each scene keeps the rules its app URL has (parts/curveScene.ts), so
 * `?scene=hermite&g=…` and `<curves-figure scene="hermite" g="…">` show the
 * same figure.
 */
import type { BasisId } from '../math';
import { BASIS_IDS, basis } from '../math';
import { createBlendingPlot } from '../ui/parts/blendingPlot';
import type { CurveFigureState } from '../ui/parts/curveState';
import { CURVE_HISTORY, DEFAULT_T, withBasis } from '../ui/parts/curveState';
import type { CurveView } from '../ui/parts/curveView';
import { createCurveView } from '../ui/parts/curveView';
import { Disposer, h } from '../ui/kit/dom';
import type { FigureTheme } from '../ui/kit/figureTheme';
import { createGeometryTable } from '../ui/parts/geometryTable';
import { createMatrixPanel } from '../ui/parts/matrixPanel';
import type { CurveSceneId, CurveSceneRules } from '../ui/parts/curveScene';
import { curveSceneRules, parseCurveScene, stateCheckbox } from '../ui/parts/curveScene';
import type { Store } from '../ui/kit/store';
import { createStore } from '../ui/kit/store';
import { createTControl } from '../ui/parts/tControl';
import type { UndoHistory } from '../ui/kit/undoHistory';
import { createHistoryControls, storeHistory, watchGestures } from '../ui/kit/undo';
import { undoShortcut } from '../ui/kit/undoKeys';
import { parseCurveParams, quote } from '../ui/kit/urlState';
import type { PartName } from '../ui/shell/exportSnippets';
import { CURVE_FIGURE_SCENES } from '../ui/shell/exportSnippets';

export const CURVE_SCENES: readonly CurveSceneId[] = CURVE_FIGURE_SCENES;

export const isCurveScene = (id: string): id is CurveSceneId =>
  (CURVE_SCENES as readonly string[]).includes(id);

/** The toolbar's name, "<title> controls". */
const TITLES: Readonly<Record<CurveSceneId, string>> = {
  lab: 'Curve lab',
  hermite: 'Hermite curve',
  bezier: 'Bezier curve',
};

export interface CurveFigure {
  readonly element: HTMLElement;
  readonly store: Store<CurveFigureState>;
  /** The curve view, when the `curve` part shows (exports draw it). */
  readonly view: CurveView | undefined;
  /** The element holding the `[data-matrix]` factors, when the `matrices` part shows. */
  readonly matrices: HTMLElement | undefined;
  /** Applies a changed attribute; returns polite messages about what was ignored. */
  apply(name: 'basis' | 'g' | 't', value: string | null): string[];
  destroy(): void;
}

/**
 * Defers a table's updates while one of its inputs has focus inside a shadow
 * root: the table asks `document.activeElement`, which there is the shadow
 * host, and would otherwise rewrite "1." to "1" under the reader's cursor.
 * Its blur handler shows the latest numbers when focus leaves.
 */
function deferWhileTyping<S>(store: Store<S>, region: () => HTMLElement | undefined): Store<S> {
  return {
    ...store,
    subscribe(listener) {
      return store.subscribe((s, prev) => {
        const el = region();
        const root = el?.getRootNode();
        const active = root instanceof ShadowRoot ? root.activeElement : null;
        if (el && active instanceof HTMLInputElement && el.contains(active)) return;
        listener(s, prev);
      });
    },
  };
}

/**
 * The blending plot writes its legend (four typeset rows) on its first draw,
 * which waits for the canvas's first ResizeObserver callback: the figure would
 * grow by those rows after it was laid out. A t that differs for one
 * synchronous flush makes the plot draw, and so write the legend, now; the
 * state is then put back as it was. (A plot that built its legend when
 * created would need none of this.)
 */
function primeBlendingLegend(store: Store<CurveFigureState>): void {
  const s = store.get();
  store.set({ ...s, t: s.t === 0 ? 1 : 0 });
  store.flush();
  store.set(s);
  store.flush();
}

/** What the pieces of one figure share. */
interface FigureParts {
  readonly scene: CurveSceneId;
  readonly rules: CurveSceneRules;
  readonly store: Store<CurveFigureState>;
  readonly history: UndoHistory;
  readonly disposer: Disposer;
  readonly theme: FigureTheme;
  /** The page's attributes, for Reset. */
  readonly params: URLSearchParams;
  view?: CurveView;
}

export function createCurveFigure(
  scene: CurveSceneId,
  params: URLSearchParams,
  parts: ReadonlySet<PartName>,
  notify: (messages: readonly string[]) => void,
  theme: FigureTheme,
): CurveFigure {
  const disposer = new Disposer();
  const initial = parseCurveScene(scene, params);
  notify(initial.messages);
  const store = createStore(initial.value);
  disposer.add(() => store.destroy());
  // Undo as in the app's scene: moves, typed values, a basis switch and Reset are steps.
  const history = storeHistory(store, CURVE_HISTORY);
  disposer.add(() => history.destroy());
  const figure: FigureParts = {
    scene,
    rules: curveSceneRules(scene),
    store,
    history,
    disposer,
    theme,
    params,
  };

  const element = h('div', { class: 'cf-figure', 'data-figure': scene });
  disposer.add(watchGestures(element, history));
  // Ctrl+Z from inside this figure undoes in it (a page may embed several).
  disposer.listen(element, 'keydown', (e) => {
    const action = undoShortcut(e as KeyboardEvent);
    if (!action) return;
    e.preventDefault();
    history[action]();
  });
  if (parts.has('controls')) element.append(controls(figure));
  const grid = figureGrid(figure, parts);
  if (grid.element.childElementCount) element.append(grid.element);

  return {
    element,
    store,
    view: figure.view,
    matrices: grid.matrices,
    apply: (name, value) => applyAttribute(figure, name, value),
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}

/** The parts asked for: the curve beside the plot and table, the matrices under them. */
function figureGrid(
  figure: FigureParts,
  parts: ReadonlySet<PartName>,
): { element: HTMLElement; matrices: HTMLElement | undefined } {
  const { store, disposer, theme } = figure;
  const grid = h('div', { class: 'cf-grid' });
  const side = h('div', { class: 'cf-side' });
  if (parts.has('curve')) {
    const b = basis(store.get().basis);
    const view = createCurveView(store, {
      label: `${b.name} curve: drag the handles, or focus one and use the arrow keys`,
      theme,
    });
    figure.view = view;
    disposer.add(() => view.destroy());
    grid.append(h('div', { class: 'cf-curve' }, view.element));
  }
  if (parts.has('plot')) {
    const plot = createBlendingPlot(store, theme);
    disposer.add(() => plot.destroy());
    side.append(plot.element);
    primeBlendingLegend(store);
  }
  if (parts.has('table')) {
    const ref: { table?: HTMLElement } = {};
    const table = createGeometryTable(deferWhileTyping(store, () => ref.table));
    ref.table = table.element;
    disposer.add(() => table.destroy());
    side.append(table.element);
  }
  if (side.childElementCount) grid.append(side);
  // Side by side only when there is both a picture and something to put beside it.
  grid.classList.toggle('two-up', Boolean(figure.view) && side.childElementCount > 0);

  let matrices: HTMLElement | undefined;
  if (parts.has('matrices')) {
    const panel = createMatrixPanel(store, theme);
    disposer.add(() => panel.destroy());
    matrices = panel.element;
    grid.append(h('div', { class: 'cf-matrices' }, panel.element));
  }
  return { element: grid, matrices };
}

/** The toolbar: the basis (the lab only), t, the toggles, Undo, Redo and Reset. */
function controls(figure: FigureParts): HTMLElement {
  const { store, disposer, rules } = figure;
  const tControl = createTControl(store);
  disposer.add(() => tControl.destroy());
  const bar = h('div', {
    class: 'toolbar',
    role: 'toolbar',
    'aria-label': `${TITLES[figure.scene]} controls`,
  });
  if (!rules.fixedBasis) bar.append(basisControl(store, disposer));
  bar.append(tControl.element);
  bar.append(stateCheckbox(store, disposer, 'Velocity', 'showVelocity').label);
  if (rules.fixedBasis !== 'hermite') {
    const hull = stateCheckbox(store, disposer, 'Convex hull', 'showHull');
    const sync = (s: CurveFigureState): void => {
      // The hull property belongs to bases whose geometry is all points.
      hull.input.disabled = s.basis === 'hermite';
      hull.label.classList.toggle('disabled', s.basis === 'hermite');
    };
    sync(store.get());
    disposer.add(store.subscribe(sync));
    bar.append(hull.label);
  }
  // Reset goes back to what the page asked for (its attributes or URL), not to the app's defaults.
  const buttons = createHistoryControls(figure.history, {
    onReset: () => {
      store.set(parseCurveScene(figure.scene, figure.params).value);
      requestAnimationFrame(() => figure.view?.fit());
    },
  });
  disposer.add(() => buttons.destroy());
  bar.append(buttons.element);
  return bar;
}

function basisControl(store: Store<CurveFigureState>, disposer: Disposer): HTMLElement {
  const select = h(
    'select',
    { class: 'select', 'aria-label': 'Basis' },
    ...BASIS_IDS.map((id) => h('option', { value: id, text: basis(id).name })),
  );
  select.value = store.get().basis;
  disposer.listen(select, 'change', () => {
    const id = select.value;
    if ((BASIS_IDS as readonly string[]).includes(id))
      store.set((s) => withBasis(s, id as BasisId));
  });
  disposer.add(
    store.subscribe((s) => {
      if (select.value !== s.basis) select.value = s.basis;
    }),
  );
  return h(
    'label',
    { class: 'control' },
    h('span', { class: 'control-label', text: 'Basis' }),
    select,
  );
}

/** A changed `basis`, `g` or `t` attribute, read as the URL's; the messages for what was ignored. */
function applyAttribute(
  figure: FigureParts,
  name: 'basis' | 'g' | 't',
  value: string | null,
): string[] {
  const { store, rules } = figure;
  const s = store.get();
  if (name === 't') {
    if (value === null) {
      store.set({ ...s, t: DEFAULT_T });
      return [];
    }
    const parsed = parseCurveParams(new URLSearchParams({ t: value }));
    if (parsed.value.t !== undefined) store.set({ ...s, t: parsed.value.t });
    return [...parsed.messages];
  }
  if (name === 'g') {
    if (value === null) {
      store.set({ ...s, geometry: rules.defaults(s.basis).geometry });
      return [];
    }
    const parsed = parseCurveParams(new URLSearchParams({ g: value }));
    if (parsed.value.geometry) store.set({ ...s, geometry: parsed.value.geometry });
    return [...parsed.messages];
  }
  // basis: the lab switches (the shape stays, G is converted); the lecture scenes keep theirs.
  if (rules.fixedBasis) {
    return value === null || value === rules.fixedBasis
      ? []
      : [
          `This figure shows the ${basis(rules.fixedBasis).name} form; basis=${quote(value)} was ignored.`,
        ];
  }
  const target = value ?? rules.fallbackBasis;
  const parsed = parseCurveParams(new URLSearchParams({ basis: target }));
  if (parsed.value.basis) store.set(withBasis(s, parsed.value.basis));
  return [...parsed.messages];
}
