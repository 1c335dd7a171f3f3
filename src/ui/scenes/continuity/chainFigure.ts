/**
 * The joined path on the world plane: each segment in its own colour with its control polygon
 * (Bezier) or tangent arrows (Hermite), every control point a draggable handle, beads at equal
 * steps of t so speed can be seen standing still, and the point Q(t) with its velocity.
 */
import type { Vec2 } from '../../../math';
import { formatDecimal, formatPoint } from '../../../math';
import type { Camera } from '../../../render/camera';
import { screenToWorld } from '../../../render/camera';
import type { ChainPicture } from '../../../render/pictures/chain';
import { BEAD_STEP, drawChain, drawZoomHint } from '../../../render/pictures/chain';
import { h } from '../../kit/dom';
import type { Plane } from '../../parts/plane';
import { createPlane } from '../../parts/plane';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
import type { ChainCurves } from './chainCurves';
import { ChainHandles, MAX_EDITABLE_SEGMENTS } from './chainHandles';
import type { ChainState } from './chainState';
import { END_ROW, dragHandle, handlePosition, locate, rowLabel } from './chainState';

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

  const chainHandles = new ChainHandles();
  // The plane asks for handles before createPlane has returned it to us.
  const stage: { plane?: Plane } = {};

  const plane = createPlane({
    theme: options.theme,
    label:
      'Joined segments: drag any control point, or focus one with Tab and move it with the arrow keys',
    handles() {
      chainHandles.sync(store.get(), stage.plane?.camera(), options.theme.current());
      return chainHandles.handles;
    },
    moveHandle(index, to) {
      const ref = chainHandles.refs[index];
      if (ref) store.set((s) => dragHandle(s, ref, to));
    },
    beginDrag() {
      const before = store.get().segments;
      return () => store.set((s) => ({ ...s, segments: before }));
    },
    draw(pen, cam, th) {
      drawChain(pen, cam, th, chainPicture(store.get(), curves), curves);
      if (chainHandles.dense) drawZoomHint(pen, th, MAX_EDITABLE_SEGMENTS);
    },
    fitPoints: () => chainFitPoints(store.get(), curves),
    describe: () => describeChain(store.get(), curves, options.describeJoint()),
    announce(index) {
      const hd = chainHandles.handles[index];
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
      legend.textContent = legendText(s.basis, joined);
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
      if (cam && someHandleOutside(store.get(), cam)) plane.fit();
    },
    destroy() {
      plane.destroy();
      element.remove();
    },
  };
}

function legendText(basis: ChainState['basis'], joined: boolean): string {
  const joint = joined ? '; the green handle is the joint two segments share' : '';
  return `${LEGENDS[basis]}${joint}. Beads mark equal steps of t (Δt = ${BEAD_STEP}): where they spread apart the point moves faster. The dashed arrow is the velocity Q′(t), drawn at a third of its length.`;
}

/** What a fit keeps in view: every control point, and the curve (every fourth sample). */
function chainFitPoints(s: ChainState, curves: ChainCurves): Vec2[] {
  const points: Vec2[] = [];
  for (const g of s.segments)
    for (let r = 0; r < 4; r++) points.push(handlePosition(s.basis, g, r));
  const samples = curves.samples;
  for (let i = 0; i + 1 < samples.length; i += 8) points.push([samples[i]!, samples[i + 1]!]);
  return points;
}

/** Whether some control point has left the camera's view. */
function someHandleOutside(s: ChainState, cam: Camera): boolean {
  const [left, top] = screenToWorld(cam, 0, 0);
  const [right, bottom] = screenToWorld(cam, cam.width, cam.height);
  return s.segments.some((g) =>
    [0, 1, 2, 3].some((r) => {
      const [x, y] = handlePosition(s.basis, g, r);
      return x < left || x > right || y < bottom || y > top;
    }),
  );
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
