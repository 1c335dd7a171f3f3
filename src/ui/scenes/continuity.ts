/** Scene `continuity`: in preparation; the frame says what it will show. */
import type { Scene } from '../scene';
import { createSceneFrame } from '../sceneFrame';

export const continuityScene: Scene = {
  id: 'continuity',
  title: 'Continuity across segments',
  summary: 'Join two segments; enforce C0, G1, C1 or C2 and see the jumps in the derivatives.',
  mount(host) {
    const frame = createSceneFrame({ title: this.title, intro: [this.summary] });
    host.append(frame.element);
    return { destroy: () => frame.element.remove() };
  },
};
