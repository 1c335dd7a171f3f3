/**
 * The 3D view's cameras: the orbit camera of the 3D view, and one target and scale that the
 * three draughtsman's views share (so top and front line up along x, front and side along z).
 * Each is "fitted" until the student pans, turns or zooms it; a fitted view refits when its
 * canvas is resized, the theme's type grows, or the projection changes.
 */
import type { Vec3 } from '../../math';
import type { OrbitCamera, Projection } from '../../render/camera3d';
import {
  defaultOrbitCamera,
  draughtsmanView,
  fitOrbitCamera,
  projector,
} from '../../render/camera3d';
import type { SpaceViewId } from './spaceMoves';
import { fitBalanced, standardCamera } from './spaceMoves';

/** What the cameras know of a view: which it is and its canvas's size in CSS px. */
export interface CameraStage {
  readonly id: SpaceViewId;
  size(): { width: number; height: number };
}

export interface ViewCameras {
  /** A view's camera at its canvas's size (undefined before its first fit). */
  cameraOf(s: CameraStage): OrbitCamera | undefined;
  /** Frames the 3D view, and the draughtsman's views when `three`. */
  fit(three: boolean): void;
  /** The standard view (from the front left, 30° up), then a fit. */
  reset(three: boolean): void;
  /** A canvas was resized: a fitted (or never fitted) view refits, unless a point is in hand. */
  resized(s: CameraStage, three: boolean, holding: boolean): void;
  /** The type or strokes changed: fitted views refit. */
  restyled(three: boolean): void;
  /** The three views were switched on or off: every view refits at its next size. */
  relayout(on: boolean): void;
  projection(): Projection;
  /** Returns false when the projection was that already. */
  setProjection(p: Projection): boolean;
  /** The student turned, panned or zoomed the 3D view. */
  setMain(cam: OrbitCamera): void;
  /** The student panned or zoomed a draughtsman's view: its target and scale are all three's. */
  setOrtho(cam: OrbitCamera): void;
  /** Whether every point is on every shown canvas, `margin` px inside it. */
  inView(points: readonly Vec3[], shown: readonly CameraStage[], margin: number): boolean;
}

const padding = (w: number, h: number) => Math.max(36, Math.min(w, h) * 0.08);

/** The 3D view fitted to the points, its angles and projection kept (undefined: no size yet). */
function fitMainCamera(
  main: OrbitCamera | undefined,
  stage: CameraStage,
  points: readonly Vec3[],
): OrbitCamera | undefined {
  const { width, height } = stage.size();
  if (width < 2) return undefined;
  const base = main ?? defaultOrbitCamera(width, height);
  return fitBalanced({ ...base, width, height }, points, padding(width, height));
}

/**
 * The draughtsman's views' one camera: each view's fit, and of them the widest (smallest scale),
 * so that all three show everything at one scale and line up.
 */
function fitOrthoCamera(
  ortho: OrbitCamera | undefined,
  stages: readonly CameraStage[],
  points: readonly Vec3[],
): OrbitCamera | undefined {
  const fits = stages.flatMap((s) => {
    const { width, height } = s.size();
    if (width < 2 || s.id === 'main') return [];
    const base = ortho ?? defaultOrbitCamera(width, height);
    const cam = { ...draughtsmanView(base, s.id), width, height };
    return [fitOrbitCamera(cam, points, padding(width, height))];
  });
  if (fits.length === 0) return undefined;
  const widest = fits.reduce((a, b) => (b.distance > a.distance ? b : a));
  return { ...widest, yaw: 0, pitch: 0 };
}

/** The standard view (from the front left, 30° up) of the 3D view, once its canvas has a size. */
function standardView(main: OrbitCamera | undefined, stage: CameraStage): OrbitCamera | undefined {
  if (main) return standardCamera(main);
  const { width, height } = stage.size();
  return width >= 2 ? defaultOrbitCamera(width, height) : undefined;
}

/** Whether every point projects onto the camera's canvas, `margin` px inside its edges. */
function onCanvas(cam: OrbitCamera, points: readonly Vec3[], margin: number): boolean {
  // One projector for all the points (a drag asks this of every view on every move).
  const at = projector(cam);
  return points.every((point) => {
    const p = at(point);
    return (
      p.visible &&
      p.x >= margin &&
      p.y >= margin &&
      p.x <= cam.width - margin &&
      p.y <= cam.height - margin
    );
  });
}

/**
 * The cameras' state and what may change it: one short closure per operation over the same four
 * variables, kept as one object so the state has one owner.
 */
export function createViewCameras(
  stages: readonly CameraStage[],
  fitPoints: () => readonly Vec3[],
): ViewCameras {
  let main: OrbitCamera | undefined;
  let ortho: OrbitCamera | undefined;
  let mainFitted = false;
  let orthoFitted = false;
  const mainStage = stages.find((s) => s.id === 'main')!;

  /** What a fit frames: the figure's points and where their drop lines land on the ground. */
  const framed = (): Vec3[] => {
    const points = fitPoints();
    return [...points, ...points.map((p): Vec3 => [p[0], p[1], 0])];
  };

  function fitMain(): void {
    const fitted = fitMainCamera(main, mainStage, framed());
    if (fitted) [main, mainFitted] = [fitted, true];
  }
  function fitOrtho(): void {
    const fitted = fitOrthoCamera(ortho, stages, framed());
    if (fitted) [ortho, orthoFitted] = [fitted, true];
  }

  const fit = (three: boolean): void => {
    fitMain();
    if (three) fitOrtho();
  };

  const cameraOf = (s: CameraStage): OrbitCamera | undefined => {
    const size = s.size();
    if (s.id === 'main') return main && { ...main, ...size };
    return ortho && { ...draughtsmanView(ortho, s.id), ...size };
  };

  return {
    cameraOf,
    fit,
    reset(three) {
      main = standardView(main, mainStage);
      fit(three);
    },
    resized(s, three, holding) {
      if (s.id === 'main') {
        if (!main || (mainFitted && !holding)) fitMain();
      } else if (three && (!ortho || (orthoFitted && !holding))) fitOrtho();
    },
    restyled(three) {
      if (mainFitted) fitMain();
      if (three && orthoFitted) fitOrtho();
    },
    relayout(on) {
      if (on) orthoFitted = true;
      mainFitted = true;
    },
    projection: () => main?.projection ?? 'perspective',
    setProjection(p) {
      if (!main || main.projection === p) return false;
      main = { ...main, projection: p };
      // The same size at the target either way (camera3d.ts); the ends may need room.
      if (mainFitted) fitMain();
      return true;
    },
    setMain(cam) {
      main = cam;
      mainFitted = false;
    },
    setOrtho(cam) {
      ortho = { ...cam, yaw: 0, pitch: 0 };
      orthoFitted = false;
    },
    inView: (points, shown, margin) =>
      shown.every((s) => {
        const cam = cameraOf(s);
        return !cam || cam.width < 2 || onCanvas(cam, points, margin);
      }),
  };
}
