/**
 * The scene shown in the app's host: opening the one the URL names (or the contents), its
 * code fetched as its own chunk, a chunk that comes too late dropped; the URL the scene
 * records, written a little later (at most one write per URL_THROTTLE_MS, when the page is
 * idle; a handle's drag once, when it is let go); and each scene's last state in this tab, so
 * going back to a scene finds it as it was left.
 */
import { adopting, beginScope, finishAdoption, outsideScope } from '../kit/adoption';
import { APP_THEME } from '../kit/figureTheme';
import { whenIdle } from '../kit/idle';
import { loadKatexFonts } from '../kit/katexFonts';
import { loadKatex } from '../kit/katexView';
import { sceneMounted, sceneOpening, whenSceneReady } from '../kit/readiness';
import type { AnswerMemory, SceneContext, SceneDefinition, SceneInstance } from '../kit/scene';
import { settingsProblem } from '../kit/settings';
import { GESTURE_EVENT } from '../kit/undo';
import type { GestureDetail } from '../kit/undo';
import { quote, repeatedKeyMessages } from '../kit/urlState';
import { SCENE_CATALOG, sceneEntry } from '../scenes/catalog';
import type { SceneEntry } from '../scenes/catalog';
import { createContents } from './contents';
import type { PrerenderedFormulas } from './prerendered';
import { showPrerendered } from './prerendered';
import type { ExportMenu } from './exportMenu';
import { warmNeighbours } from './neighbours';
import { createTabMemory } from './tabMemory';

const URL_THROTTLE_MS = 250;
/**
 * How long a due write may wait for an idle moment. history.replaceState costs a few ms of
 * the main thread (2.6 ms measured in a lab drag): never inside a frame's work.
 */
const URL_IDLE_TIMEOUT_MS = 250;

export interface SwitcherOptions {
  readonly host: HTMLElement;
  /** The header's navigation, set for the scene the URL names. */
  readonly nav: {
    readonly prev: HTMLButtonElement;
    readonly next: HTMLButtonElement;
    readonly sceneSelect: HTMLSelectElement;
  };
  readonly exportMenu: ExportMenu;
  notify(messages: readonly string[]): void;
  /** Opens a scene as a step of the lecture (the contents' links). */
  go(id: string): void;
  /** The first scene's prerendered formulas (ui/shell/prerendered.ts). */
  readonly prerendered?: PrerenderedFormulas;
}

/** One opening of a scene: its ticket, and whether it refused anything in its URL. */
interface Opening {
  readonly ticket: number;
  refused: boolean;
}

export class SceneSwitcher {
  /** Each scene's last state in this tab, and the answers typed into its prompts. */
  readonly memory = createTabMemory(() => window.sessionStorage);
  readonly #options: SwitcherOptions;
  readonly #answers: AnswerMemory = {
    recall: (key) => this.memory.recallAnswer(key),
    remember: (key, text) => this.memory.rememberAnswer(key, text),
  };
  /** The scene the URL names: known at once; `#current` only once its code has arrived. */
  #shown: SceneEntry | undefined;
  #current: { entry: SceneEntry | undefined; instance: SceneInstance } | undefined;
  #opening = 0;
  #pending: Record<string, string> | undefined;
  /** The pending state is not in the URL yet. */
  #unwritten = false;
  /** Cancels the scheduled write of the URL, if one is. */
  #cancelWrite: (() => void) | undefined;
  /** A handle is held: the URL waits for its release (pointerup, or the drag cancelled). */
  #dragging = false;
  readonly #onGesture = (e: Event): void => {
    const { phase } = (e as CustomEvent<GestureDetail>).detail;
    if (phase === 'begin') {
      this.#dragging = true;
      this.#unschedule();
    } else if (phase === 'end') {
      this.#dragging = false;
      if (this.#unwritten) this.#schedule(0);
    }
  };
  #notifiedSettings = false;
  #firstOpening = true;
  /** Stops fetching the shown scene's neighbours (neighbours.ts). */
  #stopWarming: (() => void) | undefined;

  constructor(options: SwitcherOptions) {
    this.#options = options;
    options.host.addEventListener(GESTURE_EVENT, this.#onGesture);
  }

  /** The scene the URL names (known before its code arrives). */
  shown(): SceneEntry | undefined {
    return this.#shown;
  }

  /** What the scene recorded and the URL does not show yet. */
  pendingParams(): Record<string, string> | undefined {
    return this.#pending;
  }

  /** Writes the URL now if a write is pending (before a new history entry). */
  flushUrl(): void {
    if (this.#unwritten) this.#writeUrl();
  }

  /** Undoes or redoes in the scene shown; false when it has nothing to undo. */
  undo(action: 'undo' | 'redo'): boolean {
    const history = this.#current?.instance.history;
    if (!history) return false;
    history[action]();
    return true;
  }

  /** Opens the scene `params` names, or the contents. */
  open(params: URLSearchParams): void {
    // A prerendered page not taken over by now (the first scene failed, or the user moved on
    // before its code came) goes: what the app placed of it stays.
    if (!this.#firstOpening) finishAdoption();
    this.#leave();
    const opening: Opening = { ticket: sceneOpening(), refused: false };
    this.#opening = opening.ticket;
    const requested = params.get('scene');
    const entry = requested === null ? undefined : sceneEntry(requested);
    if (!entry && requested !== null) {
      this.#options.notify([
        `There is no scene ${quote(requested)}; here are the contents instead.`,
      ]);
    }
    const repeated = repeatedKeyMessages(params);
    this.#options.notify(repeated);
    // Whether the scene found anything in its URL to refuse while it mounted.
    opening.refused = repeated.length > 0;
    this.#announce(entry);
    const mount = (definition?: SceneDefinition): void =>
      this.#mount(opening, entry, definition, params);
    const first = this.#firstOpening;
    this.#firstOpening = false;
    if (entry)
      this.#load(entry, opening.ticket, mount, first ? this.#options.prerendered : undefined);
    else mount();
  }

  destroy(): void {
    this.#opening = -1;
    this.#unschedule();
    this.#stopWarming?.();
    this.#options.host.removeEventListener(GESTURE_EVENT, this.#onGesture);
    this.#current?.instance.destroy();
    this.#current = undefined;
  }

  /** The URL written once the page is idle, `delayMs` from now at the earliest. */
  #schedule(delayMs: number): void {
    if (this.#cancelWrite) return;
    let cancelIdle: (() => void) | undefined;
    const timer = window.setTimeout(() => {
      cancelIdle = whenIdle(() => this.#writeUrl(), URL_IDLE_TIMEOUT_MS);
    }, delayMs);
    this.#cancelWrite = () => {
      window.clearTimeout(timer);
      cancelIdle?.();
    };
  }

  #unschedule(): void {
    this.#cancelWrite?.();
    this.#cancelWrite = undefined;
  }

  #writeUrl(): void {
    this.#unschedule();
    this.#unwritten = false;
    const id = this.#current?.entry?.id;
    if (!id || !this.#pending) return;
    this.memory.rememberScene(id, this.#pending);
    const query = this.#stateQuery(id, this.#pending);
    const nextUrl = `${location.pathname}?${query.toString()}${location.hash}`;
    if (nextUrl !== `${location.pathname}${location.search}${location.hash}`) {
      history.replaceState(history.state, '', nextUrl);
    }
  }

  /** The scene being left: a write still pending is its memory's; then it goes. */
  #leave(): void {
    // By now the URL is the new one, but the scene's memory still takes the pending write.
    const id = this.#current?.entry?.id;
    if (this.#unwritten && id && this.#pending) this.memory.rememberScene(id, this.#pending);
    this.#unschedule();
    this.#unwritten = false;
    this.#dragging = false;
    this.#stopWarming?.();
    this.#stopWarming = undefined;
    this.#current?.instance.destroy();
    this.#current = undefined;
    // The prerendered page in the host is the first scene's to adopt.
    if (!adopting()) this.#options.host.replaceChildren();
    this.#pending = undefined;
  }

  /** The header and the title for the scene the URL names, before its code arrives. */
  #announce(entry: SceneEntry | undefined): void {
    const { nav, exportMenu } = this.#options;
    this.#shown = entry;
    const index = entry ? SCENE_CATALOG.indexOf(entry) : -1;
    nav.sceneSelect.value = entry?.id ?? '';
    nav.prev.disabled = index <= 0 && !entry;
    nav.next.disabled = index === SCENE_CATALOG.length - 1;
    document.title = entry
      ? `${entry.title} · Curves Lab`
      : 'Curves Lab — parametric cubic curves, live';
    exportMenu.show('loading');
  }

  /** What the app gives a scene: its URL, the notices, the URL it records, the app's theme. */
  #context(opening: Opening, params: URLSearchParams): SceneContext {
    return {
      params,
      notify: (messages) => {
        if (this.#opening !== opening.ticket) return;
        if (messages.length) opening.refused = true;
        this.#options.notify(messages);
      },
      setParams: (p) => {
        if (this.#opening !== opening.ticket) return;
        this.#pending = { ...p };
        this.#unwritten = true;
        if (!this.#dragging) this.#schedule(URL_THROTTLE_MS);
      },
      theme: APP_THEME,
      answers: this.#answers,
    };
  }

  #mount(
    opening: Opening,
    entry: SceneEntry | undefined,
    definition: SceneDefinition | undefined,
    params: URLSearchParams,
  ): void {
    // A chunk that arrives after the user moved on must not mount over the newer scene.
    if (this.#opening !== opening.ticket) return;
    const { host, exportMenu, notify, go } = this.#options;
    host.removeAttribute('aria-busy');
    host.dataset.scene = entry?.id ?? 'contents';
    // The first scene adopts the prerendered page when it shows one (kit/adoption.ts): what it
    // builds until it is ready (its mount, its first frame) takes the page's elements. (No
    // scope opens otherwise: only the prerender numbers, only the first opening adopts.)
    const scope = beginScope('s');
    const instance =
      entry && definition
        ? definition.mount(host, this.#context(opening, params), entry)
        : createContents(host, go);
    this.#current = { entry, instance };
    if (entry) this.#remember(entry, params, opening.refused);
    if (settingsProblem && !this.#notifiedSettings) {
      this.#notifiedSettings = true;
      notify([settingsProblem]);
    }
    // Mounted once the scene shows all its URL asks for (the lab in 3D fetches its 3D view):
    // then the export menu finds its figures and matrices, and the page is ready.
    const mounted = (): void => {
      if (this.#opening !== opening.ticket) return;
      // The header's elements are not the scene's: they do not count in its numbering, which
      // would then depend on when this runs among the scene's first frame's callbacks.
      outsideScope(() =>
        exportMenu.show(
          entry
            ? { id: entry.id, title: entry.title, root: host, url: () => this.#sceneUrl(entry.id) }
            : 'contents',
        ),
      );
      sceneMounted(opening.ticket);
      if (scope) void whenSceneReady().then(() => finishAdoption(scope));
      if (entry) this.#stopWarming = warmNeighbours(entry);
    };
    if (instance.ready) void instance.ready.then(mounted);
    else mounted();
  }

  /**
   * What the URL shows is the scene's state until it records another; a URL it refused in
   * part is not kept (coming back opens the scene as new rather than repeating the notice).
   */
  #remember(entry: SceneEntry, params: URLSearchParams, refused: boolean): void {
    if (this.#pending) return;
    const own = new URLSearchParams(params);
    own.delete('scene');
    this.memory.rememberScene(entry.id, refused ? undefined : Object.fromEntries(own));
  }

  /** `prerendered`: the first scene's formulas from the build's page, if it has one. */
  #load(
    entry: SceneEntry,
    ticket: number,
    mount: (definition: SceneDefinition) => void,
    prerendered: PrerenderedFormulas | undefined,
  ): void {
    const { host, exportMenu, notify } = this.#options;
    // Every scene typesets with KaTeX: fetch its faces beside the scene's code, not after it.
    void loadKatexFonts();
    // The scene's code is its own chunk; until it arrives the host is empty and busy.
    host.setAttribute('aria-busy', 'true');
    delete host.dataset.scene;
    // A scene mounts with its formulas typeset, not filled in later (its layout, the plane's
    // fit): KaTeX comes with its code, unless the scene's prerendered formulas are all it needs.
    // The prerendered scene is shown meanwhile, when the URL asks for its default state: the
    // scene then adopts it rather than building a copy.
    const code = Promise.all([
      entry.load(),
      prerendered?.cached,
      prerendered?.complete ? undefined : loadKatex().catch(() => undefined),
      prerendered && showPrerendered(host, prerendered, () => this.#opening === ticket),
    ]).then(([definition]) => definition);
    code.then(mount, () => {
      if (this.#opening !== ticket) return;
      finishAdoption();
      host.removeAttribute('aria-busy');
      host.dataset.scene = entry.id;
      exportMenu.show('failed');
      notify([
        `The ${entry.title} scene could not be loaded (is the network down?). Reload the page to try again.`,
      ]);
      sceneMounted(ticket);
    });
  }

  /** The query the URL holds for scene `id` in `state`: the scene first, then its state. */
  #stateQuery(id: string, state: Record<string, string>): URLSearchParams {
    return new URLSearchParams({ scene: id, ...state });
  }

  /** The scene's address with its state now (the URL itself is written a little later). */
  #sceneUrl(id: string): string {
    // The state the URL holds or is about to hold (a write may wait for an idle moment), in
    // the order it is written.
    const opened = new URLSearchParams(location.search);
    opened.delete('scene');
    const query = this.#stateQuery(id, this.#pending ?? Object.fromEntries(opened));
    // "," and ";" need no escape in a query: g stays as readable as the app's own URL.
    const q = query.toString().replace(/%2C/gi, ',').replace(/%3B/gi, ';');
    // (Not location.origin: a page opened from a file has none.)
    return `${location.href.replace(/[?#].*$/, '')}?${q}`;
  }
}
