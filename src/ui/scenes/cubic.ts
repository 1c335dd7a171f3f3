/** Scene `cubic`: in preparation; the frame says what it will show. */
import type { Scene } from '../scene';
import { createSceneFrame } from '../sceneFrame';

export const cubicScene: Scene = {
  id: 'cubic',
  title: 'The cubic in the power basis',
  summary:
    'Edit the coefficients C (rows a, b, c, d); watch Q(t) = T·C and its velocity Q′(t) = T′·C.',
  mount(host) {
    const frame = createSceneFrame({ title: this.title, intro: [this.summary] });
    host.append(frame.element);
    return { destroy: () => frame.element.remove() };
  },
};
