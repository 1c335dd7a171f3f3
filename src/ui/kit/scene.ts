/**
 * What a scene is to the app: an id for the URL, a title, and a mount function. What it
 * exports (its canvases, its matrices) its parts register themselves (exportSources.ts).
 */
import type { UndoHistory } from './undoHistory';

export interface SceneContext {
  /** The URL's parameters when the scene opened. */
  readonly params: URLSearchParams;
  /** Shows polite messages (about ignored input) above the scene. */
  notify(messages: readonly string[]): void;
  /** Records the scene's state in the URL (throttled by the app). */
  setParams(params: Readonly<Record<string, string>>): void;
  /** Keeps what a student types into a check-yourself prompt (the app: per tab); absent in the embed. */
  readonly answers?: AnswerMemory;
}

export interface AnswerMemory {
  /** The answer typed under `key`, or ''. */
  recall(key: string): string;
  remember(key: string, text: string): void;
}

export interface SceneInstance {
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
