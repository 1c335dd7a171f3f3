/**
 * Scene `spline`: the loftsman's spline. Lead ducks hold a strip of wood; the strip is the
 * natural cubic spline through them — one cubic between neighbouring ducks, C2 at every
 * duck, Q″ = 0 at both free ends — which turns a physical artifact into one exact definition.
 */
import './spline.css';
import type { Matrix, Vec2 } from '../../../math';
import { naturalSpline } from '../../../math';
import { appendChildren, h, setChildren } from '../../kit/dom';
import type { SceneKit } from '../../kit/scene';
import { defineScene } from '../../kit/scene';
import { onScreen, screenWords, texParagraph } from '../../kit/texText';
import type { Plane } from '../../parts/plane';
import { createBench } from './bench';
import { createDuckTable } from './duckTable';
import type { SplineState } from './ducks';
import {
  MAX_DUCKS,
  MIN_DUCKS,
  defaultSplineState,
  duckLabel,
  insertDuck,
  parseSplineParams,
  removeDuck,
  splineParams,
} from './ducks';
import { createReadout } from './readout';
import { COMB_COLOR } from '../../../render/pictures/splineStrip';

export const scene = defineScene({
  intro: [
    'Before computers, a loftsman bent a thin strip of wood through lead weights called “ducks”, and it took a smooth shape, usually with second-order continuity.',
    "Here the strip is the natural cubic spline: one cubic between neighbouring ducks, equal position, velocity $Q'$ and acceleration $Q''$ where two pieces meet (C2), and $Q'' = 0$ at the free ends.",
    [
      onScreen(
        'Drag a duck (or Tab to one and use the arrow keys): the',
        'Wherever the ducks are, the',
      ),
      ' two sides of the readout stay equal.',
    ],
  ],
  parse: parseSplineParams,
  defaults: defaultSplineState,
  params: splineParams,
  // Undo tracks the ducks; the duck the readout describes and the comb are how one looks.
  history: {
    pick: (s: SplineState) => s.ducks,
    put: (s, ducks) => ({ ...s, ducks, selected: Math.min(s.selected, ducks.length - 1) }),
    describe: (a, b) =>
      b.length > a.length ? 'add a duck' : b.length < a.length ? 'remove a duck' : 'change',
  },
  build(kit) {
    const { store, frame, theme, disposer } = kit;
    const piecesFor = piecesCache();
    const bench = createBench(store, theme, piecesFor);
    const plane = kit.own(bench.plane);
    const buttons = duckButtons(kit, plane, piecesFor);
    const combInput = h('input', { type: 'checkbox' });
    disposer.listen(combInput, 'change', () =>
      store.set((s) => ({ ...s, comb: combInput.checked })),
    );
    kit.controls(buttons.element, h('label', { class: 'check' }, combInput, ' Curvature comb'));

    const legend = h('p', { class: 'curve-legend' });
    legend.style.setProperty('--comb-color', COMB_COLOR);
    const figure = h('figure', { class: 'part spline-figure' }, plane.element, legend, plane.live);
    // The readout and its duck picker.
    const picker = h('select', {
      class: 'select duck-picker',
      'aria-label': 'Duck for the readout',
    });
    const readout = createReadout(picker);
    const table = kit.own(createDuckTable(store, piecesFor));
    const side = h('div', { class: 'spline-side' }, readout.element, definition(), table.element);
    appendChildren(frame.body, h('div', { class: 'spline-grid' }, figure, side));

    // Focusing a duck (Tab, click, drag) makes it the readout's duck.
    disposer.listen(plane.element, 'focusin', (e) => {
      const label = (e.target as HTMLElement).closest<HTMLElement>('.handle')?.dataset.handle;
      const index = label ? Number(label.slice(1)) - 1 : -1;
      if (index >= 0 && index !== store.get().selected)
        store.set((s) => ({ ...s, selected: index }));
    });
    disposer.listen(picker, 'change', () => {
      const index = Number(picker.value);
      if (Number.isInteger(index)) store.set((s) => ({ ...s, selected: index }));
    });

    function sync(s: SplineState, previous?: SplineState): void {
      const n = s.ducks.length;
      plane.render();
      readout.update(piecesFor(s.ducks), s.selected, n);
      if (!previous || previous.ducks.length !== n) {
        setChildren(
          picker,
          ...s.ducks.map((_, i) => h('option', { value: String(i), text: duckLabel(i) })),
        );
        buttons.showCount(n);
      }
      if (picker.value !== String(s.selected)) picker.value = String(s.selected);
      buttons.showSelected(s.selected);
      combInput.checked = s.comb;
      if (!previous || previous.comb !== s.comb) showLegend(legend, s);
      table.show(s);
    }
    disposer.add(store.subscribe((s, previous) => sync(s, previous)));
    disposer.add(theme.onChange(() => bench.recolor()));
    sync(store.get());
    return { fit: () => plane.fit() };
  },
});

/** The pieces Q_1 … Q_{n-1} (power-basis C each), derived once per change of the ducks. */
function piecesCache(): (ducks: readonly Vec2[]) => Matrix[] {
  let piecesOf: readonly Vec2[] | undefined;
  let pieces: Matrix[] = [];
  return (ducks) => {
    if (ducks !== piecesOf) {
      pieces = naturalSpline(ducks);
      piecesOf = ducks;
    }
    return pieces;
  };
}

/** + Add duck (on the strip, after the chosen one), − Remove duck, and the count. */
function duckButtons(
  { store, disposer }: SceneKit<SplineState>,
  plane: Plane,
  piecesFor: (ducks: readonly Vec2[]) => Matrix[],
): { element: HTMLElement; showCount(n: number): void; showSelected(i: number): void } {
  const add = h('button', { type: 'button', class: 'chip', text: '+ Add duck' });
  const remove = h('button', { type: 'button', class: 'chip', text: '− Remove duck' });
  const count = h('output', { class: 'duck-count', 'aria-live': 'polite' });
  disposer.listen(add, 'click', () => {
    const s = store.get();
    if (s.ducks.length >= MAX_DUCKS) return;
    const { state, index } = insertDuck(s, piecesFor(s.ducks));
    store.set(state);
    plane.live.textContent = `Duck ${duckLabel(index)} added on the strip between ${duckLabel(index - 1)} and ${duckLabel(index + 1)}.`;
  });
  disposer.listen(remove, 'click', () => {
    const s = store.get();
    if (s.ducks.length <= MIN_DUCKS) return;
    store.set(removeDuck(s));
    plane.live.textContent = `Duck ${duckLabel(s.selected)} removed; the ducks after it are renumbered.`;
  });
  return {
    element: h('div', { class: 'control duck-buttons' }, add, remove, count),
    showCount(n) {
      count.textContent = `${n} ducks`;
      add.disabled = n >= MAX_DUCKS;
      remove.disabled = n <= MIN_DUCKS;
      add.title =
        n >= MAX_DUCKS
          ? `At most ${MAX_DUCKS} ducks by hand`
          : 'Add a duck on the strip after the chosen duck';
      remove.title =
        n <= MIN_DUCKS ? `The bench keeps at least ${MIN_DUCKS} ducks` : 'Remove the chosen duck';
    },
    showSelected(i) {
      remove.setAttribute('aria-label', `Remove duck ${duckLabel(i)}`);
    },
  };
}

function showLegend(legend: HTMLElement, s: SplineState): void {
  setChildren(
    legend,
    'Brown strip: the natural cubic spline. Grey weights: the ducks',
    screenWords(onScreen(' — drag one by its blue point')),
    '. Orange ring: the duck the readout describes; purple arrow: the strip’s velocity Q′ there, at a third of its length.',
    ...(s.comb
      ? [
          ' ',
          h('span', { class: 'comb-key', text: 'Green comb' }),
          ': curvature along the strip, drawn outward — it changes without a jump at every duck (C2) and falls to zero at both free ends.',
        ]
      : []),
  );
}

/** The spline as one exact definition, where the wood had none. */
function definition(): HTMLElement {
  return h(
    'section',
    { class: 'part spline-definition' },
    h('h2', { class: 'part-title', text: 'One exact definition' }),
    texParagraph(
      'A wooden strip bends its own way, and no drawing says exactly what its curve is. The spline is a definition instead, the same on every machine:',
    ),
    h(
      'ul',
      { class: 'definition-list' },
      h(
        'li',
        {},
        texParagraph('$Q_i(t) = T\\,M_h\\,[D_i;\\ D_{i+1};\\ R_i;\\ R_{i+1}]$ between neighbours;'),
      ),
      h('li', {}, texParagraph('C2 inside: $R_{i-1} + 4R_i + R_{i+1} = 3(D_{i+1} - D_{i-1})$;')),
      h(
        'li',
        {},
        texParagraph("free ends, $Q'' = 0$: $2R_1 + R_2 = 3(D_2 - D_1)$, and so at the last duck."),
      ),
    ),
    texParagraph('$n$ equations for the $n$ tangents $R_i$, and exactly one solution.'),
  );
}
