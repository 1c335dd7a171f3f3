/**
 * A scene mounted out of sight, only to be composed for paper: laid out as the app lays it out
 * (the app's main column, the scene's own CSS), drawn, then taken down. Its URL writes and its
 * messages go nowhere but `messages`; it keeps no typed answers.
 */
import { h } from '../../kit/dom';
import { createOwnTheme } from '../../kit/figureTheme';
import { loadKatex, whenTexSettled } from '../../kit/katexView';
import type { SceneCard, SceneContext, SceneDefinition } from '../../kit/scene';

export interface Staged {
  /** The scene's host, as the app's `.scene-host`. */
  readonly host: HTMLElement;
  /** What the scene said about its URL (what it ignored). */
  readonly messages: readonly string[];
  destroy(): void;
}

const frame = (): Promise<void> => new Promise((resolve) => requestAnimationFrame(() => resolve()));

/**
 * The scene's formulas are typeset, its canvases have their size and its type is in: two
 * frames after the fonts, twice.
 */
async function settled(): Promise<void> {
  await whenTexSettled();
  for (let i = 0; i < 2; i++) {
    await document.fonts.ready;
    await frame();
    await frame();
  }
}

export async function stageScene(
  scene: SceneDefinition,
  card: SceneCard,
  params: URLSearchParams,
): Promise<Staged> {
  const host = h('div', { class: 'scene-host', 'data-scene': card.id });
  const stage = h(
    'div',
    { class: 'app paper-stage', 'aria-hidden': 'true', inert: true },
    h('main', { class: 'app-main' }, host),
  );
  document.body.append(stage);
  const messages: string[] = [];
  const context: SceneContext = {
    params,
    notify: (m) => messages.push(...m),
    setParams: () => undefined,
    // Paper is light and in the page's type, whatever the screen's scheme or projector setting.
    theme: createOwnTheme({ dark: false, projector: false }),
  };
  // Typeset as it mounts, so that nothing moves after (paper measures its blocks).
  await loadKatex();
  const instance = scene.mount(host, context, card);
  // A scene that fetches part of itself (the lab in 3D) is staged once that part is in.
  await instance.ready;
  await settled();
  return {
    host,
    messages,
    destroy() {
      instance.destroy();
      stage.remove();
    },
  };
}
