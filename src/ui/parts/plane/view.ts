/**
 * A plane's camera and its fit policy (fitPolicy.ts): the view fits the figure at first and on
 * "Fit view"; a fitted one refits when the window, the type size or the stroke scale changes
 * (projector mode) or a handle would be cut off; once the student pans or zooms the view is
 * theirs and keeps their scale and corner; a handle walked off with the keys is followed.
 */
import type { Camera } from '../../../render/camera';
import { boundsOf, fitCamera, panBy, resizeCamera } from '../../../render/camera';
import type { Surface } from '../../../render/surface';
import type { FigureTheme } from '../../kit/figureTheme';
import {
  allInView,
  fittedCamera,
  followPan,
  IN_VIEW_MARGIN,
  refitsOnResize,
  refitsOnTheme,
  typeOf,
} from './fitPolicy';
import type { FitState } from './fitPolicy';
import { DRAG_MARGIN } from './gestureMath';
import type { PlaneOptions } from './types';

export interface PlaneView {
  camera(): Camera | undefined;
  /** The camera for a picture `width` × `height` px (an export): this one, resized. */
  cameraFor(width: number, height: number): Camera;
  /** Frames the whole figure and paints. */
  fit(): void;
  /** The student moves the view (pan, zoom): it is theirs from now on, at `next`. */
  handOver(next?: Camera): void;
  /** Keeps handle `index`, moved by the keys, in view at the next paint. */
  follow(index: number): void;
  /** Before a paint: the view follows the handle the keys moved, if one is off the canvas. */
  settle(): void;
  /** The canvas changed size. */
  resized(): void;
  /** Refits if a handle is off the canvas; otherwise just paints. */
  keepInView(): void;
  destroy(): void;
}

export interface PlaneViewDeps {
  readonly options: Pick<PlaneOptions, 'fitPoints' | 'handles'>;
  readonly theme: FigureTheme;
  readonly surface: Pick<Surface, 'width' | 'height'>;
  /** A point is in hand: the view stays put under the pointer until it is let go. */
  holding(): boolean;
  render(): void;
  requestRender(): void;
}

export function createPlaneView(deps: PlaneViewDeps): PlaneView {
  const { options, theme, surface } = deps;
  let cam: Camera | undefined;
  /** The view is still a fitted one: the student has not panned or zoomed since. */
  let fitted = false;
  /** The type size and stroke scale of the last fit. */
  let fittedType = '';
  /** What the canvas's last size was laid out for: the window's size and the type. */
  let sizedFor = '';
  /** A handle moved by the keys, to be kept in view at the next paint (-1: none). */
  let following = -1;
  const state = (): FitState => ({ fitted, holding: deps.holding() });
  const outerKey = (): string =>
    `${window.innerWidth}x${window.innerHeight} ${typeOf(theme.current())}`;
  const inView = (): boolean => !cam || allInView(cam, options.handles(), IN_VIEW_MARGIN);

  /** The camera that shows the whole figure; the view is a fitted one from now on. */
  function fittedCam(): Camera {
    fitted = true;
    fittedType = typeOf(theme.current());
    return fittedCamera(options.fitPoints(), surface.width, surface.height);
  }
  function fit(): void {
    if (surface.width < 2) return;
    cam = fittedCam();
    deps.render();
  }

  function resized(): void {
    const outer = outerKey();
    const outerChanged = outer !== sizedFor;
    sizedFor = outer;
    // fit() paints; painting again here drew every new figure twice.
    if (!cam) {
      fit();
      return;
    }
    cam = resizeCamera(cam, surface.width, surface.height);
    if (refitsOnResize(state(), outerChanged, inView)) fit();
    else deps.render();
  }

  const stopTheme = watchType(theme, {
    changed: () => refitsOnTheme(state(), typeOf(theme.current()), fittedType),
    refit: () => (fitted && !deps.holding() ? fit() : deps.render()),
    settled: () => (sizedFor = outerKey()),
    repaint: deps.requestRender,
  });

  return {
    camera: () => cam,
    cameraFor: (width, height) =>
      cam
        ? resizeCamera(cam, width, height)
        : fitCamera(boundsOf(options.fitPoints()), width, height),
    fit,
    handOver(next) {
      fitted = false;
      if (next) cam = next;
    },
    follow(index) {
      following = index;
    },
    settle() {
      const hd = following === -1 ? undefined : options.handles()[following];
      following = -1;
      const pan = hd && cam && followPan(cam, hd.position, DRAG_MARGIN);
      if (pan && cam) cam = fitted ? fittedCam() : panBy(cam, pan[0], pan[1]);
    },
    resized,
    keepInView() {
      if (!inView()) fit();
      else deps.render();
    },
    destroy: stopTheme,
  };
}

/** What a view does when its theme changes. */
interface TypeWatch {
  /** Whether the change asks for a refit (a fitted view whose type changed). */
  changed(): boolean;
  /** Refits, or paints if the view is no longer a fitted one by then. */
  refit(): void;
  /** A frame after the refit: the canvas has the size the new type gave it. */
  settled(): void;
  /** Any other change: paints in the next frame. */
  repaint(): void;
}

/**
 * Larger type or thicker strokes (projector mode) need more room: a fitted view refits in the
 * frame, and again when the canvas reports the size the new type gave it (in that frame, if
 * any). A frame later the size is the new type's, whether or not it changed. Returns the
 * unsubscribe.
 */
function watchType(theme: FigureTheme, on: TypeWatch): () => void {
  let frame = 0;
  const stop = theme.onChange(() => {
    if (!on.changed()) {
      on.repaint();
      return;
    }
    cancelAnimationFrame(frame);
    frame = requestAnimationFrame(() => {
      on.refit();
      frame = requestAnimationFrame(() => {
        frame = 0;
        on.settled();
      });
    });
  });
  return () => {
    stop();
    cancelAnimationFrame(frame);
  };
}
