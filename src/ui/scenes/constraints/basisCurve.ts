/**
 * The curve the student's own basis draws: Q(t) = T·M·G with M = A^-1, and the four
 * geometry rows as handles — a value row is a point the curve passes through at its t,
 * a derivative row is an arrow leaving the curve at Q(t). Singular sets draw no curve.
 */
import type { Vec2 } from '../../../math';
import { evaluate, formatPoint, velocity } from '../../../math';
import { worldToScreen } from '../../../render/camera';
import { GEOMETRY_DASHES } from '../../../render/palette';
import { drawArrow, haloText, strokeSamples } from '../../../render/shapes';
import { Disposer, h } from '../../kit/dom';
import { createPlane } from '../../parts/plane';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
import { hasSlideRow, slotDerivative, slotHandleLabel, slotLabel, slotT } from './constraintSet';
import type { ConstraintsState } from './state';
import { derive, figureHandles, moveFigureHandle, withGeometry } from './state';

export interface BasisCurve {
  readonly element: HTMLElement;
  fit(): void;
  destroy(): void;
}

/** The figure in words: each geometry row with its constraint, and Q at t = 0, ½ and 1. */
export function describeBasisCurve(s: ConstraintsState): string {
  const rows = s.geometry
    .map((g, i) => `G${i + 1} = ${slotLabel(s.slots[i as 0])} = ${formatPoint(g)}`)
    .join(', ');
  const d = derive(s);
  if (!d.c) return `${rows}. No curve: these constraints do not determine one.`;
  const q = (t: number): string => formatPoint(evaluate(d.c!, t));
  return `The curve of your basis with ${rows}. Q(0) = ${q(0)}, Q(1/2) = ${q(0.5)}, Q(1) = ${q(1)}.`;
}

export function createBasisCurve(store: Store<ConstraintsState>, theme: FigureTheme): BasisCurve {
  const disposer = new Disposer();
  const legend = h('p', { class: 'curve-legend' });
  let dragAnchor: Vec2 | undefined;

  const plane = createPlane({
    theme,
    label: 'The curve of your basis: drag the geometry rows, or focus one and use the arrow keys',
    handles() {
      const s = store.get();
      return figureHandles(s).map((hd) => {
        const slot = s.slots[hd.row as 0];
        const g = s.geometry[hd.row as 0];
        const label = slotHandleLabel(slot);
        return {
          label,
          position: hd.position,
          color: theme.current().geometry[hd.row] ?? '#333',
          shape: hd.kind === 'vector' ? 'tangent' : 'point',
          description:
            hd.kind === 'vector'
              ? `G${hd.row + 1} = ${slotLabel(slot)} = ${formatPoint(g)}, a vector: the arrow's tip`
              : `G${hd.row + 1} = ${slotLabel(slot)} at ${formatPoint(g)}`,
        };
      });
    },
    describe: () => describeBasisCurve(store.get()),
    beginDrag(index) {
      const before = store.get();
      dragAnchor = figureHandles(before)[index]?.anchor;
      return () => store.set((s) => withGeometry(s, before.geometry));
    },
    moveHandle(index, to) {
      store.set((s) => withGeometry(s, moveFigureHandle(s, index, to, dragAnchor)));
    },
    draw(pen, cam, th) {
      const s = store.get();
      const d = derive(s);
      const k = th.strokeScale;
      const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
      if (!d.c || !d.samples) {
        pen.save();
        pen.fillStyle = th.label;
        pen.font = `600 ${th.fontSize + 3}px ${th.fontFamily}`;
        pen.textAlign = 'center';
        pen.textBaseline = 'middle';
        pen.fillText(
          'No curve: these constraints do not determine one.',
          cam.width / 2,
          cam.height / 2,
        );
        pen.restore();
        return;
      }
      pen.save();
      pen.strokeStyle = th.curve;
      pen.lineWidth = 3 * k;
      pen.lineJoin = 'round';
      pen.lineCap = 'round';
      strokeSamples(pen, cam, d.samples);
      pen.restore();

      // The slide's row claims to be Q'(0): show the curve's real Q'(0) beside it.
      if (hasSlideRow(s.slots)) {
        const q0 = evaluate(d.c, 0) as unknown as Vec2;
        const v0 = velocity(d.c, 0);
        const tip: Vec2 = [q0[0] + (v0[0] ?? 0) / 3, q0[1] + (v0[1] ?? 0) / 3];
        drawArrow(pen, scr(q0), scr(tip), th.polygon, 2 * k, [3, 4]);
        haloText(
          pen,
          "real Q'(0)",
          scr(tip)[0] + 8 * k,
          scr(tip)[1] + 18 * k,
          th.label,
          th.background,
          `italic ${th.fontSize}px ${th.fontFamily}`,
        );
      }

      for (const hd of figureHandles(s)) {
        const color = th.geometry[hd.row] ?? th.curve;
        if (hd.kind === 'vector' && hd.anchor) {
          const dash = (GEOMETRY_DASHES[hd.row] ?? []).map((x) => x * k);
          drawArrow(pen, scr(hd.anchor), scr(hd.position), color, 2.25 * k, dash);
          // Where on the curve the derivative is taken: a small ring at Q(t).
          const [ax, ay] = scr(hd.anchor);
          pen.save();
          pen.strokeStyle = color;
          pen.fillStyle = th.background;
          pen.lineWidth = 2 * k;
          pen.beginPath();
          pen.arc(ax, ay, 4.5 * k, 0, Math.PI * 2);
          pen.fill();
          pen.stroke();
          pen.restore();
        }
      }
    },
    fitPoints() {
      const s = store.get();
      const d = derive(s);
      const pts: Vec2[] = figureHandles(s).map((hd) => hd.position);
      const samples = d.samples;
      if (samples)
        for (let i = 0; i < samples.length; i += 8) pts.push([samples[i]!, samples[i + 1]!]);
      if (!pts.length) return s.geometry.slice();
      // Room for the labels drawn right of the handles: widen the box a little.
      const xs = pts.map((p) => p[0]);
      const ys = pts.map((p) => p[1]);
      const [x0, x1] = [Math.min(...xs), Math.max(...xs)];
      const [y0, y1] = [Math.min(...ys), Math.max(...ys)];
      const pad = Math.max(x1 - x0, y1 - y0) * 0.08;
      pts.push([x1 + pad, y1 + pad], [x0 - pad, y0 - pad]);
      return pts;
    },
    announce(index) {
      const s = store.get();
      return `G${index + 1}, ${slotLabel(s.slots[index as 0])}, moved to ${formatPoint(s.geometry[index as 0])}`;
    },
  });

  const element = h(
    'figure',
    { class: 'part curve-view cs-curve' },
    plane.element,
    legend,
    plane.live,
  );

  function updateLegend(s: ConstraintsState): void {
    const d = derive(s);
    if (!d.c) {
      legend.textContent =
        'A is singular, so there is no basis matrix and no curve. Change a constraint to bring it back.';
      return;
    }
    const parts: string[] = [];
    const values = s.slots.filter((x) => slotDerivative(x) === 0).map(slotLabel);
    const firsts = s.slots.filter((x) => slotDerivative(x) === 1);
    const seconds = s.slots.filter((x) => slotDerivative(x) === 2);
    if (values.length)
      parts.push(`Discs: ${values.join(', ')} — points the curve passes through at their t.`);
    if (firsts.length)
      parts.push(
        `Diamonds on arrows: ${firsts.map(slotLabel).join(', ')} — velocity vectors leaving the curve at Q(t), drawn at a third of their length.`,
      );
    if (seconds.length)
      parts.push(
        `${seconds.map(slotLabel).join(', ')}: second-derivative vectors at Q(t), drawn at a sixth.`,
      );
    if (hasSlideRow(s.slots))
      parts.push(
        "With the slide's row the Q'(0) arrow is not the curve's tangent: the dotted grey arrow is the real Q'(0).",
      );
    const ts = [...new Set(s.slots.map((x) => slotT(x).toString()))];
    parts.push(`Constraints at t = ${ts.join(', ')}.`);
    legend.textContent = parts.join(' ');
  }
  updateLegend(store.get());

  // The anchor a drag froze is for that drag only (keyboard moves solve afresh).
  const release = (): void => (dragAnchor = undefined);
  disposer.listen(plane.element, 'pointerup', release);
  disposer.listen(plane.element, 'pointercancel', release);

  disposer.add(
    store.subscribe((s, prev) => {
      if (s.slots !== prev.slots) {
        updateLegend(s);
        // New constraints move the handles while the shape stays: keep them in the picture.
        plane.keepInView();
      } else plane.render();
    }),
  );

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
