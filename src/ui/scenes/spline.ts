/** Scene `spline`: in preparation; the frame says what it will show. */
import type { Scene } from '../scene';
import { createSceneFrame } from '../sceneFrame';

export const splineScene: Scene = {
  id: 'spline',
  title: 'The loftsman’s spline',
  summary:
    'Drag the ducks: a strip of wood through them is a natural cubic spline, C2 at every duck.',
  mount(host) {
    const frame = createSceneFrame({ title: this.title, intro: [this.summary] });
    host.append(frame.element);
    return { destroy: () => frame.element.remove() };
  },
};
