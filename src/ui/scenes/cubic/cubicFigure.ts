/**
 * The cubic's figure: the picture of Q(t) = T·C with the rows of C laid tip to tail
 * (render/pictures/cubicChain.ts), a handle at each tip, its legend and its words.
 */
import type { Vec2 } from '../../../math';
import { evaluate, formatDecimal, formatPoint, sampleCurve, velocity } from '../../../math';
import { roomAround } from '../../../render/camera';
import type { Theme } from '../../../render/palette';
import { drawCubicPicture } from '../../../render/pictures/cubicChain';
import { Disposer, h } from '../../kit/dom';
import type { PlaneHandle } from '../../parts/plane';
import { createPlane } from '../../parts/plane';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
import type { CubicState } from './state';
import { CHAIN, ROW_NAMES, chainTips, moveTip, weightedTips } from './state';
import { onScreen, screenWords } from '../../kit/texText';

export interface CubicFigure {
  readonly element: HTMLElement;
  fit(): void;
  destroy(): void;
}

/** Handle labels, in chain order: the tip of d, then of + c, + b, + a. */
export const TIP_LABELS = ['d', '+c', '+b', '+a'] as const;

const SAMPLES = 201;

const rowOf = (c: CubicState['c'], i: number): Vec2 => [c[i]?.[0] ?? 0, c[i]?.[1] ?? 0];

/** A handle at each link's tip, in the colour of its row: d's a disc, the others diamonds. */
function tipHandles(c: CubicState['c'], th: Theme): PlaneHandle[] {
  return chainTips(c).map((position, link) => {
    const i = CHAIN[link] ?? 3;
    return {
      label: TIP_LABELS[link]!,
      position,
      color: th.geometry[i] ?? '#333',
      shape: link === 0 ? 'point' : 'tangent',
      description:
        link === 0
          ? `d = Q(0) at ${formatPoint(position)}`
          : `Tip of ${ROW_NAMES[i]} = ${formatPoint(rowOf(c, i))}, at ${formatPoint(position)}`,
    };
  });
}

/** The figure in words: the rows of C and Q(t). */
function describeCubic(s: CubicState): string {
  const rows = ROW_NAMES.map((n, i) => `${n} = ${formatPoint(rowOf(s.c, i))}`);
  const q = evaluate(s.c, s.t) as unknown as Vec2;
  return `Cubic in the power basis with rows ${rows.join(', ')}. Q(${formatDecimal(s.t)}) = ${formatPoint(q)}.`;
}

export function createCubicFigure(store: Store<CubicState>, theme: FigureTheme): CubicFigure {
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
    theme,
    label:
      'The cubic Q(t) = T·C: drag the tips of the rows d, c, b, a, or focus one and use the arrow keys',
    handles: () => tipHandles(store.get().c, theme.current()),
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
      const c = store.get().c;
      // The origin stays out: d's arrow from it may leave the view, the curve should not.
      const pts: Vec2[] = chainTips(c);
      const smp = curveSamples(c);
      for (let i = 0; i < smp.length; i += 8) pts.push([smp[i]!, smp[i + 1]!]);
      // Room for the labels beside the tips (and the Fit button in the corner).
      return [...pts, ...roomAround(pts, 0.08)];
    },
    announce: (link) =>
      `${ROW_NAMES[CHAIN[link] ?? 3]} is now ${formatPoint(rowOf(store.get().c, CHAIN[link] ?? 3))}`,
    describe: () => describeCubic(store.get()),
  });

  const legend = h(
    'p',
    { class: 'curve-legend' },
    'Tip to tail: d = Q(0), then the rows c, b and a, ending at Q(1) = a + b + c + d',
    screenWords(onScreen('; drag a tip to change that row alone')),
    '. Solid arrows: d + t·c + t²·b + t³·a, ending at Q(t). Dashed purple: the velocity Q′(t) = T′(t)·C, at a third of its length.',
  );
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
