/**
 * t along the whole path (0 to n) with Play: the point moves at constant dt, one segment every
 * SECONDS_PER_SEGMENT seconds, so a change of speed at a joint is felt as a lurch. The speed
 * |Q'(t)| reads beside it.
 */
import { formatDecimal } from '../../../math';
import { appendChildren, h } from '../../kit/dom';
import type { Store } from '../../kit/store';
import { createPlayControl } from '../../parts/tControl';
import type { ChainCurves } from './chainCurves';
import type { ChainState } from './chainState';
import { locate } from './chainState';

export const SECONDS_PER_SEGMENT = 2.5;

export interface PathTControl {
  readonly element: HTMLElement;
  /** Writes the speed at t (call once `curves` holds the state's segments). */
  show(s: ChainState): void;
  destroy(): void;
}

const velocity = new Float64Array(2);

export function createPathTControl(store: Store<ChainState>, curves: ChainCurves): PathTControl {
  const control = createPlayControl(store, {
    id: 'continuity-t',
    className: 'control t-control continuity-t-control',
    read: (s) => s.t,
    write: (s, t) => ({ ...s, t }),
    max: (s) => s.segments.length,
    // Constant dt: t advances by the same amount every second, whatever the curve does.
    seconds: SECONDS_PER_SEGMENT,
    playLabel: 'Play: move the point along the path at constant dt',
  });
  const speed = h('output', { class: 'speed-value', 'aria-live': 'off' });
  appendChildren(
    control.element,
    h(
      'span',
      { class: 'speed' },
      h('span', { class: 'speed-label', text: 'speed |Q′(t)| =' }),
      speed,
    ),
  );
  return {
    element: control.element,
    show(s) {
      if (curves.count === 0) return;
      const { segment, u } = locate(s.t, s.segments.length);
      curves.at(segment, u, 1, velocity);
      speed.textContent = formatDecimal(Math.hypot(velocity[0]!, velocity[1]!));
    },
    destroy: () => control.destroy(),
  };
}
