/**
 * The joined path on the world plane: each segment in its own colour with its control polygon
 * (Bezier) or tangent arrows (Hermite), every control point a draggable handle, beads at equal
 * steps of t so speed can be seen standing still, and the point Q(t) with its velocity.
 */
import type { GeometryVector, Vec2 } from '../../../math';
import { formatDecimal, formatPoint } from '../../../math';
import type { Camera } from '../../../render/camera';
import { screenToWorld, worldToScreen } from '../../../render/camera';
import type { Theme } from '../../../render/palette';
import { DARK_THEME } from '../../../render/palette';
import type { Pen } from '../../../render/pen';
import { drawArrow, drawMovingPoint, haloText } from '../../../render/shapes';
import { h } from '../../kit/dom';
import type { Plane, PlaneHandle } from '../../parts/plane';
import { createPlane } from '../../parts/plane';
import type { FigureTheme } from '../../kit/figureTheme';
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

/** Okabe–Ito pairs that alternate along the path, for light and dark backgrounds. */
const SEGMENT_COLORS_LIGHT = ['#0072B2', '#D55E00'] as const;
const SEGMENT_COLORS_DARK = ['#56B4E9', '#E69F00'] as const;
export const JOINT_COLOR = '#009E73';

export function segmentColor(k: number, th: Theme): string {
  const dark = th.background === DARK_THEME.background;
  return (dark ? SEGMENT_COLORS_DARK : SEGMENT_COLORS_LIGHT)[k % 2]!;
}

/** Beads every BEAD_STEP of t; drawn while the path has few enough segments to read them. */
const BEAD_STEP = 0.1;
const MAX_BEADED_SEGMENTS = 24;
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
  /** The scheme the figure draws in (the scene's). */
  readonly theme: FigureTheme;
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
          ? `Tangent ${label} = ${formatPoint(g[ref.row as 0])}, handle`
          : ref.joint >= 0
            ? `Joint ${label} at ${formatPoint(position)}`
            : `${label} at ${formatPoint(position)}`,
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
    const th = options.theme.current();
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
    theme: options.theme,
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
      drawChain(pen, cam, th, store.get(), curves);
      if (dense) {
        haloText(
          pen,
          `Zoom in to move points: they show when at most ${MAX_EDITABLE_SEGMENTS} segments are in view.`,
          36,
          th.fontSize * 2 + 16,
          th.label,
          th.background,
          `600 ${th.fontSize + 1}px ${th.fontFamily}`,
        );
      }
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
      return `${hd.label} moved to ${formatPoint(hd.position)}. ${options.describeJoint()}`;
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
          `segment ${k + 1}: ${g.map((p, r) => `${rowLabel(s.basis, k, r)} = ${formatPoint(p)}`).join(', ')}`,
      );
    parts.push(rows.join('; '));
  }
  let text = `${parts.join('. ')}. ${joint}`.trim();
  if (n > 0) {
    const { segment, u } = locate(s.t, n);
    curves.at(segment, u, 0, described);
    text += ` Q(${formatDecimal(s.t)}) = ${formatPoint(described)}, on segment ${segment + 1} at its own t = ${formatDecimal(u)}.`;
  }
  return text;
}

const POLYGON_DASH = [6, 5];
const point = new Float64Array(2);
const speedVector = new Float64Array(2);

/** The chain's picture; reads the curve buffers, allocating nothing per segment. */
export function drawChain(
  pen: Pen,
  cam: Camera,
  th: Theme,
  s: ChainState,
  curves: ChainCurves,
): void {
  const k = th.strokeScale;
  const { scale, centerX, centerY, width, height } = cam;
  const ox = width / 2 - centerX * scale;
  const oy = height / 2 + centerY * scale;
  const n = Math.min(curves.count, s.segments.length);

  // Control polygons (Bezier) or tangent arrows (Hermite), under the curve. Segments of one
  // colour share one path: a stroke per colour, not per segment, keeps long chains cheap.
  pen.save();
  pen.lineWidth = 1.25 * k;
  if (s.basis === 'bezier') {
    pen.globalAlpha = 0.6;
    pen.setLineDash(POLYGON_DASH);
    for (let parity = 0; parity < 2; parity++) {
      pen.strokeStyle = segmentColor(parity, th);
      pen.beginPath();
      for (let seg = parity; seg < n; seg += 2) {
        const g = s.segments[seg]!;
        for (let r = 0; r < 4; r++) {
          const sx = ox + g[r as 0][0] * scale;
          const sy = oy - g[r as 0][1] * scale;
          if (r === 0) pen.moveTo(sx, sy);
          else pen.lineTo(sx, sy);
        }
      }
      pen.stroke();
    }
  } else {
    for (let seg = 0; seg < n; seg++) {
      // R1 leaves P1; R4 arrives at P4. Drawn at a third of their length, as in the lab.
      const [p1, p4, r1, r4] = s.segments[seg]!;
      const color = segmentColor(seg, th);
      const a: Vec2 = [ox + p1[0] * scale, oy - p1[1] * scale];
      const b: Vec2 = [a[0] + (r1[0] / 3) * scale, a[1] - (r1[1] / 3) * scale];
      const d: Vec2 = [ox + p4[0] * scale, oy - p4[1] * scale];
      const c: Vec2 = [d[0] - (r4[0] / 3) * scale, d[1] + (r4[1] / 3) * scale];
      drawArrow(pen, a, b, color, 2 * k);
      drawArrow(pen, c, d, color, 2 * k);
    }
  }
  pen.restore();

  // The segments, each colour in one path.
  const samples = curves.samples;
  const per = curves.perSegment;
  pen.save();
  pen.lineWidth = 3.25 * k;
  pen.lineJoin = 'round';
  pen.lineCap = 'round';
  for (let parity = 0; parity < 2; parity++) {
    pen.strokeStyle = segmentColor(parity, th);
    pen.beginPath();
    for (let seg = parity; seg < n; seg += 2) {
      const base = 2 * per * seg;
      for (let i = 0; i < per; i++) {
        const sx = ox + samples[base + 2 * i]! * scale;
        const sy = oy - samples[base + 2 * i + 1]! * scale;
        if (i === 0) pen.moveTo(sx, sy);
        else pen.lineTo(sx, sy);
      }
    }
    pen.stroke();
  }
  pen.restore();

  // Beads at equal steps of t: the distance between two is the speed times Δt.
  if (n <= MAX_BEADED_SEGMENTS) {
    pen.save();
    pen.fillStyle = th.curve;
    pen.strokeStyle = th.background;
    pen.lineWidth = 1.25;
    const steps = Math.round(1 / BEAD_STEP);
    for (let seg = 0; seg < n; seg++) {
      for (let i = seg === 0 ? 0 : 1; i <= steps; i++) {
        curves.at(seg, i / steps, 0, point);
        pen.beginPath();
        pen.arc(ox + point[0]! * scale, oy - point[1]! * scale, 2.6 * Math.sqrt(k), 0, Math.PI * 2);
        pen.fill();
        pen.stroke();
      }
    }
    pen.restore();
  }

  // The joint the report looks at: a ring around the shared point.
  if (s.segments.length > 2 || s.level === 'none') {
    const g = s.segments[Math.min(s.joint, n - 1)];
    if (g) {
      const p = g[END_ROW[s.basis] as 0];
      pen.save();
      pen.strokeStyle = JOINT_COLOR;
      pen.lineWidth = 2 * k;
      pen.setLineDash([3, 3]);
      pen.beginPath();
      pen.arc(ox + p[0] * scale, oy - p[1] * scale, 15 * Math.sqrt(k), 0, Math.PI * 2);
      pen.stroke();
      pen.restore();
    }
  }

  // Q(t) and its velocity, at a third of its length (for Bezier, Q'(0)/3 reaches P2).
  if (n === 0) return;
  const { segment, u } = locate(s.t, n);
  curves.at(segment, u, 0, point);
  curves.at(segment, u, 1, speedVector);
  const q = worldToScreen(cam, point[0]!, point[1]!);
  drawArrow(
    pen,
    q,
    [q[0] + (speedVector[0]! / 3) * scale, q[1] - (speedVector[1]! / 3) * scale],
    th.velocity,
    2.25 * k,
    [7, 4],
  );
  drawMovingPoint(pen, q, `Q(${formatDecimal(s.t)})`, th, k, 6.5, 22);
}
