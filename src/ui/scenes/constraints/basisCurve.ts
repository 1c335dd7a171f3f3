/**
 * The curve the student's own basis draws: Q(t) = T·M·G with M = A^-1, and the four
 * geometry rows as handles — a value row is a point the curve passes through at its t,
 * a derivative row is an arrow leaving the curve at Q(t). Singular sets draw no curve.
 */
import type { Matrix, Vec2 } from '../../../math';
import { evaluate, formatPoint, velocity } from '../../../math';
import type { Camera } from '../../../render/camera';
import { roomAround } from '../../../render/camera';
import type { Theme } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import type { RowVector } from '../../../render/pictures/basisCurve';
import { drawBasisCurve, drawNoCurve } from '../../../render/pictures/basisCurve';
import { Disposer, h } from '../../kit/dom';
import type { PlaneHandle } from '../../parts/plane';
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

/** The slide's row claims to be Q'(0): the curve's real Q'(0), from Q(0) at a third. */
function realTangent(c: Matrix): { from: Vec2; to: Vec2 } {
  const q0 = evaluate(c, 0) as unknown as Vec2;
  const v0 = velocity(c, 0);
  return { from: q0, to: [q0[0] + (v0[0] ?? 0) / 3, q0[1] + (v0[1] ?? 0) / 3] };
}

/** A handle per geometry row: a value row's point, a derivative row's arrow tip. */
function rowHandles(s: ConstraintsState, th: Theme): PlaneHandle[] {
  return figureHandles(s).map((hd) => {
    const slot = s.slots[hd.row as 0];
    const g = s.geometry[hd.row as 0];
    return {
      label: slotHandleLabel(slot),
      position: hd.position,
      color: th.geometry[hd.row] ?? '#333',
      shape: hd.kind === 'vector' ? 'tangent' : 'point',
      description:
        hd.kind === 'vector'
          ? `G${hd.row + 1} = ${slotLabel(slot)} = ${formatPoint(g)}, a vector: the arrow's tip`
          : `G${hd.row + 1} = ${slotLabel(slot)} at ${formatPoint(g)}`,
    };
  });
}

/** The curve with its derivative rows as arrows, or why there is none. */
function drawStudentCurve(pen: Pen, cam: Camera, th: Theme, s: ConstraintsState): void {
  const d = derive(s);
  if (!d.c || !d.samples) {
    drawNoCurve(pen, cam, th);
    return;
  }
  const vectors: RowVector[] = [];
  for (const hd of figureHandles(s))
    if (hd.kind === 'vector' && hd.anchor)
      vectors.push({ row: hd.row, anchor: hd.anchor, tip: hd.position });
  drawBasisCurve(pen, cam, th, {
    samples: d.samples,
    vectors,
    realTangent: hasSlideRow(s.slots) ? realTangent(d.c) : undefined,
  });
}

/** The legend: what the discs and arrows are for these constraints, and their t. */
function legendText(s: ConstraintsState): string {
  if (!derive(s).c)
    return 'A is singular, so there is no basis matrix and no curve. Change a constraint to bring it back.';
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
  return parts.join(' ');
}

export function createBasisCurve(store: Store<ConstraintsState>, theme: FigureTheme): BasisCurve {
  const disposer = new Disposer();
  const legend = h('p', { class: 'curve-legend' });
  let dragAnchor: Vec2 | undefined;

  const plane = createPlane({
    theme,
    label: 'The curve of your basis: drag the geometry rows, or focus one and use the arrow keys',
    handles: () => rowHandles(store.get(), theme.current()),
    describe: () => describeBasisCurve(store.get()),
    beginDrag(index) {
      const before = store.get();
      dragAnchor = figureHandles(before)[index]?.anchor;
      return () => store.set((s) => withGeometry(s, before.geometry));
    },
    moveHandle(index, to) {
      store.set((s) => withGeometry(s, moveFigureHandle(s, index, to, dragAnchor)));
    },
    draw: (pen, cam, th) => drawStudentCurve(pen, cam, th, store.get()),
    fitPoints() {
      const s = store.get();
      const pts: Vec2[] = figureHandles(s).map((hd) => hd.position);
      const samples = derive(s).samples;
      if (samples)
        for (let i = 0; i < samples.length; i += 8) pts.push([samples[i]!, samples[i + 1]!]);
      if (!pts.length) return s.geometry.slice();
      // Room for the labels drawn right of the handles: widen the box a little.
      return [...pts, ...roomAround(pts, 0.08)];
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

  const updateLegend = (s: ConstraintsState): void => {
    legend.textContent = legendText(s);
  };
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
