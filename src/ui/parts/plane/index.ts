/**
 * A y-up world plane on a canvas with draggable, focusable control points: the
 * shared stage of every figure that lets a student move points (the curve view,
 * the spline's ducks, joined segments, …). The figure says what the handles
 * are, what moving one means, and what to draw; the plane does the rest —
 * camera (fit, pan, wheel and pinch zoom), Pointer Events with capture, the
 * keyboard, a polite live region, and crisp high-DPI drawing. Its pieces:
 * dom (the elements), view and fitPolicy (the camera and when it fits), painter
 * and gridCache (the picture), handleButtons and handleGestures (the points and
 * what moves them), panZoom (the background), words (the live region and the
 * text alternative).
 */
import { createSurface } from '../../../render/surface';
import { Disposer } from '../../kit/dom';
import { createPlaneDom } from './dom';
import { createGridCache } from './gridCache';
import { createHandleButtons } from './handleButtons';
import { attachHandle, createDragSession } from './handleGestures';
import { createPainter } from './painter';
import { attachPanZoom } from './panZoom';
import type { HandleFocus, Plane, PlaneOptions } from './types';
import { createPlaneView } from './view';
import { createPlaneWords } from './words';

export type { Plane, PlaneHandle, PlaneOptions } from './types';
export { LABEL_LIMIT } from '../../../render/handles';
export { DESCRIBE_PAUSE_MS } from './words';

export function createPlane(options: PlaneOptions): Plane {
  const disposer = new Disposer();
  const theme = options.theme;
  const dom = createPlaneDom(options.label);
  const focus: HandleFocus = { active: -1, hovered: -1 };
  const session = createDragSession(disposer);
  const surface = createSurface(dom.canvas, () => {
    session.layoutStale = true;
    view.resized();
  });
  const render = (): void => painter.render();
  const requestRender = (): void => painter.requestRender();
  const holding = (): boolean => focus.active !== -1;
  const view = createPlaneView({ options, theme, surface, holding, render, requestRender });
  const words = createPlaneWords(dom.live, dom.description, options);
  const grid = createGridCache(dom.canvas, () => surface.dpr);
  const { element, fitButton, canvas } = dom;
  const shared = { options, theme, view, focus, words };
  const gestures = { ...shared, element, fitButton, session, requestRender };
  const buttons = createHandleButtons(dom.handleLayer, (b, i) => attachHandle(b, i, gestures));
  const painter = createPainter({
    ...shared,
    canvas,
    surface,
    grid,
    buttons,
    caption: options.caption,
  });
  for (const part of [surface, view, words, grid, painter]) disposer.add(() => part.destroy());
  attachPanZoom(dom, view, requestRender, disposer);
  return {
    element,
    live: dom.live,
    description: dom.description,
    render,
    requestRender,
    fit: view.fit,
    keepInView: view.keepInView,
    camera: view.camera,
    drawTo: painter.drawTo,
    destroy() {
      session.end?.();
      disposer.dispose();
      element.remove();
    },
  };
}
