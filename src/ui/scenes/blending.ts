/** Scene `blending`: in preparation; the frame says what it will show. */
import type { Scene } from '../scene';
import { createSceneFrame } from '../sceneFrame';

export const blendingScene: Scene = {
  id: 'blending',
  title: 'Blending functions',
  summary: 'Q(t) = B(t)·G as a weighted sum: the weights at t, and the point built tip to tail.',
  mount(host) {
    const frame = createSceneFrame({ title: this.title, intro: [this.summary] });
    host.append(frame.element);
    return { destroy: () => frame.element.remove() };
  },
};
