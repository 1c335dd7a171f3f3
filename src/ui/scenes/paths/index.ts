/**
 * Scene `paths`: the lecture's movement paths. A loop of Bezier segments in space, joined C1, and
 * two darts that ride it in the same time — one stepping t evenly (constant dt), one stepping the
 * distance evenly (constant speed) — with their speeds over the loop, so the student sees that
 * equal steps of t are not equal steps along the curve; the Frenet frame and the curvature at the
 * constant-speed dart on request. The path is dragged in the 3D view (parts/spaceView.ts); its
 * state and URL are pathState.ts, the rides ride.ts.
 */
import './paths.css';
import type { Scene, SceneContext, SceneInstance } from '../../kit/scene';
import { createStore } from '../../kit/store';
import { storeHistory } from '../../kit/undo';
import { mountPaths } from './pathsScene';
import { PATHS_HISTORY, parsePathsParams } from './pathState';

export const PATHS_TITLE = 'Movement paths';
export const PATHS_SUMMARY =
  'C1 segments in space and two darts riding them: constant dt against constant speed.';

/**
 * What every scene's entry does, in one place (the scene kit will take it over): read the URL,
 * say what was ignored, make the store and its history, build the scene, and take it all down.
 */
function mount(host: HTMLElement, context: SceneContext): SceneInstance {
  const parsed = parsePathsParams(context.params);
  context.notify(parsed.messages);
  const store = createStore(parsed.value);
  const history = storeHistory(store, PATHS_HISTORY);
  const scene = mountPaths(host, context, store, history);
  return {
    history,
    destroy() {
      scene.destroy();
      history.destroy();
      store.destroy();
    },
  };
}

export const pathsScene: Scene = { id: 'paths', title: PATHS_TITLE, summary: PATHS_SUMMARY, mount };
