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

/** A row per order (Q, Q′, Q″): its name, the two sides' values, and whether they agree. */
function readoutRows() {
  return ORDERS.map((o, order) => {
    const name = new LiveTex(h('span'));
    name.set(`${o.tex}`);
    const cells = {
      left: h('td', { class: 'num', 'data-readout': `d${order}-left` }),
      right: h('td', { class: 'num', 'data-readout': `d${order}-right` }),
      check: h('td', { class: 'check-cell', 'data-readout': `d${order}-check` }),
      order,
    };
    const head = h(
      'th',
      { scope: 'row' },
      name.element,
      h('span', { class: 'order-name', text: ` ${o.name}` }),
    );
    return { ...cells, row: h('tr', {}, head, cells.left, cells.right, cells.check) };
  });
}

/** The table's head: the piece arriving at the duck and the one leaving it. */
function sidesHead(leftHead: LiveTex, rightHead: LiveTex): HTMLElement {
  const side = (name: string, tex: LiveTex): HTMLElement =>
    h('th', { scope: 'col' }, h('span', { class: 'side-name', text: name }), tex.element);
  return h(
    'thead',
    {},
    h('tr', {}, h('td'), side('arriving', leftHead), side('leaving', rightHead), h('td')),
  );
}

/** Whether the sides agree in `order`; at a free end, whether Q″ is zero there. */
function checkMark(
  l: readonly number[] | undefined,
  r: readonly number[] | undefined,
  order: number,
): string {
  if (l && r) return same(l, r) ? '✓ equal' : '✗ differ';
  if (order !== 2) return '';
  const v = l ?? r ?? [NaN, NaN];
  return v.every((x) => Math.abs(x) < 1e-9) ? '✓ zero' : '✗ not zero';
}

/** The verdict under the table, for duck `name` of `count`. */
function sidesVerdict(name: string, count: number, sides: DuckSides, allSame: boolean): string {
  if (count < 2) return 'One duck holds no strip.';
  if (!sides.left || !sides.right)
    return `${name} is a free end: one piece meets it, and its acceleration Q″ is zero — the strip runs out straight, as wood does past the last duck.`;
  return allSame
    ? `Both pieces meeting at ${name} share the point, the velocity and the acceleration: the strip is C2 there.`
    : `The pieces at ${name} disagree (this should never happen).`;
}

export function createReadout(picker: HTMLElement): Readout {
  const title = h('h2', { class: 'part-title' }, 'Smoothness at duck ', picker);
  const leftHead = new LiveTex(h('span'));
  const rightHead = new LiveTex(h('span'));
  const cells = readoutRows();
  const table = h(
    'table',
    { class: 'readout-table sides-table' },
    sidesHead(leftHead, rightHead),
    h('tbody', {}, ...cells.map((c) => c.row)),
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
      const sides = duckSides(pieces, index);
      const { left, right } = sides;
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
        if (l && r) allSame &&= same(l, r);
        c.check.textContent = checkMark(l, r, c.order);
      }
      verdict.textContent = sidesVerdict(duckLabel(index), count, sides, allSame);
    },
  };
}
