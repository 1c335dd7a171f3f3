/**
 * De Casteljau's construction at t, in numbers: each level lerps neighbours of
 * the level above, (1 − t)·A + t·B, and the last level is the point Q(t).
 * The numbers come from the math core's deCasteljau(points, t).
 */
import type { Vec2 } from '../../../math';
import { deCasteljau, formatDecimal, formatPoint } from '../../../math';
import type { CurveFigureState } from '../../parts/curveState';
import { appendChildren, Disposer, h } from '../../kit/dom';
import type { Store } from '../../kit/store';

export interface CasteljauPanel {
  readonly element: HTMLElement;
  destroy(): void;
}

/** Subscripts of the lerped points: level 1 is P12, P23, P34; level 2 P123, P234; then P1234. */
function pointName(level: number, index: number): string {
  let digits = '';
  for (let i = index; i <= index + level; i++) digits += String(i + 1);
  return digits;
}

function named(sub: string): HTMLElement {
  return h('span', { class: 'point-name' }, 'P', h('sub', { text: sub }));
}

/** Levels 1 to 3 of the construction, each point an output to write (level 3 is Q(t)). */
function levelsList(): { list: HTMLElement; outputs: HTMLElement[][] } {
  const list = h('ol', { class: 'casteljau-levels' });
  const outputs: HTMLElement[][] = [];
  for (let level = 1; level <= 3; level++) {
    const items: HTMLElement[] = [];
    const mark = h('span', {
      class: `level-mark level-${level}`,
      'aria-hidden': 'true',
    });
    const values = h('span', { class: 'level-values' });
    for (let i = 0; i < 4 - level; i++) {
      const out = h('output', { class: 'level-point' });
      items.push(out);
      const label = named(pointName(level, i));
      const pair = h('span', { class: 'level-pair' }, label, ' = ', out);
      if (level === 3) {
        out.dataset.casteljau = 'Q';
        pair.prepend(h('span', { class: 'q-name' }, 'Q(', h('i', { text: 't' }), ') = '));
      }
      appendChildren(values, pair);
    }
    appendChildren(
      list,
      h(
        'li',
        { 'data-level': level },
        mark,
        h('span', { class: 'level-name', text: level === 3 ? 'Level 3' : `Level ${level}` }),
        values,
      ),
    );
    outputs.push(items);
  }
  return { list, outputs };
}

/** How each point is made, the tangent at Q(t), and why the construction stays in the hull. */
function casteljauNote(): HTMLElement {
  return h(
    'p',
    { class: 'casteljau-note' },
    'Each point is (1 − ',
    h('i', { text: 't' }),
    ')·A + ',
    h('i', { text: 't' }),
    '·B of its two neighbours in the level above. The last segment, ',
    named('123'),
    ' → ',
    named('234'),
    ', is tangent to the curve: Q′(',
    h('i', { text: 't' }),
    ') = 3(',
    named('234'),
    ' − ',
    named('123'),
    '). The weights 1 − ',
    h('i', { text: 't' }),
    ' and ',
    h('i', { text: 't' }),
    ' are never negative and sum to 1, so every level — and the curve — stays inside the convex hull.',
  );
}

export function createCasteljauPanel(store: Store<CurveFigureState>): CasteljauPanel {
  const disposer = new Disposer();
  const title = h('h2', { class: 'part-title' });
  const { list, outputs } = levelsList();
  const element = h(
    'section',
    { class: 'part casteljau-panel', 'aria-label': 'De Casteljau’s construction' },
    title,
    list,
    casteljauNote(),
  );

  function update(s: CurveFigureState): void {
    const levels = deCasteljau(s.geometry, s.t);
    title.textContent = `De Casteljau’s construction at t = ${formatDecimal(s.t)}`;
    outputs.forEach((items, i) => {
      const pts: readonly Vec2[] = levels[i + 1] ?? [];
      items.forEach((out, j) => {
        const p = pts[j];
        if (!p) return;
        const text = formatPoint(p);
        if (out.textContent !== text) out.textContent = text;
        out.dataset.x = formatDecimal(p[0]);
        out.dataset.y = formatDecimal(p[1]);
      });
    });
  }

  update(store.get());
  disposer.add(
    store.subscribe((s, prev) =>
      s.geometry !== prev.geometry || s.t !== prev.t ? update(s) : undefined,
    ),
  );

  return {
    element,
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
