/**
 * The joined path on the world plane: each segment in its own colour with its control polygon
 * (Bezier) or tangent arrows (Hermite), every control point a draggable handle, beads at equal
 * steps of t so speed can be seen standing still, and the point Q(t) with its velocity.
 */
import type { GeometryVector, Vec2 } from '../../../math';
import { formatDecimal } from '../../../math';
import type { Camera } from '../../../render/camera';
import { screenToWorld } from '../../../render/camera';
import type { Theme } from '../../../render/palette';
import type { ChainPicture } from '../../../render/pictures/chain';
import {
  BEAD_STEP,
  JOINT_COLOR,
  drawChain,
  drawZoomHint,
  segmentColor,
} from '../../../render/pictures/chain';
import { h } from '../../kit/dom';
import type { Plane, PlaneHandle } from '../../parts/plane';
import { createPlane, fmtPoint } from '../../parts/plane';
import { theme } from '../../kit/settings';
import type { Store } from '../../kit/store';
import type { ChainCurves } from './chainCurves';
import type { ChainState, HandleRef } from './chainState';
import {
  END_ROW,
  dragHandle,
  firstHandleOf,
  handleLabel,
  handlePosition,
  handleRefs,
  locate,
  rowLabel,
} from './chainState';

/** Handles are offered for at most this many segments in view at once. */
export const MAX_EDITABLE_SEGMENTS = 24;

export interface ChainFigure {
  readonly element: HTMLElement;
  readonly plane: Plane;
  /** Under the picture: who follows whom when a point is dragged (the scene writes it). */
  readonly rule: HTMLElement;
  render(): void;
  /** Fits the view when some control point has left it (a level change can move far). */
  fitIfOutside(): void;
  destroy(): void;
}

export interface ChainFigureOptions {
  /** What the live region adds after "P3 moved to (x, y).": the joint's levels. */
  describeJoint(): string;
}

const LEGENDS: Record<ChainState['basis'], string> = {
  bezier: 'Each colour is one cubic Bezier segment with its control polygon (dashed)',
  hermite:
    'Each colour is one Hermite segment: discs are its endpoints, diamonds the tips of its tangents drawn at a third of their length',
};

export function createChainFigure(
  store: Store<ChainState>,
  curves: ChainCurves,
  options: ChainFigureOptions,
): ChainFigure {
  const legend = h('p', { class: 'curve-legend continuity-legend' });
  const rule = h('p', { class: 'curve-legend continuity-rule' });

  // Handles are rebuilt only for segments whose G changed, and shown only for the segments in
  // view — at most MAX_EDITABLE_SEGMENTS of them: each handle costs a label on every frame,
  // and a thousand overlapping handles cannot be told apart anyway (zoom in to edit them).
  let allRefs: HandleRef[] = [];
  let blocks: (PlaneHandle[] | undefined)[] = [];
  let shown: (GeometryVector | undefined)[] = [];
  let visible: number[] = [];
  let seenCamera: Camera | undefined;
  let layoutKey = '';
  let dense = false;
  const refs: HandleRef[] = [];
  const handles: PlaneHandle[] = [];
  // The plane asks for handles before createPlane has returned it to us.
  const stage: { plane?: Plane } = {};

  function block(s: ChainState, k: number, joined: boolean, th: Theme): PlaneHandle[] {
    const g = s.segments[k]!;
    const n = s.segments.length;
    const end = k === n - 1 ? allRefs.length : firstHandleOf(k + 1, joined);
    const out: PlaneHandle[] = [];
    for (let i = firstHandleOf(k, joined); i < end; i++) {
      const ref = allRefs[i]!;
      const label = handleLabel(s.basis, ref);
      const position = handlePosition(s.basis, g, ref.row);
      const tangent = s.basis === 'hermite' && ref.row >= 2;
      out.push({
        label,
        position,
        color: ref.joint >= 0 ? JOINT_COLOR : segmentColor(k, th),
        shape: tangent ? 'tangent' : 'point',
        description: tangent
          ? `Tangent ${label} = ${fmtPoint(g[ref.row as 0])}, handle`
          : ref.joint >= 0
            ? `Joint ${label} at ${fmtPoint(position)}`
            : `${label} at ${fmtPoint(position)}`,
      });
    }
    return out;
  }

  /** The segments whose control points reach into the view; dense when there are too many. */
  function segmentsInView(s: ChainState, cam: Camera | undefined): number[] {
    const n = s.segments.length;
    const inView: number[] = [];
    dense = false;
    if (!cam) {
      if (n <= MAX_EDITABLE_SEGMENTS) for (let k = 0; k < n; k++) inView.push(k);
      else dense = true;
      return inView;
    }
    const [left, top] = screenToWorld(cam, 0, 0);
    const [right, bottom] = screenToWorld(cam, cam.width, cam.height);
    for (let k = 0; k < n; k++) {
      let minX = Infinity;
      let minY = Infinity;
      let maxX = -Infinity;
      let maxY = -Infinity;
      for (let r = 0; r < 4; r++) {
        const p = handlePosition(s.basis, s.segments[k]!, r);
        minX = Math.min(minX, p[0]);
        maxX = Math.max(maxX, p[0]);
        minY = Math.min(minY, p[1]);
        maxY = Math.max(maxY, p[1]);
      }
      if (maxX >= left && minX <= right && maxY >= bottom && minY <= top) inView.push(k);
      if (inView.length > MAX_EDITABLE_SEGMENTS) {
        dense = true;
        return [];
      }
    }
    return inView;
  }

  function syncHandles(s: ChainState): void {
    const n = s.segments.length;
    const joined = s.level !== 'none';
    const th = theme();
    const key = `${s.basis}/${n}/${joined}/${th.background}`;
    let rebuild = false;
    if (key !== layoutKey) {
      layoutKey = key;
      allRefs = handleRefs(n, s.basis, joined);
      blocks = new Array<PlaneHandle[] | undefined>(n);
      shown = new Array<GeometryVector | undefined>(n);
      seenCamera = undefined;
      rebuild = true;
    }
    const cam = stage.plane?.camera();
    if (rebuild || cam !== seenCamera) {
      seenCamera = cam;
      visible = segmentsInView(s, cam);
      rebuild = true;
    }
    for (const k of visible) {
      const g = s.segments[k]!;
      if (shown[k] === g) continue;
      shown[k] = g;
      blocks[k] = block(s, k, joined, th);
      rebuild = true;
    }
    if (!rebuild) return;
    refs.length = 0;
    handles.length = 0;
    for (const k of visible) {
      const start = firstHandleOf(k, joined);
      blocks[k]!.forEach((hd, i) => {
        refs.push(allRefs[start + i]!);
        handles.push(hd);
      });
    }
  }

  const plane = createPlane({
    label:
      'Joined segments: drag any control point, or focus one with Tab and move it with the arrow keys',
    handles() {
      syncHandles(store.get());
      return handles;
    },
    moveHandle(index, to) {
      const ref = refs[index];
      if (ref) store.set((s) => dragHandle(s, ref, to));
    },
    beginDrag() {
      const before = store.get().segments;
      return () => store.set((s) => ({ ...s, segments: before }));
    },
    draw(pen, cam, th) {
      drawChain(pen, cam, th, chainPicture(store.get(), curves), curves);
      if (dense) drawZoomHint(pen, th, MAX_EDITABLE_SEGMENTS);
    },
    fitPoints() {
      const s = store.get();
      const points: Vec2[] = [];
      for (const g of s.segments)
        for (let r = 0; r < 4; r++) points.push(handlePosition(s.basis, g, r));
      const samples = curves.samples;
      for (let i = 0; i + 1 < samples.length; i += 8) points.push([samples[i]!, samples[i + 1]!]);
      return points;
    },
    describe: () => describeChain(store.get(), curves, options.describeJoint()),
    announce(index) {
      const hd = handles[index];
      if (!hd) return '';
      return `${hd.label} moved to ${fmtPoint(hd.position)}. ${options.describeJoint()}`;
    },
  });

  stage.plane = plane;

  const element = h(
    'figure',
    { class: 'part curve-view continuity-figure' },
    plane.element,
    rule,
    legend,
    plane.live,
  );

  let legendKey = '';
  function render(): void {
    const s = store.get();
    const joined = s.level !== 'none';
    if (`${s.basis}/${joined}` !== legendKey) {
      legendKey = `${s.basis}/${joined}`;
      const joint = joined ? '; the green handle is the joint two segments share' : '';
      legend.textContent = `${LEGENDS[s.basis]}${joint}. Beads mark equal steps of t (Δt = ${BEAD_STEP}): where they spread apart the point moves faster. The dashed arrow is the velocity Q′(t), drawn at a third of its length.`;
    }
    plane.render();
  }
  render();

  return {
    element,
    plane,
    rule,
    render,
    fitIfOutside() {
      const cam = plane.camera();
      if (!cam) return;
      const [left, top] = screenToWorld(cam, 0, 0);
      const [right, bottom] = screenToWorld(cam, cam.width, cam.height);
      const s = store.get();
      const outside = s.segments.some((g) =>
        [0, 1, 2, 3].some((r) => {
          const [x, y] = handlePosition(s.basis, g, r);
          return x < left || x > right || y < bottom || y > top;
        }),
      );
      if (outside) plane.fit();
    },
    destroy() {
      plane.destroy();
      element.remove();
    },
  };
}

/** Up to this many segments, the text alternative names every control point. */
const DESCRIBED_SEGMENTS = 4;
const described = new Float64Array(2);

/** The figure in words: the segments and their points, the joint's levels, and Q(t). */
export function describeChain(s: ChainState, curves: ChainCurves, joint: string): string {
  const n = Math.min(curves.count, s.segments.length);
  const kind = s.basis === 'bezier' ? 'Bezier' : 'Hermite';
  const join = s.level === 'none' ? 'free' : `joined with ${s.level} held`;
  const parts = [`${n} ${kind} segments, ${join}`];
  if (n <= DESCRIBED_SEGMENTS) {
    const rows = s.segments
      .slice(0, n)
      .map(
        (g, k) =>
          `segment ${k + 1}: ${g.map((p, r) => `${rowLabel(s.basis, k, r)} = ${fmtPoint(p)}`).join(', ')}`,
      );
    parts.push(rows.join('; '));
  }
  let text = `${parts.join('. ')}. ${joint}`.trim();
  if (n > 0) {
    const { segment, u } = locate(s.t, n);
    curves.at(segment, u, 0, described);
    text += ` Q(${formatDecimal(s.t)}) = ${fmtPoint([described[0]!, described[1]!])}, on segment ${segment + 1} at its own t = ${formatDecimal(u)}.`;
  }
  return text;
}

/** What the picture shows of the state: Q(t)'s place, and the ring round the joint looked at. */
export function chainPicture(s: ChainState, curves: ChainCurves): ChainPicture {
  const n = Math.min(curves.count, s.segments.length);
  // The ring marks the joint the report reads (two segments held at a level have one joint,
  // its green handle).
  const ringed = s.segments.length > 2 || s.level === 'none';
  const g = ringed ? s.segments[Math.min(s.joint, n - 1)] : undefined;
  return {
    basis: s.basis,
    segments: s.segments,
    t: s.t,
    at: n > 0 ? locate(s.t, n) : { segment: 0, u: 0 },
    ring: g ? g[END_ROW[s.basis] as 0] : undefined,
  };
}
