/**
 * The Frenet frame at the constant-speed dart, in numbers: T, N, B, the curvature κ (and the
 * radius 1/κ of the osculating circle) and the torsion τ. Where a value does not exist — the path
 * stops, or runs straight — the panel says why, in the math core's own sentence (UNDEFINED_WHY).
 */
import type { Defined, FrenetFrame3, Vec3 } from '../../../math';
import { formatDecimal } from '../../../math';
import { UNDEFINED_WHY } from '../../../math/frenet';
import { h } from '../../kit/dom';
import { fmtPoint3 } from '../../parts/spaceView';

export interface FramePanel {
  readonly element: HTMLElement;
  show(frame: FrenetFrame3 | undefined): void;
}

const ROWS = [
  ['tangent', 'T'],
  ['normal', 'N'],
  ['binormal', 'B'],
  ['curvature', 'κ'],
  ['torsion', 'τ'],
] as const;

type Key = (typeof ROWS)[number][0];

function text(key: Key, value: Defined<Vec3> | Defined<number>): string {
  if (!value.defined) return 'undefined here';
  const v = value.value;
  if (typeof v !== 'number') return fmtPoint3(v);
  if (key === 'curvature')
    return v > 0 ? `${formatDecimal(v)} per unit (radius ${formatDecimal(1 / v)})` : '0';
  return `${formatDecimal(v)} per unit`;
}

export function createFramePanel(): FramePanel {
  const cells = ROWS.map(([key, symbol]) => {
    const value = h('dd', { class: 'paths-frame-value' });
    return { key, value, items: [h('dt', {}, h('i', { text: symbol })), value] };
  });
  const why = h('p', { class: 'paths-frame-why', role: 'note' });
  const element = h(
    'section',
    { class: 'part paths-frame', 'aria-labelledby': 'paths-frame-title' },
    h('h2', {
      class: 'part-title',
      id: 'paths-frame-title',
      text: 'Frenet frame at the constant-speed dart',
    }),
    h('dl', { class: 'paths-frame-list' }, ...cells.flatMap((c) => c.items)),
    why,
  );
  const shown: Record<string, string> = {};
  return {
    element,
    show(frame) {
      if (!frame) return;
      for (const c of cells) {
        const t = text(c.key, frame[c.key]);
        if (shown[c.key] !== t) c.value.textContent = shown[c.key] = t;
      }
      const missing = ROWS.map(([key]) => frame[key]).find((v) => !v.defined);
      const sentence = missing && !missing.defined ? UNDEFINED_WHY[missing.reason] : '';
      if (why.textContent !== sentence) why.textContent = sentence;
      why.hidden = sentence === '';
    },
  };
}
