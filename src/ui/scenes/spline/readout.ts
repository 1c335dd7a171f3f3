/**
 * The C2 readout: at the chosen duck, the position, velocity Q′ and acceleration Q″ of the
 * piece arriving there (at t = 1) beside those of the piece leaving it (at t = 0). Equal
 * numbers on both sides are what "C2 at every duck" means; at a free end Q″ is zero.
 */
import type { Matrix } from '../../../math';
import { acceleration, evaluate, formatPoint, velocity } from '../../../math';
import { h } from '../../kit/dom';
import { LiveTex } from '../../kit/katexView';
import { duckLabel } from './ducks';

export interface DuckSides {
  /** [Q, Q′, Q″] of the piece arriving at the duck (t = 1), if there is one. */
  readonly left?: readonly (readonly number[])[];
  /** [Q, Q′, Q″] of the piece leaving the duck (t = 0), if there is one. */
  readonly right?: readonly (readonly number[])[];
}

/** Q, Q′, Q″ on either side of duck `index` (pieces[i] runs from duck i to duck i + 1). */
export function duckSides(pieces: readonly Matrix[], index: number): DuckSides {
  const at = (c: Matrix, t: number): number[][] => [
    evaluate(c, t),
    velocity(c, t),
    acceleration(c, t),
  ];
  const before = pieces[index - 1];
  const after = pieces[index];
  return {
    ...(before ? { left: at(before, 1) } : {}),
    ...(after ? { right: at(after, 0) } : {}),
  };
}

export const fmtVector = (v: readonly number[] | undefined): string => (v ? formatPoint(v) : '—');

/** Equal up to floating-point noise, relative to the numbers' size. */
function same(a: readonly number[], b: readonly number[]): boolean {
  return a.every((x, i) => {
    const y = b[i] ?? NaN;
    return Math.abs(x - y) <= 1e-9 * Math.max(1, Math.abs(x), Math.abs(y));
  });
}

const ORDERS = [
  { tex: 'Q', name: 'position' },
  { tex: "Q'", name: 'velocity' },
  { tex: "Q''", name: 'acceleration' },
] as const;

export interface Readout {
  readonly element: HTMLElement;
  /** Where the duck picker goes (in the title). */
  readonly title: HTMLElement;
  update(pieces: readonly Matrix[], index: number, count: number): void;
}

export function createReadout(picker: HTMLElement): Readout {
  const title = h('h2', { class: 'part-title' }, 'Smoothness at duck ', picker);
  const leftHead = new LiveTex(h('span'));
  const rightHead = new LiveTex(h('span'));
  const cells = ORDERS.map((o, order) => {
    const name = new LiveTex(h('span'));
    name.set(`${o.tex}`);
    return {
      left: h('td', { class: 'num', 'data-readout': `d${order}-left` }),
      right: h('td', { class: 'num', 'data-readout': `d${order}-right` }),
      check: h('td', { class: 'check-cell', 'data-readout': `d${order}-check` }),
      row: h('tr'),
      name,
      order,
    };
  });
  const body = h(
    'tbody',
    {},
    ...cells.map((c) => {
      c.row.append(
        h(
          'th',
          { scope: 'row' },
          c.name.element,
          h('span', { class: 'order-name', text: ` ${ORDERS[c.order]!.name}` }),
        ),
        c.left,
        c.right,
        c.check,
      );
      return c.row;
    }),
  );
  const table = h(
    'table',
    { class: 'readout-table sides-table' },
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        h('td'),
        h(
          'th',
          { scope: 'col' },
          h('span', { class: 'side-name', text: 'arriving' }),
          leftHead.element,
        ),
        h(
          'th',
          { scope: 'col' },
          h('span', { class: 'side-name', text: 'leaving' }),
          rightHead.element,
        ),
        h('td'),
      ),
    ),
    body,
  );
  const verdict = h('p', { class: 'verdict', 'data-readout': 'verdict' });
  const element = h(
    'section',
    { class: 'part spline-readout', 'aria-live': 'off' },
    title,
    table,
    verdict,
  );

  return {
    element,
    title,
    update(pieces, index, count) {
      const { left, right } = duckSides(pieces, index);
      leftHead.set(left ? `Q_{${index}}(1)` : '\\text{—}');
      rightHead.set(right ? `Q_{${index + 1}}(0)` : '\\text{—}');
      let allSame = true;
      for (const c of cells) {
        const l = left?.[c.order];
        const r = right?.[c.order];
        c.left.textContent = l ? fmtVector(l) : 'free end';
        c.right.textContent = r ? fmtVector(r) : 'free end';
        c.left.classList.toggle('absent', !l);
        c.right.classList.toggle('absent', !r);
        let mark = '';
        if (l && r) {
          const ok = same(l, r);
          allSame &&= ok;
          mark = ok ? '✓ equal' : '✗ differ';
        } else if (c.order === 2) {
          const v = l ?? r ?? [NaN, NaN];
          const zero = v.every((x) => Math.abs(x) < 1e-9);
          mark = zero ? '✓ zero' : '✗ not zero';
        }
        c.check.textContent = mark;
      }
      const name = duckLabel(index);
      verdict.textContent =
        count < 2
          ? 'One duck holds no strip.'
          : left && right
            ? allSame
              ? `Both pieces meeting at ${name} share the point, the velocity and the acceleration: the strip is C2 there.`
              : `The pieces at ${name} disagree (this should never happen).`
            : `${name} is a free end: one piece meets it, and its acceleration Q″ is zero — the strip runs out straight, as wood does past the last duck.`;
    },
  };
}
