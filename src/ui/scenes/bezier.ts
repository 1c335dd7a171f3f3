/** Scene `bezier`: in preparation; the frame says what it will show. */
import type { Scene } from '../scene';
import { createSceneFrame } from '../sceneFrame';

export const bezierScene: Scene = {
  id: 'bezier',
  title: 'Bezier curves',
  summary: 'P1…P4, the control polygon and hull; G_h = M_hb·G_b and de Casteljau’s construction.',
  mount(host) {
    const frame = createSceneFrame({ title: this.title, intro: [this.summary] });
    host.append(frame.element);
    return { destroy: () => frame.element.remove() };
  },
};
