/**
 * The cubic's picture: the curve Q(t) = T·C, the rows of C laid tip to tail (d, then c,
 * b, a, ending at Q(1)) with a handle at each tip, the same links weighted by T(t) ending
 * at Q(t), and the velocity Q'(t) = T'·C as an arrow at the moving point.
 */
import type { Vec2 } from '../../../math';
import { evaluate, formatDecimal, formatPoint, sampleCurve, velocity } from '../../../math';
import { worldToScreen } from '../../../render/camera';
import { GEOMETRY_DASHES } from '../../../render/palette';
import { drawArrow, drawMovingPoint, haloText, strokeSamples } from '../../../render/shapes';
import { Disposer, h } from '../../kit/dom';
import { createPlane } from '../../parts/plane';
import type { FigureTheme } from '../../kit/figureTheme';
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
    handles() {
      const s = store.get();
      return chainTips(s.c).map((position, link) => {
        const i = CHAIN[link] ?? 3;
        const name = ROW_NAMES[i]!;
        const row: Vec2 = [s.c[i]?.[0] ?? 0, s.c[i]?.[1] ?? 0];
        return {
          label: TIP_LABELS[link]!,
          position,
          color: theme.current().geometry[i] ?? '#333',
          shape: link === 0 ? 'point' : 'tangent',
          description:
            link === 0
              ? `d = Q(0) at ${formatPoint(position)}`
              : `Tip of ${name} = ${formatPoint(row)}, at ${formatPoint(position)}`,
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
      const k = th.strokeScale;
      const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
      const tips = chainTips(s.c);

      // d as a position vector from the origin: thin, it is where the chain starts.
      drawArrow(pen, scr([0, 0]), scr(tips[0]!), th.polygon, 1.25 * k, [4, 4]);
      // The links c, b, a at full length (t = 1): they end at Q(1).
      for (let link = 1; link < 4; link++) {
        const i = CHAIN[link]!;
        pen.save();
        pen.globalAlpha = 0.55;
        drawArrow(
          pen,
          scr(tips[link - 1]!),
          scr(tips[link]!),
          th.geometry[i]!,
          2 * k,
          GEOMETRY_DASHES[i]!.map((x) => x * k),
        );
        pen.restore();
        const mid = scr([
          (tips[link - 1]![0] + tips[link]![0]) / 2,
          (tips[link - 1]![1] + tips[link]![1]) / 2,
        ]);
        haloText(
          pen,
          ROW_NAMES[i]!,
          mid[0] + 6 * k,
          mid[1] - 4 * k,
          th.geometry[i]!,
          th.background,
          `italic 600 ${th.fontSize + 2}px ${th.fontFamily}`,
        );
      }

      pen.save();
      pen.strokeStyle = th.curve;
      pen.lineWidth = 3 * k;
      pen.lineJoin = 'round';
      pen.lineCap = 'round';
      strokeSamples(pen, cam, curveSamples(s.c));
      pen.restore();

      const q = evaluate(s.c, s.t) as unknown as Vec2;
      // Q(t) = d + t·c + t²·b + t³·a, the same links scaled by T(t), tip to tail.
      if (s.showSum) {
        const w = weightedTips(s.c, s.t);
        for (let link = 1; link < 4; link++) {
          const i = CHAIN[link]!;
          drawArrow(pen, scr(w[link - 1]!), scr(w[link]!), th.geometry[i]!, 2.5 * k);
        }
      }
      const v = velocity(s.c, s.t);
      drawArrow(
        pen,
        scr(q),
        scr([q[0] + (v[0] ?? 0) / 3, q[1] + (v[1] ?? 0) / 3]),
        th.velocity,
        2.5 * k,
        [7, 4],
      );
      drawMovingPoint(pen, scr(q), `Q(${formatDecimal(s.t)})`, th, k, 6, 20);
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
      return `${ROW_NAMES[i]} is now ${formatPoint([s.c[i]?.[0] ?? 0, s.c[i]?.[1] ?? 0])}`;
    },
    describe() {
      const s = store.get();
      const rows = ROW_NAMES.map(
        (n, i) => `${n} = ${formatPoint([s.c[i]?.[0] ?? 0, s.c[i]?.[1] ?? 0])}`,
      );
      const q = evaluate(s.c, s.t) as unknown as Vec2;
      return `Cubic in the power basis with rows ${rows.join(', ')}. Q(${formatDecimal(s.t)}) = ${formatPoint(q)}.`;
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
