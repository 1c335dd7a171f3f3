/** Scene `constraints`: in preparation; the frame says what it will show. */
import type { Scene } from '../scene';
import { createSceneFrame } from '../sceneFrame';

export const constraintsScene: Scene = {
  id: 'constraints',
  title: 'From constraints to a basis matrix',
  summary:
    'Pick four constraints; see each as a row of A, and M = A⁻¹ computed exactly in fractions.',
  mount(host) {
    const frame = createSceneFrame({ title: this.title, intro: [this.summary] });
    host.append(frame.element);
    return { destroy: () => frame.element.remove() };
  },
};
