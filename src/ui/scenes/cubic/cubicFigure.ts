/**
 * The cubic's figure: the picture of Q(t) = T·C with the rows of C laid tip to tail
 * (render/pictures/cubicChain.ts), a handle at each tip, its legend and its words.
 */
import type { Vec2 } from '../../../math';
import { evaluate, formatDecimal, sampleCurve, velocity } from '../../../math';
import { drawCubicPicture } from '../../../render/pictures/cubicChain';
import { Disposer, h } from '../../kit/dom';
import { createPlane, fmtPoint } from '../../parts/plane';
import { theme } from '../../kit/settings';
import type { Store } from '../../kit/store';
import type { CubicState } from './state';
import { CHAIN, ROW_NAMES, chainTips, moveTip, weightedTips } from './state';

export interface CubicFigure {
  readonly element: HTMLElement;
  fit(): void;
  destroy(): void;
}

/** Handle labels, in chain order: the tip of d, then of + c, + b, + a. */
export const TIP_LABELS = ['d', '+c', '+b', '+a'] as const;

const SAMPLES = 201;

export function createCubicFigure(store: Store<CubicState>): CubicFigure {
  const disposer = new Disposer();
  const samples = new Float64Array(SAMPLES * 2);
  let sampled: CubicState['c'] | undefined;
  const curveSamples = (c: CubicState['c']): Float64Array => {
    if (sampled !== c) {
      sampleCurve(c, samples);
      sampled = c;
    }
    return samples;
  };

  const plane = createPlane({
    label:
      'The cubic Q(t) = T·C: drag the tips of the rows d, c, b, a, or focus one and use the arrow keys',
    handles() {
      const s = store.get();
      return chainTips(s.c).map((position, link) => {
        const i = CHAIN[link] ?? 3;
        const name = ROW_NAMES[i]!;
        const row: Vec2 = [s.c[i]?.[0] ?? 0, s.c[i]?.[1] ?? 0];
        return {
          label: TIP_LABELS[link]!,
          position,
          color: theme().geometry[i] ?? '#333',
          shape: link === 0 ? 'point' : 'tangent',
          description:
            link === 0
              ? `d = Q(0) at ${fmtPoint(position)}`
              : `Tip of ${name} = ${fmtPoint(row)}, at ${fmtPoint(position)}`,
        };
      });
    },
    beginDrag() {
      const before = store.get().c;
      return () => store.set((s) => ({ ...s, c: before }));
    },
    moveHandle(link, to) {
      store.set((s) => ({ ...s, c: moveTip(s.c, link, to) }));
    },
    draw(pen, cam, th) {
      const s = store.get();
      const v = velocity(s.c, s.t);
      drawCubicPicture(pen, cam, th, {
        tips: chainTips(s.c),
        rows: CHAIN,
        names: ROW_NAMES,
        samples: curveSamples(s.c),
        t: s.t,
        q: evaluate(s.c, s.t) as unknown as Vec2,
        velocity: [v[0] ?? 0, v[1] ?? 0],
        weighted: s.showSum ? weightedTips(s.c, s.t) : undefined,
      });
    },
    fitPoints() {
      const s = store.get();
      // The origin stays out: d's arrow from it may leave the view, the curve should not.
      const pts: Vec2[] = chainTips(s.c);
      const smp = curveSamples(s.c);
      for (let i = 0; i < smp.length; i += 8) pts.push([smp[i]!, smp[i + 1]!]);
      // Room for the labels beside the tips (and the Fit button in the corner).
      const xs = pts.map((p) => p[0]);
      const ys = pts.map((p) => p[1]);
      const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
      const pad = Math.max(x1 - x0, y1 - y0) * 0.08;
      pts.push([x1 + pad, y1 + pad], [x0 - pad, y0 - pad]);
      return pts;
    },
    announce(link) {
      const s = store.get();
      const i = CHAIN[link] ?? 3;
      return `${ROW_NAMES[i]} is now ${fmtPoint([s.c[i]?.[0] ?? 0, s.c[i]?.[1] ?? 0])}`;
    },
    describe() {
      const s = store.get();
      const rows = ROW_NAMES.map(
        (n, i) => `${n} = ${fmtPoint([s.c[i]?.[0] ?? 0, s.c[i]?.[1] ?? 0])}`,
      );
      const q = evaluate(s.c, s.t) as unknown as Vec2;
      return `Cubic in the power basis with rows ${rows.join(', ')}. Q(${formatDecimal(s.t)}) = ${fmtPoint(q)}.`;
    },
  });

  const legend = h('p', {
    class: 'curve-legend',
    text: 'Tip to tail: d = Q(0), then the rows c, b and a, ending at Q(1) = a + b + c + d; drag a tip to change that row alone. Solid arrows: d + t·c + t²·b + t³·a, ending at Q(t). Dashed purple: the velocity Q′(t) = T′(t)·C, at a third of its length.',
  });
  const element = h(
    'figure',
    { class: 'part curve-view cubic-curve' },
    plane.element,
    legend,
    plane.live,
  );
  disposer.add(store.subscribe(() => plane.render()));

  return {
    element,
    fit: () => plane.fit(),
    destroy() {
      disposer.dispose();
      plane.destroy();
      element.remove();
    },
  };
}
