/**
 * The scene kit: one way to define a scene. A scene file says only what is its own — how
 * its URL reads (`parse`), what Reset puts back (`defaults`), what the URL records
 * (`params`), what undo tracks (`history`), its words (`intro`, `notes`) and `build`, which
 * mounts its DOM and parts. The kit does what every scene does: it reads the URL and shows
 * the polite messages, makes the store and its history, frames the scene (title, intro,
 * toolbar with Undo, Redo and Reset), records the state in the URL after every change,
 * and releases it all when the scene goes.
 *
 * A scene's id, title and summary are the catalogue's (scenes/catalog.ts), not the scene
 * file's: the app and the embed hand them to `mount` as its card.
 */
import { appendChildren, Disposer } from './dom';
import type { FigureTheme } from './figureTheme';
import type { PracticeLink, SceneFrame, SlideNote } from './sceneFrame';
import { addControl, createSceneFrame } from './sceneFrame';
import type { Store } from './store';
import { createStore } from './store';
import type { StoreHistoryOptions } from './undo';
import { storeHistory } from './undo';
import type { UndoHistory } from './undoHistory';
import type { Prose } from './texText';
import type { Parsed } from './urlState';

/** What the page that shows a scene (the app, an embedded figure) gives it. */
export interface SceneContext {
  /** The URL's parameters when the scene opened. */
  readonly params: URLSearchParams;
  /** Shows polite messages (about ignored input) above the scene. */
  notify(messages: readonly string[]): void;
  /** Records the scene's state in the URL (throttled by the app). */
  setParams(params: Readonly<Record<string, string>>): void;
  /** The scheme and projector setting the scene draws in: the app's, or an embedded figure's own. */
  readonly theme: FigureTheme;
  /** Keeps what a student types into a check-yourself prompt (the app: per tab); absent in the embed. */
  readonly answers?: AnswerMemory;
}

export interface AnswerMemory {
  /** The answer typed under `key`, or ''. */
  recall(key: string): string;
  remember(key: string, text: string): void;
}

/** A scene as the catalogue lists it. */
export interface SceneCard {
  /** The URL's `scene=`. */
  readonly id: string;
  readonly title: string;
  /** One line for the table of contents. */
  readonly summary: string;
}

export interface SceneInstance {
  /** The scene's undo history, for Ctrl+Z (absent where there is nothing to undo). */
  readonly history?: UndoHistory;
  /**
   * Resolves once the scene shows all it was opened with (`SceneBuilt.ready`); at once for most.
   * Never rejects. Whoever counts a scene as mounted (the app's readiness, the embed's `ready`,
   * the print stage) waits for it; absent, the scene is complete once mounted (the contents).
   */
  readonly ready?: Promise<void>;
  destroy(): void;
}

/** A scene's code, as `defineScene` makes it: mounted into a host under its card. */
export interface SceneDefinition {
  mount(host: HTMLElement, context: SceneContext, card: SceneCard): SceneInstance;
}

/** What a scene file says about itself. `S` is its state; `T` the slice undo tracks. */
export interface SceneSpec<S, T = unknown> {
  /**
   * Sentences (with `$…$` math) saying what to notice; how to drag or click, for the screen alone
   * (kit/texText.ts onScreen). Without them the scene has no head (the lab).
   */
  readonly intro?: readonly Prose[];
  /** The slide's slips, corrected (ERRATA.md). */
  readonly notes?: readonly SlideNote[];
  /** "Practise this": the practice scene's exercises on this scene's idea, beside the title. */
  readonly practice?: readonly PracticeLink[];
  /** Reads the URL: the state it asks for, and polite messages about what was ignored. */
  parse(params: URLSearchParams): Parsed<S>;
  /** What Reset puts back, from the state it is pressed in (the lab keeps its basis); none, no Reset. */
  defaults?(current: S): S;
  /** The URL form of a state, recorded when the scene opens and after every change. */
  params?(state: S): Readonly<Record<string, string>>;
  /** Records the URL this long after a change rather than every frame (a long chain's drag). */
  readonly paramsDelayMs?: number;
  /**
   * false: the URL the scene opened with stays as given until the state changes (the tab's
   * memory keeps that URL, not the state it reads as). Default true: recorded at once.
   */
  readonly paramsOnOpen?: boolean;
  /** What undo tracks; none, nothing to undo. */
  readonly history?: StoreHistoryOptions<S, T>;
  /** Mounts the scene's DOM and parts (into `kit.frame.body` and the toolbar). */
  build(kit: SceneKit<S>): SceneBuilt | void;
}

/** What `build` gets. */
export interface SceneKit<S> {
  readonly store: Store<S>;
  /** The head, the toolbar and the body the scene fills. */
  readonly frame: SceneFrame;
  readonly context: SceneContext;
  /** The figure's theme (context.theme), for every part that draws. */
  readonly theme: FigureTheme;
  readonly history: UndoHistory | undefined;
  /** Released when the scene goes: listeners (`disposer.listen`), subscriptions, timers. */
  readonly disposer: Disposer;
  /** Adds controls to the toolbar, before Undo, Redo and Reset. */
  controls(...elements: HTMLElement[]): void;
  /** Keeps a part until the scene goes, then destroys it; returns the part. */
  own<P extends { destroy(): void }>(part: P): P;
}

/** What `build` may hand back to the kit. */
export interface SceneBuilt {
  /** Frames the scene's figures again; Reset calls it a frame after the defaults are drawn. */
  fit?(): void;
  /** Whatever else Reset puts back, outside the store (a message, say). */
  onReset?(): void;
  /**
   * The undo history of a part the scene builds and replaces itself, read at each Ctrl+Z (the
   * practice scene's matching drags); only for a scene without a `history` of its store.
   */
  history?(): UndoHistory | undefined;
  /**
   * Resolves when the first view is complete, for a scene that fetches part of itself on
   * opening (the lab in 3D, its 3D view a chunk of its own). Should not reject; if it does, the
   * kit counts the scene as mounted anyway (the scene says what went wrong itself).
   */
  readonly ready?: Promise<void>;
}

export function defineScene<S, T = unknown>(spec: SceneSpec<S, T>): SceneDefinition {
  return { mount: (host, context, card) => mountScene(spec, host, context, card) };
}

function mountScene<S, T>(
  spec: SceneSpec<S, T>,
  host: HTMLElement,
  context: SceneContext,
  card: SceneCard,
): SceneInstance {
  const disposer = new Disposer();
  const parsed = spec.parse(context.params);
  context.notify(parsed.messages);
  const store = createStore(parsed.value);
  disposer.add(() => store.destroy());
  const history = spec.history && storeHistory(store, spec.history);
  if (history) disposer.add(() => history.destroy());

  const { defaults } = spec;
  const onReset = defaults
    ? (): void => {
        store.set((s) => defaults(s));
        built?.onReset?.();
        const fit = built?.fit;
        if (fit) requestAnimationFrame(() => fit());
      }
    : undefined;
  const frame = createSceneFrame({
    title: card.title,
    intro: spec.intro ?? [],
    notes: spec.notes,
    practice: spec.practice,
    history,
    onReset,
  });
  const built = spec.build({
    store,
    frame,
    context,
    theme: context.theme,
    history,
    disposer,
    controls: (...elements) => addControl(frame, ...elements),
    own(part) {
      disposer.add(() => part.destroy());
      return part;
    },
  });
  // A scene with nothing to set (the summary) shows no empty toolbar.
  if (frame.toolbar.childElementCount === 0) frame.toolbar.remove();
  if (frame.element.parentNode !== host) appendChildren(host, frame.element);
  if (spec.params) recordParams(store, spec, context, disposer);
  const ready = built?.ready ? built.ready.catch(() => undefined) : Promise.resolve();
  return {
    ready,
    get history() {
      return history ?? built?.history?.();
    },
    destroy() {
      disposer.dispose();
      host.replaceChildren();
    },
  };
}

/** Records the state in the URL on opening and after every change (or once a change is `delayMs` old). */
function recordParams<S, T>(
  store: Store<S>,
  spec: SceneSpec<S, T>,
  context: SceneContext,
  disposer: Disposer,
): void {
  const { params, paramsDelayMs: delayMs } = spec;
  if (!params) return;
  const record = (): void => context.setParams(params(store.get()));
  let timer = 0;
  const schedule =
    delayMs === undefined
      ? record
      : (): void => {
          if (timer) return;
          timer = window.setTimeout(() => {
            timer = 0;
            record();
          }, delayMs);
        };
  disposer.add(() => window.clearTimeout(timer));
  if (spec.paramsOnOpen !== false) schedule();
  disposer.add(store.subscribe(schedule));
}
