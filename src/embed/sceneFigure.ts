/**
 * Any other scene of the lecture, embedded whole: the scene mounts into the
 * figure as it mounts into the app, with the figure standing in for the app's
 * URL (its `params` come from the element's attributes, and what the scene
 * records with setParams comes back out as attributes and `change` events) and
 * for the app's settings (the figure's own theme and projector attributes).
 */
import { h } from '../ui/kit/dom';
import type { SceneCard, SceneContext, SceneDefinition } from '../ui/kit/scene';
import { undoShortcut } from '../ui/kit/undoKeys';

export interface SceneFigure {
  readonly element: HTMLElement;
  /** Resolves once the scene shows all it opened with (the lab in 3D: its 3D view's chunk). */
  readonly ready: Promise<void>;
  destroy(): void;
}

export function createSceneFigure(
  card: SceneCard,
  definition: SceneDefinition,
  context: SceneContext,
): SceneFigure {
  // The scene's own stylesheet is scoped under [data-scene="<id>"], as in the app.
  const element = h('div', { class: 'scene-host cf-scene', 'data-scene': card.id });
  const instance = definition.mount(element, context, card);
  // Ctrl+Z from inside this figure undoes in it (a page may embed several).
  element.addEventListener('keydown', (e) => {
    const action = undoShortcut(e);
    if (!action || !instance.history) return;
    e.preventDefault();
    instance.history[action]();
  });
  return {
    element,
    ready: instance.ready ?? Promise.resolve(),
    destroy() {
      instance.destroy();
      element.remove();
    },
  };
}
