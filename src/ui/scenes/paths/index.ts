/**
 * Scene `paths`: the lecture's movement paths. A loop of Bezier segments in space, joined C1, and
 * two darts that ride it in the same time — one stepping t evenly (constant dt), one stepping the
 * distance evenly (constant speed) — with their speeds over the loop, so the student sees that
 * equal steps of t are not equal steps along the curve; the Frenet frame and the curvature at the
 * constant-speed dart on request. The path is dragged in the 3D view (parts/spaceView.ts); its
 * state and URL are pathState.ts, the rides ride.ts, the body pathsScene.ts.
 */
import './paths.css';
import { defineScene } from '../../kit/scene';
import { buildPaths } from './pathsScene';
import type { PathsState } from './pathState';
import { PATHS_HISTORY, defaultPathsState, parsePathsParams, pathsParams } from './pathState';
import { onScreen } from '../../kit/texText';

export const scene = defineScene<PathsState, PathsState['joints']>({
  intro: [
    'A camera or an object flying through a scene follows a path of cubic segments in space, $\\mathbf{Q}(t) = [x(t)\\ y(t)\\ z(t)]$, joined $C^1$. Two darts ride this one in the same 12 seconds: the orange one steps $t$ evenly (constant $dt$), the green one steps the distance along the path evenly (constant speed).',
    [
      "Equal steps of $t$ are not equal steps along the curve: where the control points lie far apart the orange dart races, where they bunch it crawls — the speed $|\\mathbf{Q}'(t)|$ changes.",
      onScreen(' Drag the joints and handles and watch both.'),
    ],
  ],
  parse: parsePathsParams,
  // Reset puts the path back; the three views stay as they are.
  defaults: (s) => ({ ...defaultPathsState(), threeViews: s.threeViews }),
  params: pathsParams,
  // A drag writes the URL once it settles, not on every frame.
  paramsDelayMs: 200,
  history: PATHS_HISTORY,
  build: buildPaths,
});
