/**
 * Scene `spline`: the loftsman's spline. Lead ducks hold a strip of wood; the strip is the
 * natural cubic spline through them — one cubic between neighbouring ducks, C2 at every
 * duck, Q″ = 0 at both free ends — which turns a physical artifact into one exact definition.
 */
import './spline.css';
import type { Matrix, Vec2 } from '../../../math';
import { evaluate, naturalSpline, velocity } from '../../../math';
import { boundsOf } from '../../../render/camera';
import {
  COMB_COLOR,
  createStripPainter,
  drawChosenDuck,
  duckColors,
} from '../../../render/pictures/splineStrip';
import { Disposer, h } from '../../kit/dom';
import { bindNumberField } from '../../parts/numberField';
import { createPlane, fmtPoint } from '../../parts/plane';
import type { PlaneHandle } from '../../parts/plane';
import type { Scene } from '../../kit/scene';
import { addControl, createSceneFrame } from '../../kit/sceneFrame';
import { onSettingsChange, theme } from '../../kit/settings';
import { createStore } from '../../kit/store';
import { storeHistory } from '../../kit/undo';
import { texParagraph } from '../../kit/texText';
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
import { createReadout, duckSides, fmtVector } from './readout';

/** The strip's velocity Q′ at duck i: where piece i starts, or the last piece ends. */
function velocityAt(pieces: readonly Matrix[], i: number): Vec2 | undefined {
  const c = pieces[i] ?? pieces[i - 1];
  if (!c) return undefined;
  const v = velocity(c, pieces[i] ? 0 : 1);
  return [v[0] ?? 0, v[1] ?? 0];
}

/** Up to this many ducks, the text alternative names each one. */
const DESCRIBED_DUCKS = 12;

/** The bench in words: the ducks, and Q, Q′, Q″ of the strip at the chosen duck. */
function describeSpline(s: SplineState, pieces: readonly Matrix[]): string {
  const n = s.ducks.length;
  const list =
    n <= DESCRIBED_DUCKS
      ? `: ${s.ducks.map((d, i) => `${duckLabel(i)} at ${fmtPoint(d)}`).join(', ')}`
      : '';
  const sides = duckSides(pieces, s.selected);
  const at = sides.left ?? sides.right;
  if (!at) return `Natural cubic spline through ${n} ducks${list}.`;
  const [q, v, a] = at.map(fmtVector);
  const where = sides.left && sides.right ? 'the same on both sides' : 'a free end, where Q″ = 0';
  return `Natural cubic spline through ${n} ducks${list}. At duck ${duckLabel(s.selected)}, ${where}: Q = ${q}, Q′ = ${v}, Q″ = ${a}.`;
}

export const splineScene: Scene = {
  id: 'spline',
  title: 'The loftsman’s spline',
  summary:
    'Drag the ducks: a strip of wood through them is a natural cubic spline, C2 at every duck.',
  mount(host, context) {
    const disposer = new Disposer();
    const parsed = parseSplineParams(context.params);
    context.notify(parsed.messages);
    const store = createStore<SplineState>(parsed.value);
    disposer.add(() => store.destroy());
    // Undo tracks the ducks; the duck the readout describes and the comb are how one looks.
    const history = storeHistory(store, {
      pick: (s) => s.ducks,
      put: (s, ducks) => ({ ...s, ducks, selected: Math.min(s.selected, ducks.length - 1) }),
      describe: (a, b) =>
        b.length > a.length ? 'add a duck' : b.length < a.length ? 'remove a duck' : 'change',
    });
    disposer.add(() => history.destroy());

    // Derived once per change of the ducks: the pieces Q_1 … Q_{n-1} (power-basis C each).
    let piecesOf: readonly Vec2[] | undefined;
    let pieces: Matrix[] = [];
    const piecesFor = (ducks: readonly Vec2[]): Matrix[] => {
      if (ducks !== piecesOf) {
        pieces = naturalSpline(ducks);
        piecesOf = ducks;
      }
      return pieces;
    };

    const frame = createSceneFrame({
      title: this.title,
      history,
      intro: [
        'Before computers, a loftsman bent a thin strip of wood through lead weights called “ducks”, and it took a smooth shape, usually with second-order continuity.',
        "Here the strip is the natural cubic spline: one cubic between neighbouring ducks, equal position, velocity $Q'$ and acceleration $Q''$ where two pieces meet (C2), and $Q'' = 0$ at the free ends.",
        'Drag a duck (or Tab to one and use the arrow keys): the two sides of the readout stay equal.',
      ],
      onReset: () => {
        store.set(defaultSplineState());
        requestAnimationFrame(() => plane.fit());
      },
    });

    // Controls.
    const addButton = h('button', { type: 'button', class: 'chip', text: '+ Add duck' });
    const removeButton = h('button', { type: 'button', class: 'chip', text: '− Remove duck' });
    const count = h('output', { class: 'duck-count', 'aria-live': 'polite' });
    const combInput = h('input', { type: 'checkbox' });
    const combLabel = h('label', { class: 'check' }, combInput, ' Curvature comb');
    addControl(
      frame,
      h('div', { class: 'control duck-buttons' }, addButton, removeButton, count),
      combLabel,
    );

    // The bench.
    const painter = createStripPainter();
    let handlesOf: SplineState | undefined;
    let handles: PlaneHandle[] = [];
    // A drag replaces one duck; the others keep their tuples, so their handles are reused.
    let handleCache = new WeakMap<Vec2, PlaneHandle>();
    const plane = createPlane({
      label:
        'Lofting bench: the strip and its ducks. Focus a duck and use the arrow keys to move it.',
      handles() {
        const s = store.get();
        if (s !== handlesOf) {
          handlesOf = s;
          handles = s.ducks.map((d, i) => {
            const label = duckLabel(i);
            const colors = duckColors(theme());
            const color = i === s.selected ? colors.chosen : colors.duck;
            const cached = handleCache.get(d);
            if (cached && cached.label === label && cached.color === color) return cached;
            const fresh = {
              label,
              position: d,
              color,
              description: `Duck ${label} at ${fmtPoint(d)}`,
            };
            handleCache.set(d, fresh);
            return fresh;
          });
        }
        return handles;
      },
      moveHandle(index, to) {
        store.set((s) => ({
          ...s,
          selected: index,
          ducks: s.ducks.map((d, i) => (i === index ? to : d)),
        }));
      },
      beginDrag() {
        const before = store.get().ducks;
        return () => store.set((s) => ({ ...s, ducks: before }));
      },
      draw(pen, cam, th) {
        const s = store.get();
        const ps = piecesFor(s.ducks);
        painter.draw(pen, cam, th, ps, s.ducks, s.comb);
        const duck = s.ducks[s.selected];
        if (duck) drawChosenDuck(pen, cam, th, duck, velocityAt(ps, s.selected));
      },
      describe: () => describeSpline(store.get(), piecesFor(store.get().ducks)),
      fitPoints() {
        const s = store.get();
        const pts: Vec2[] = [...s.ducks];
        for (const c of piecesFor(s.ducks)) pts.push(evaluate(c, 0.5) as unknown as Vec2);
        // Room around the strip for the ducks' bodies, which rest beside it.
        const b = boundsOf(pts);
        const m = 0.07 * Math.max(b.maxX - b.minX, b.maxY - b.minY);
        pts.push([b.minX - m, b.minY - m], [b.maxX + m, b.maxY + m]);
        return pts;
      },
    });
    const legend = h('p', { class: 'curve-legend' });
    const figure = h('figure', { class: 'part spline-figure' }, plane.element, legend, plane.live);

    // The readout and its duck picker.
    const picker = h('select', {
      class: 'select duck-picker',
      'aria-label': 'Duck for the readout',
    });
    const readout = createReadout(picker);

    const definition = h(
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
          texParagraph(
            '$Q_i(t) = T\\,M_h\\,[D_i;\\ D_{i+1};\\ R_i;\\ R_{i+1}]$ between neighbours;',
          ),
        ),
        h('li', {}, texParagraph('C2 inside: $R_{i-1} + 4R_i + R_{i+1} = 3(D_{i+1} - D_{i-1})$;')),
        h(
          'li',
          {},
          texParagraph(
            "free ends, $Q'' = 0$: $2R_1 + R_2 = 3(D_2 - D_1)$, and so at the last duck.",
          ),
        ),
      ),
      texParagraph('$n$ equations for the $n$ tangents $R_i$, and exactly one solution.'),
    );

    // Every duck, with the strip's position on both sides: it passes through each one.
    const duckRows = h('tbody');
    const details = h(
      'details',
      { class: 'part all-ducks' },
      h('summary', { text: 'All ducks: type positions, see the strip pass through each' }),
      h(
        'div',
        { class: 'all-ducks-scroll' },
        h(
          'table',
          { class: 'readout-table ducks-table' },
          h(
            'thead',
            {},
            h(
              'tr',
              {},
              h('th', { scope: 'col', text: 'Duck' }),
              h('th', { scope: 'col', text: 'x' }),
              h('th', { scope: 'col', text: 'y' }),
              h('th', { scope: 'col', text: 'strip arrives' }),
              h('th', { scope: 'col', text: 'strip leaves' }),
            ),
          ),
          duckRows,
        ),
      ),
      h('p', { class: 'field-message', role: 'status', 'aria-live': 'polite' }),
    );
    const fieldMessage = details.querySelector('.field-message') as HTMLElement;

    const side = h('div', { class: 'spline-side' }, readout.element, definition, details);
    frame.body.append(h('div', { class: 'spline-grid' }, figure, side));
    host.append(frame.element);

    interface DuckRow {
      readonly x: HTMLInputElement;
      readonly y: HTMLInputElement;
      readonly arrives: HTMLElement;
      readonly leaves: HTMLElement;
    }
    let rows: DuckRow[] = [];
    // The fields' listeners, released when the rows are built again for another count.
    let rowDisposer = new Disposer();
    disposer.add(() => rowDisposer.dispose());

    /** Duck i's coordinate typed in: the one refusal rule of every number field (numberField). */
    const moveDuck = (i: number, axis: 0 | 1, value: number): void =>
      store.set((s) => ({
        ...s,
        selected: i,
        ducks: s.ducks.map((d, j) =>
          j === i ? ((axis === 0 ? [value, d[1]] : [d[0], value]) as Vec2) : d,
        ),
      }));

    function buildRows(n: number): void {
      if (rows.length === n) return;
      rowDisposer.dispose();
      rowDisposer = new Disposer();
      rows = Array.from({ length: n }, (_, i) => {
        const name = duckLabel(i);
        const input = (axis: 'x' | 'y'): HTMLInputElement => {
          const col = axis === 'x' ? 0 : 1;
          const field = h('input', {
            type: 'text',
            inputmode: 'decimal',
            'aria-label': `${name} ${axis}`,
            'data-duck': String(i),
            'data-axis': axis,
          });
          bindNumberField(
            field,
            {
              label: () => `${name} ${axis}`,
              current: () => store.get().ducks[i]?.[col] ?? 0,
              commit: (value) => moveDuck(i, col, value),
              message: fieldMessage,
              restore: () => (field.value = String(store.get().ducks[i]?.[col] ?? 0)),
              on: 'change',
            },
            rowDisposer,
          );
          return field;
        };
        return {
          x: input('x'),
          y: input('y'),
          arrives: h('td', { class: 'num', 'data-strip': `${name}-arrives` }),
          leaves: h('td', { class: 'num', 'data-strip': `${name}-leaves` }),
        };
      });
      duckRows.replaceChildren(
        ...rows.map((r, i) =>
          h(
            'tr',
            { 'data-duck-row': duckLabel(i) },
            h('th', { scope: 'row', text: duckLabel(i) }),
            h('td', {}, r.x),
            h('td', {}, r.y),
            r.arrives,
            r.leaves,
          ),
        ),
      );
    }

    function fillRows(s: SplineState): void {
      buildRows(s.ducks.length);
      const ps = piecesFor(s.ducks);
      rows.forEach((r, i) => {
        const d = s.ducks[i]!;
        for (const [input, v] of [
          [r.x, d[0]],
          [r.y, d[1]],
        ] as const) {
          // Never overwrite what the student is typing.
          if (!input.matches(':focus') && input.getAttribute('aria-invalid') !== 'true')
            input.value = String(v);
        }
        const before = ps[i - 1];
        const after = ps[i];
        r.arrives.textContent = before ? fmtVector(evaluate(before, 1)) : 'free end';
        r.leaves.textContent = after ? fmtVector(evaluate(after, 0)) : 'free end';
      });
    }

    disposer.listen(details, 'toggle', () => {
      if (details.open) fillRows(store.get());
    });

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
    disposer.listen(addButton, 'click', () => {
      const s = store.get();
      if (s.ducks.length >= MAX_DUCKS) return;
      const { state, index } = insertDuck(s, piecesFor(s.ducks));
      store.set(state);
      plane.live.textContent = `Duck ${duckLabel(index)} added on the strip between ${duckLabel(index - 1)} and ${duckLabel(index + 1)}.`;
    });
    disposer.listen(removeButton, 'click', () => {
      const s = store.get();
      if (s.ducks.length <= MIN_DUCKS) return;
      store.set(removeDuck(s));
      plane.live.textContent = `Duck ${duckLabel(s.selected)} removed; the ducks after it are renumbered.`;
    });
    disposer.listen(combInput, 'change', () =>
      store.set((s) => ({ ...s, comb: combInput.checked })),
    );

    function sync(s: SplineState, previous?: SplineState): void {
      const n = s.ducks.length;
      const ps = piecesFor(s.ducks);
      plane.render();
      readout.update(ps, s.selected, n);
      if (!previous || previous.ducks.length !== n) {
        picker.replaceChildren(
          ...s.ducks.map((_, i) => h('option', { value: String(i), text: duckLabel(i) })),
        );
        count.textContent = `${n} ducks`;
        addButton.disabled = n >= MAX_DUCKS;
        removeButton.disabled = n <= MIN_DUCKS;
        addButton.title =
          n >= MAX_DUCKS
            ? `At most ${MAX_DUCKS} ducks by hand`
            : 'Add a duck on the strip after the chosen duck';
        removeButton.title =
          n <= MIN_DUCKS ? `The bench keeps at least ${MIN_DUCKS} ducks` : 'Remove the chosen duck';
      }
      if (picker.value !== String(s.selected)) picker.value = String(s.selected);
      removeButton.setAttribute('aria-label', `Remove duck ${duckLabel(s.selected)}`);
      combInput.checked = s.comb;
      if (!previous || previous.comb !== s.comb) showLegend(s);
      if (details.open) fillRows(s);
      context.setParams(splineParams(s));
    }
    function showLegend(s: SplineState): void {
      legend.replaceChildren(
        'Brown strip: the natural cubic spline. Grey weights: the ducks — drag one by its blue point. Orange ring: the duck the readout describes; purple arrow: the strip’s velocity Q′ there, at a third of its length.',
        ...(s.comb
          ? [
              ' ',
              h('span', { class: 'comb-key', text: 'Green comb' }),
              ': curvature along the strip, drawn outward — it changes without a jump at every duck (C2) and falls to zero at both free ends.',
            ]
          : []),
      );
    }
    disposer.add(store.subscribe((s, previous) => sync(s, previous)));
    disposer.add(
      onSettingsChange(() => {
        handlesOf = undefined;
        handleCache = new WeakMap();
        plane.requestRender();
      }),
    );
    sync(store.get());
    legend.style.setProperty('--comb-color', COMB_COLOR);

    return {
      history,
      destroy() {
        disposer.dispose();
        plane.destroy();
        frame.element.remove();
      },
    };
  },
};
