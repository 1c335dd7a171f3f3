/**
 * Any other scene of the lecture, embedded whole: the scene mounts into the
 * figure as it mounts into the app, with the figure standing in for the app's
 * URL (its `params` come from the element's attributes, and what the scene
 * records with setParams comes back out as attributes and `change` events).
 */
import { h } from '../ui/kit/dom';
import type { Scene, SceneInstance } from '../ui/kit/scene';
import { undoShortcut } from '../ui/kit/undoKeys';

export interface SceneFigure {
  readonly element: HTMLElement;
  destroy(): void;
}

export function createSceneFigure(
  scene: Scene,
  params: URLSearchParams,
  notify: (messages: readonly string[]) => void,
  onParams: (params: Readonly<Record<string, string>>) => void,
): SceneFigure {
  // The scene's own stylesheet is scoped under [data-scene="<id>"], as in the app.
  const element = h('div', { class: 'scene-host cf-scene', 'data-scene': scene.id });
  const instance: SceneInstance = scene.mount(element, {
    params,
    notify,
    setParams: (p) => onParams({ ...p }),
  });
  // Ctrl+Z from inside this figure undoes in it (a page may embed several).
  element.addEventListener('keydown', (e) => {
    const action = undoShortcut(e);
    if (!action || !instance.history) return;
    e.preventDefault();
    instance.history[action]();
  });
  return {
    element,
    destroy() {
      instance.destroy();
      element.remove();
    },
  };
}
