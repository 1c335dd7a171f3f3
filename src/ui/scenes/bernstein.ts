/** Scene `bernstein`: in preparation; the frame says what it will show. */
import type { Scene } from '../scene';
import { createSceneFrame } from '../sceneFrame';

export const bernsteinScene: Scene = {
  id: 'bernstein',
  title: 'Bernstein polynomials',
  summary: 'Degree 1 to 12: partition of unity, symmetry, and the maximum of B_i at i/n.',
  mount(host) {
    const frame = createSceneFrame({ title: this.title, intro: [this.summary] });
    host.append(frame.element);
    return { destroy: () => frame.element.remove() };
  },
};
