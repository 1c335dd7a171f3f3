/** Scene `representations`: in preparation; the frame says what it will show. */
import type { Scene } from '../scene';
import { createSceneFrame } from '../sceneFrame';

export const representationsScene: Scene = {
  id: 'representations',
  title: 'Three ways to write a curve',
  summary:
    'A curve that is not a function: explicit y = f(x) fails, implicit f(x, y) = 0 is a level set, parametric (f(u), g(u)) traces it.',
  mount(host) {
    const frame = createSceneFrame({ title: this.title, intro: [this.summary] });
    host.append(frame.element);
    return { destroy: () => frame.element.remove() };
  },
};
