/**
 * The movement path in the 3D view: the loop, its joints and mirrored handles to drag, the two
 * darts (constant dt and constant speed) with their drop lines, the beads at equal steps of time,
 * and on request the Frenet frame at the constant-speed dart.
 */
import type { FrenetFrame3, SpacePath, Vec3 } from '../../../math';
import {
  add3,
  basis,
  coefficients,
  evaluateInto,
  formatDecimal,
  geometryMatrix3,
  packCoefficients,
  scale3,
} from '../../../math';
import type { Theme } from '../../../render/palette';
import type { FrenetPicture, PathPicture } from '../../../render/pathRide';
import { drawFrenet, drawPath } from '../../../render/pathRide';
import type { SpaceFrame } from '../../../render/space';
import { glyphItem } from '../../../render/space';
import { appendChildren, h } from '../../kit/dom';
import type { FigureTheme } from '../../kit/figureTheme';
import type { Store } from '../../kit/store';
import type { SpaceHandle, SpaceView } from '../../parts/spaceView';
import { createSpaceView, fmtPoint3 } from '../../parts/spaceView';
import type { PathJoint, PathsState } from './pathState';
import { handleLabel, handlePosition, handleRole, moveHandle, pathOf } from './pathState';
import type { Glyph } from './ride';
import { RIDE_MODES, RIDE_NAMES, equalSteps, glyphAt } from './ride';
import { rideColor } from './speedPanel';
import { onScreen, screenWords } from '../../kit/texText';

/** Beads per ride: one every half second of a 12-second loop. */
const BEADS = 24;
/** A dart's length on the screen, px (more with projector strokes). */
const DART_PX = 40;
/** A dart's size in a view: smaller in a small one (a phone's draughtsman's views). */
function dartSize(frame: SpaceFrame): number {
  const room = Math.min(frame.camera.width, frame.camera.height) / 420;
  return DART_PX * Math.sqrt(frame.theme.strokeScale) * Math.min(1, Math.max(0.55, room));
}

/** A dart where the path stops (no direction): level, pointing along x. */
const LEVEL = { forward: [1, 0, 0], right: [0, -1, 0], top: [0, 0, 1] } as const;

/** Samples of each segment in the drawn loop. */
const SAMPLES_PER_SEGMENT = 64;

export interface PathFigure {
  readonly element: HTMLElement;
  readonly view: SpaceView;
  /** The darts at the state's time (what the panels show too). */
  glyphs(): readonly Glyph[];
  render(): void;
  destroy(): void;
}

interface Derived {
  readonly samples: Float64Array;
  readonly arms: readonly (readonly [Vec3, Vec3])[];
  readonly beads: Record<string, readonly Vec3[]>;
}

const derivedCache = new WeakMap<readonly PathJoint[], Derived>();

function derive(joints: readonly PathJoint[], path: SpacePath): Derived {
  const hit = derivedCache.get(joints);
  if (hit) return hit;
  const n = path.segments.length;
  const count = n * SAMPLES_PER_SEGMENT + 1;
  const samples = new Float64Array(3 * count);
  // Each segment's C = M·G packed once, then Horner into the samples: the same numbers as its
  // curve's jet(t).point, without the jet's arrays (a drag derives a new loop every frame).
  const packed = path.segments.map((seg) =>
    packCoefficients(coefficients(basis(seg.basis).matrix, geometryMatrix3(seg.geometry))),
  );
  for (let i = 0; i < count; i++) {
    const k = Math.min(n - 1, Math.floor(i / SAMPLES_PER_SEGMENT));
    evaluateInto(samples, 3 * i, packed[k]!, i / SAMPLES_PER_SEGMENT - k);
  }
  const arms = joints.flatMap((j): (readonly [Vec3, Vec3])[] => [
    [j.point, add3(j.point, j.handle)],
    [j.point, add3(j.point, scale3(j.handle, -1))],
  ]);
  const beads = Object.fromEntries(RIDE_MODES.map((m) => [m, equalSteps(path, m, BEADS)]));
  const value = { samples, arms, beads };
  derivedCache.set(joints, value);
  return value;
}

/** The Frenet frame as the picture draws it: the vectors that exist, and the osculating circle. */
function frenetPicture(frame: FrenetFrame3, theme: FigureTheme): FrenetPicture {
  const th = theme.current();
  const arrows = (
    [
      [frame.tangent, th.velocity, 'T'],
      [frame.normal, th.geometry[0]!, 'N'],
      [frame.binormal, th.curve, 'B'],
    ] as const
  ).flatMap(([d, color, label]) => (d.defined ? [{ direction: d.value, color, label }] : []));
  const k = frame.curvature;
  const t = frame.tangent;
  const n = frame.normal;
  // A circle larger than a few hundred units is a straight line to the eye: left out.
  if (!(k.defined && k.value > 1e-3 && t.defined && n.defined))
    return { point: frame.point, arrows };
  const r = 1 / k.value;
  return {
    point: frame.point,
    arrows,
    circle: {
      centre: add3(frame.point, scale3(n.value, r)),
      radius: r,
      u: scale3(n.value, -1),
      v: t.value,
      color: th.geometry[0]!,
    },
  };
}

/** The handles as last built, and from what. */
export interface BuiltHandles {
  readonly joints: readonly PathJoint[];
  readonly theme: Theme;
  readonly handles: readonly SpaceHandle[];
}

/**
 * The loop's handles as the 3D view shows them: joints as discs, handles as quiet diamonds. A
 * handle of a joint that is as `before` had it is `before`'s own (a drag moves one joint, and
 * every view then leaves the others' buttons, names and all, as they were).
 */
export function pathHandles(
  joints: readonly PathJoint[],
  theme: FigureTheme,
  before?: BuiltHandles,
): SpaceHandle[] {
  const th = theme.current();
  const same = before?.theme === th && before.joints.length === joints.length;
  return Array.from({ length: 3 * joints.length }, (_, i) => {
    const { joint, role } = handleRole(i, joints.length);
    if (same && before.joints[joint] === joints[joint]) return before.handles[i]!;
    const position = handlePosition(joints, i);
    const at = handleLabel(3 * joint);
    const what =
      role === 'joint'
        ? 'a joint'
        : `the handle ${role === 'out' ? 'after' : 'before'} joint ${at}`;
    return {
      label: handleLabel(i),
      position,
      color: role === 'joint' ? th.geometry[0]! : th.geometry[3]!,
      shape: role === 'joint' ? 'point' : 'tangent',
      quiet: role !== 'joint',
      description: `${handleLabel(i)}, ${what}, at ${fmtPoint3(position)}`,
    };
  });
}

/** What the live region says after a move: the point, and what the C1 rule moved with it. */
function announceMove(joints: readonly PathJoint[], index: number): string {
  const { role } = handleRole(index, joints.length);
  const moved = `${handleLabel(index)} moved to ${fmtPoint3(handlePosition(joints, index))}`;
  if (role === 'joint') return `${moved}; its handles came along.`;
  const count = 3 * joints.length;
  const mirror = ((role === 'out' ? index + 1 : index - 1) + count) % count;
  return `${moved}; ${handleLabel(mirror)} mirrored to ${fmtPoint3(handlePosition(joints, mirror))}.`;
}

/** The figure in words: the loop, its joints in three coordinates, and where the darts are. */
function describePath(joints: readonly PathJoint[], glyphs: readonly Glyph[]): string {
  const path = pathOf(joints);
  const points = joints.map((j, k) => `${handleLabel(3 * k)} = ${fmtPoint3(j.point)}`).join(', ');
  const darts = glyphs
    .map((g) => `the ${RIDE_NAMES[g.mode]} dart at ${fmtPoint3(g.sample.point)}`)
    .join(', ');
  return `A loop of ${joints.length} Bezier segments in space joined C1, ${formatDecimal(path.length)} units long, with joints ${points}. Now ${darts}.`;
}

/** The picture's lines: the loop, its arms, the beads and (on request) the Frenet frame. */
function pathPicture(s: PathsState, glyphs: readonly Glyph[], theme: FigureTheme): PathPicture {
  const d = derive(s.joints, pathOf(s.joints));
  const speed = glyphs.find((g) => g.mode === 'constant-speed');
  return {
    samples: d.samples,
    arms: d.arms,
    beads: s.showSteps
      ? RIDE_MODES.map((m) => ({
          points: d.beads[m]!,
          color: rideColor(theme, m),
          hollow: m === 'constant-dt',
        }))
      : [],
    frenet: s.showFrame && speed ? frenetPicture(speed.sample.frame, theme) : undefined,
  };
}

/** The legend under the figure, the rides' words in their colours. */
function pathLegend(): HTMLElement {
  const legend = h('p', { class: 'curve-legend paths-legend' });
  appendChildren(
    legend,
    'Discs: the joints; diamonds: their handles, mirrored through the joint (C1). ',
    h('span', { class: 'paths-key dt', text: 'Rings and the orange dart: constant dt' }),
    '; ',
    h('span', { class: 'paths-key speed', text: 'dots and the green dart: constant speed' }),
    ', each at 24 equal steps of time.',
    screenWords(
      onScreen(' Shift-drag moves a point up and down; drag the background to turn the view.'),
    ),
  );
  return legend;
}

export function createPathFigure(
  store: Store<PathsState>,
  theme: FigureTheme,
  onThreeViews: (on: boolean) => void,
): PathFigure {
  let glyphCache: { state?: PathsState; glyphs: readonly Glyph[] } = { glyphs: [] };
  const glyphs = (): readonly Glyph[] => {
    const s = store.get();
    if (glyphCache.state !== s) {
      const path = pathOf(s.joints);
      glyphCache = { state: s, glyphs: RIDE_MODES.map((m) => glyphAt(path, m, s.at)) };
    }
    return glyphCache.glyphs;
  };
  let built: BuiltHandles | undefined;
  const handles = (): readonly SpaceHandle[] => {
    const joints = store.get().joints;
    if (built?.joints !== joints || built.theme !== theme.current())
      built = { joints, theme: theme.current(), handles: pathHandles(joints, theme, built) };
    return built.handles;
  };
  const view = createSpaceView({
    label: 'Movement path',
    theme,
    threeViews: store.get().threeViews,
    onThreeViews,
    handles,
    moveHandle: (index, to) =>
      store.set((s) => ({ ...s, joints: moveHandle(s.joints, index, to) })),
    beginDrag() {
      const before = store.get().joints;
      return () => store.set((s) => ({ ...s, joints: before }));
    },
    draw(pen, frame) {
      const p = pathPicture(store.get(), glyphs(), theme);
      drawPath(pen, frame, p);
      if (p.frenet) drawFrenet(pen, frame, p.frenet);
    },
    marks: (frame) =>
      glyphs().map((g) =>
        glyphItem(
          frame,
          g.sample.point,
          g.pose ?? LEVEL,
          rideColor(theme, g.mode),
          dartSize(frame),
        ),
      ),
    dropPoints: () =>
      glyphs().map((g) => ({ position: g.sample.point, color: rideColor(theme, g.mode) })),
    fitPoints() {
      const d = derive(store.get().joints, pathOf(store.get().joints));
      const pts: Vec3[] = handles().map((hd) => hd.position);
      for (let i = 0; i < d.samples.length; i += 24)
        pts.push([d.samples[i]!, d.samples[i + 1]!, d.samples[i + 2]!]);
      return pts;
    },
    announce: (index) => announceMove(store.get().joints, index),
    describe: () => describePath(store.get().joints, glyphs()),
  });
  const element = h(
    'figure',
    { class: 'part paths-figure' },
    view.element,
    pathLegend(),
    view.live,
  );
  return {
    element,
    view,
    glyphs,
    render: () => view.render(),
    destroy() {
      view.destroy();
      element.remove();
    },
  };
}
