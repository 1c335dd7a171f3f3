/** What a scene is to the app: an id for the URL, a title, and a mount function. */
import type { ExportableFigure } from './export';
import type { UndoHistory } from './undoHistory';

export interface SceneContext {
  /** The URL's parameters when the scene opened. */
  readonly params: URLSearchParams;
  /** Shows polite messages (about ignored input) above the scene. */
  notify(messages: readonly string[]): void;
  /** Records the scene's state in the URL (throttled by the app). */
  setParams(params: Readonly<Record<string, string>>): void;
}

export interface SceneInstance {
  /** The scene's main picture, for PNG and SVG export (absent where there is none). */
  readonly figure?: ExportableFigure;
  /** The scene's undo history, for Ctrl+Z (absent where there is nothing to undo). */
  readonly history?: UndoHistory;
  destroy(): void;
}

export interface Scene {
  readonly id: string;
  readonly title: string;
  /** One line for the table of contents. */
  readonly summary: string;
  mount(host: HTMLElement, context: SceneContext): SceneInstance;
}
