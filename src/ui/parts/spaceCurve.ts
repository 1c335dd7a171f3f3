/**
 * One curve in the 3D view: the handles of its basis (four points, or Hermite's endpoints and
 * tangent tips), the control polygon or tangent arrows, the curve, its shadow, Q(t) with its drop
 * line and, on request, Q'(t). Bound to any store whose state has `{ basis, geometry:
 * GeometryVector3, t }` (SpaceCurveState): the lab's 3D mode mounts it as the 2D lab mounts
 * curveView.
 */
import type { GeometryVector3, Vec3 } from '../../math';
import { basis, formatDecimal } from '../../math';
import type { SpaceCurvePicture } from '../../render/spaceCurve';
import { drawSpaceCurve, spaceCurveMarks } from '../../render/spaceCurve';
import { Disposer, h } from '../kit/dom';
import type { FigureTheme } from '../kit/figureTheme';
import { APP_THEME } from '../kit/figureTheme';
import type { Store } from '../kit/store';
import type { SpaceCurveState } from './spaceCurveState';
import { deriveSpaceCurve, moveSpaceHandle, spaceCurveAt, spaceHandlesOf } from './spaceCurveState';
import type { SpaceHandle, SpaceView } from './spaceView';
import { createSpaceView, fmtPoint3 } from './spaceView';
import { appendProse, onScreen } from '../kit/texText';
import type { Prose } from '../kit/texText';

/** How a state holds its curve in space: the lab keeps G's z column beside the plane's G. */
export interface SpaceCurveLens<S> {
  read(s: S): SpaceCurveState;
  withGeometry(s: S, g: GeometryVector3): S;
}

export interface SpaceCurveViewOptions {
  /** Accessible name of the figure (default "Space curve"). */
  readonly label?: string;
  readonly theme?: FigureTheme;
  /** Open with the top, front and side views beside the 3D view. */
  readonly threeViews?: boolean;
  onThreeViews?(on: boolean): void;
}

export interface SpaceCurveView {
  /** The figure: the view and its legend. */
  readonly element: HTMLElement;
  readonly view: SpaceView;
  render(): void;
  fit(): void;
  destroy(): void;
}

/** The figure in words: the basis, each row of G in three coordinates, and Q(t). */
export function describeSpaceCurve(s: SpaceCurveState): string {
  const b = basis(s.basis);
  const rows = s.geometry.map((g, i) => `${b.labels[i as 0]} = ${fmtPoint3(g)}`).join(', ');
  return `${b.name} curve in space with ${rows}. Q(${formatDecimal(s.t)}) = ${fmtPoint3(spaceCurveAt(s).point)}.`;
}

/** What the picture needs of the state, in the theme's colours. */
export function spaceCurvePicture(
  s: SpaceCurveState,
  colors: readonly string[],
): SpaceCurvePicture {
  const handles = spaceHandlesOf(s.basis, s.geometry);
  const { point, velocity } = spaceCurveAt(s);
  const base = {
    samples: deriveSpaceCurve(s).samples,
    point,
    pointLabel: `Q(${formatDecimal(s.t)})`,
    velocity: s.showVelocity ? velocity : undefined,
  };
  if (s.basis !== 'hermite') return { ...base, polygon: s.geometry };
  // R1 leaves P1; R4 arrives at P4 (each drawn a third of its length, to its handle).
  const arrows = handles
    .filter((hd) => hd.role === 'tangent' && hd.anchor)
    .map((hd) => ({
      from: hd.row === 2 ? hd.anchor! : hd.position,
      to: hd.row === 2 ? hd.position : hd.anchor!,
      color: colors[hd.row] ?? '#333',
    }));
  return { ...base, arrows };
}

/** The curve's handles as the view shows them: a point or a tangent tip, in its row's colour. */
export function spaceCurveHandles(s: SpaceCurveState, colors: readonly string[]): SpaceHandle[] {
  return spaceHandlesOf(s.basis, s.geometry).map((hd) => ({
    label: hd.label,
    position: hd.position,
    color: colors[hd.row] ?? '#333',
    shape: hd.role === 'tangent' ? 'tangent' : 'point',
    description:
      hd.role === 'tangent'
        ? `Tangent ${hd.label} = ${fmtPoint3(s.geometry[hd.row as 0])}, handle`
        : undefined,
  }));
}

/** What "Fit view" frames: the handles and every 8th sample of the curve. */
export function spaceCurveFitPoints(s: SpaceCurveState): Vec3[] {
  const { samples } = deriveSpaceCurve(s);
  const pts = spaceHandlesOf(s.basis, s.geometry).map((hd) => hd.position);
  for (let i = 0; i < samples.length; i += 24)
    pts.push([samples[i]!, samples[i + 1]!, samples[i + 2]!]);
  return pts;
}

const SPACE_CURVE_LEGEND: Prose = [
  onScreen(
    'Drag a point to move it across the view; Shift-drag (or “Drag: height”) moves it up and down. ',
  ),
  'Dashed lines drop each point to the ground z = 0; the grey line is the curve’s shadow there.',
  onScreen(' Drag the background to turn the view.'),
];

export function createSpaceCurveView<S extends SpaceCurveState>(
  store: Store<S>,
  options?: SpaceCurveViewOptions,
): SpaceCurveView;
export function createSpaceCurveView<S>(
  store: Store<S>,
  options: SpaceCurveViewOptions,
  lens: SpaceCurveLens<S>,
): SpaceCurveView;
export function createSpaceCurveView<S>(
  store: Store<S>,
  options: SpaceCurveViewOptions = {},
  lens: SpaceCurveLens<S> = {
    read: (s) => s as unknown as SpaceCurveState,
    withGeometry: (s, geometry) => ({ ...s, geometry }),
  },
): SpaceCurveView {
  const disposer = new Disposer();
  const curve = (): SpaceCurveState => lens.read(store.get());
  const figureTheme = options.theme ?? APP_THEME;
  const colors = () => figureTheme.current().geometry;
  let picture: { state?: S; value?: SpaceCurvePicture } = {};
  const pictureOf = (s: S): SpaceCurvePicture => {
    if (picture.state !== s)
      picture = { state: s, value: spaceCurvePicture(lens.read(s), colors()) };
    return picture.value!;
  };
  const view = createSpaceView({
    label: options.label ?? 'Space curve',
    theme: figureTheme,
    threeViews: options.threeViews,
    onThreeViews: options.onThreeViews,
    handles: () => spaceCurveHandles(curve(), colors()),
    moveHandle(index, to) {
      store.set((state) => {
        const s = lens.read(state);
        return lens.withGeometry(state, moveSpaceHandle(s.basis, s.geometry, index, to));
      });
    },
    beginDrag() {
      const before = curve().geometry;
      return () => store.set((s) => lens.withGeometry(s, before));
    },
    draw: (pen, frame) => drawSpaceCurve(pen, frame, pictureOf(store.get())),
    marks: (frame) => spaceCurveMarks(frame, pictureOf(store.get())),
    dropPoints: () => [
      { position: pictureOf(store.get()).point, color: figureTheme.current().point },
    ],
    fitPoints: () => spaceCurveFitPoints(curve()),
    announce(index) {
      const s = curve();
      return `${basis(s.basis).labels[index as 0]} moved to ${fmtPoint3(s.geometry[index as 0])}`;
    },
    describe: () => describeSpaceCurve(curve()),
  });
  const legend = appendProse(h('p', { class: 'curve-legend' }), SPACE_CURVE_LEGEND);
  const element = h('figure', { class: 'part space-curve-view' }, view.element, legend, view.live);
  disposer.add(
    store.subscribe((s, prev) => {
      if (lens.read(s).basis !== lens.read(prev).basis) view.keepInView();
      else view.render();
    }),
  );
  return {
    element,
    view,
    render: () => view.render(),
    fit: () => view.fit(),
    destroy() {
      disposer.dispose();
      view.destroy();
      element.remove();
    },
  };
}
