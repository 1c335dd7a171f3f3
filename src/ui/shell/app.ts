/**
 * The app shell: the header with lecture navigation, the scene named by the
 * URL (or the table of contents), polite notices, keyboard shortcuts for the
 * lecture hall, and the URL kept in step with the scene's state.
 */
import { Disposer, h } from '../kit/dom';
import { APP_THEME } from '../kit/figureTheme';
import type { ExportMenu } from './exportMenu';
import { createExportMenu } from './exportMenu';
import { createHelpDialog } from './helpDialog';
import { loadKatexFonts } from '../kit/katexFonts';
import { createNotices } from '../kit/notices';
import { sceneMounted, sceneOpening } from '../kit/readiness';
import type { AnswerMemory, SceneContext, SceneDefinition, SceneInstance } from '../kit/scene';
import { SCENE_CATALOG, sceneEntry } from '../scenes/catalog';
import type { SceneEntry } from '../scenes/catalog';
import { createContents } from './contents';
import {
  applyToDocument,
  onSettingsChange,
  setProjector,
  settings,
  settingsProblem,
} from '../kit/settings';
import { createTabMemory } from './tabMemory';
import { undoShortcut } from '../kit/undoKeys';
import { quote, repeatedKeyMessages } from '../kit/urlState';

const URL_THROTTLE_MS = 250;

export interface App {
  /**
   * Opens a scene by id (or the contents with undefined), as a new history entry, in the
   * state this tab last left it in.
   */
  go(id: string | undefined): void;
  destroy(): void;
}

/** True when a key press belongs to the focused control (typing, sliders, handles). */
function keyBelongsToControl(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable) return true;
  if (target.closest('input, select, textarea, [role="slider"], .handle, dialog')) return true;
  return false;
}

/**
 * Controls that use Page Up / Page Down themselves: text and number fields, menus, and the
 * sliders (their large step). Anywhere else — the page, a button, a check box, a control
 * point — they are a presentation clicker's, and step through the lecture.
 */
const PAGE_KEY_CONTROLS =
  'input:not([type="checkbox"], [type="radio"], [type="button"], [type="submit"], [type="reset"]), textarea, select, [role="slider"], dialog';

function pageKeysBelongToControl(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  return target.isContentEditable || target.closest(PAGE_KEY_CONTROLS) !== null;
}

/** The header's controls. */
interface Header {
  readonly element: HTMLElement;
  readonly prev: HTMLButtonElement;
  readonly next: HTMLButtonElement;
  readonly sceneSelect: HTMLSelectElement;
  readonly projector: HTMLButtonElement;
  readonly helpButton: HTMLButtonElement;
}

function createHeader(exportMenu: ExportMenu): Header {
  const chip = (text: string, attrs: Record<string, string> = {}): HTMLButtonElement =>
    h('button', { type: 'button', class: 'chip', ...attrs, text });
  const prev = chip('←', { class: 'chip nav-prev', 'aria-label': 'Previous scene' });
  const next = chip('→', { class: 'chip nav-next', 'aria-label': 'Next scene' });
  const sceneSelect = h(
    'select',
    { class: 'select scene-select', 'aria-label': 'Scene' },
    h('option', { value: '', text: 'Contents' }),
    ...SCENE_CATALOG.map((s, i) => h('option', { value: s.id, text: `${i + 1}. ${s.title}` })),
  );
  const projector = chip('Projector', { 'aria-pressed': 'false' });
  const helpButton = chip('?', { 'aria-label': 'Keyboard help' });
  const element = h(
    'header',
    { class: 'app-header' },
    h('a', { class: 'brand', href: './', text: 'Curves Lab' }),
    h('nav', { class: 'lecture-nav', 'aria-label': 'Lecture' }, prev, sceneSelect, next),
    h('div', { class: 'header-actions' }, exportMenu.element, projector, helpButton),
  );
  return { element, prev, next, sceneSelect, projector, helpButton };
}

/** A plain link to a scene (`?scene=id`, the summary's and the answers'), as an app step. */
function sceneLinkOf(e: MouseEvent): string | undefined {
  if (e.defaultPrevented || e.button !== 0 || e.ctrlKey || e.metaKey || e.shiftKey || e.altKey)
    return undefined;
  const link = e.target instanceof Element ? e.target.closest('a[href]') : null;
  if (!(link instanceof HTMLAnchorElement) || (link.target && link.target !== '_self'))
    return undefined;
  const url = new URL(link.href);
  if (url.origin !== location.origin || url.pathname !== location.pathname) return undefined;
  const keys = [...url.searchParams.keys()];
  const id = url.searchParams.get('scene');
  // A link with a state of its own (practice's, an author's) opens as it says.
  return keys.length === 1 && id !== null && sceneEntry(id) ? id : undefined;
}

/** The keys of the lecture hall, on the page: what each does to the app. */
interface HallKeys {
  undo(action: 'undo' | 'redo'): boolean;
  step(delta: 1 | -1): void;
  help(): void;
}

function onHallKey(ev: KeyboardEvent, keys: HallKeys): void {
  const undo = undoShortcut(ev);
  if (undo && keys.undo(undo)) {
    ev.preventDefault();
    return;
  }
  if (ev.ctrlKey || ev.metaKey || ev.altKey || ev.defaultPrevented) return;
  // Presentation clickers send PageUp/PageDown: honour them but on a control that uses them.
  if ((ev.key === 'PageDown' || ev.key === 'PageUp') && !pageKeysBelongToControl(ev.target)) {
    ev.preventDefault();
    keys.step(ev.key === 'PageDown' ? 1 : -1);
    return;
  }
  if (keyBelongsToControl(ev.target)) return;
  if (ev.key === 'ArrowRight' || ev.key === 'ArrowLeft') {
    ev.preventDefault();
    keys.step(ev.key === 'ArrowRight' ? 1 : -1);
  } else if (ev.key === 'f' || ev.key === 'F') {
    ev.preventDefault();
    toggleFullscreen();
  } else if (ev.key === '?') {
    ev.preventDefault();
    keys.help();
  } else if (ev.key === 'p' || ev.key === 'P') {
    setProjector(!settings().projector);
  }
}

export function createApp(root: HTMLElement): App {
  const disposer = new Disposer();
  applyToDocument();

  const exportMenu = createExportMenu({
    notify: (messages) => notices.notify(messages),
    onEmbed(target) {
      const spec = { scene: target.id, params: currentParams(), title: target.title };
      // The dialog and the exporters are their own chunks: few visits ever use them.
      void import('./exportEmbedDialog').then((m) => m.openEmbedDialog(spec));
    },
  });
  disposer.add(() => exportMenu.destroy());
  const header = createHeader(exportMenu);
  const notices = createNotices();
  const host = h('div', { class: 'scene-host' });
  const main = h('main', { class: 'app-main', id: 'main' }, notices.element, host);
  const help = createHelpDialog();
  root.replaceChildren(header.element, main, help.element);

  const syncSettings = (): void => {
    header.projector.setAttribute('aria-pressed', String(settings().projector));
  };
  syncSettings();
  disposer.add(onSettingsChange(syncSettings));
  disposer.listen(header.projector, 'click', () => setProjector(!settings().projector));
  disposer.listen(header.helpButton, 'click', () => help.open());

  const scenes = createSceneSwitcher({
    host,
    header,
    exportMenu,
    notify: notices.notify,
    go: (id) => go(id),
  });

  function open(params: URLSearchParams): void {
    notices.clear();
    scenes.open(params);
  }

  function go(id: string | undefined): void {
    // Settle the scene being left in its own history entry first, then push the new one.
    scenes.flushUrl();
    const entry = id === undefined ? undefined : sceneEntry(id);
    const recalled = entry ? scenes.memory.recallScene(entry.id, entry.title) : {};
    const params = new URLSearchParams(id ? { scene: id, ...recalled.params } : {});
    history.pushState(
      null,
      '',
      id ? `${location.pathname}?${params.toString()}` : location.pathname,
    );
    open(params);
    if (recalled.problem) notices.notify([recalled.problem]);
    window.scrollTo(0, 0);
  }

  /** Steps through the lecture: contents → scenes in order → lab. */
  function step(delta: 1 | -1): void {
    const order = [undefined, ...SCENE_CATALOG.map((s) => s.id)];
    const to = order.indexOf(scenes.shown()?.id) + delta;
    if (to < 0 || to >= order.length) return;
    go(order[to]);
  }

  const currentParams = (): Record<string, string> => ({
    ...Object.fromEntries(new URLSearchParams(location.search)),
    ...scenes.pendingParams(),
  });
  disposer.listen(header.prev, 'click', () => step(-1));
  disposer.listen(header.next, 'click', () => step(1));
  disposer.listen(header.sceneSelect, 'change', () => go(header.sceneSelect.value || undefined));
  disposer.listen(window, 'popstate', () => open(new URLSearchParams(location.search)));
  disposer.listen(document, 'click', (e) => {
    const id = sceneLinkOf(e);
    if (id === undefined) return;
    e.preventDefault();
    go(id);
  });
  disposer.listen(document, 'keydown', (e) =>
    onHallKey(e as KeyboardEvent, {
      undo: (action) => scenes.undo(action),
      step,
      help: () => help.open(),
    }),
  );

  open(new URLSearchParams(location.search));

  return {
    go,
    destroy() {
      scenes.destroy();
      disposer.dispose();
    },
  };
}

interface SwitcherOptions {
  readonly host: HTMLElement;
  readonly header: Header;
  readonly exportMenu: ExportMenu;
  notify(messages: readonly string[]): void;
  /** Opens a scene as a step of the lecture (the contents' links). */
  go(id: string): void;
}

/** The scene shown in the host: opening one, the URL it records, and its memory in this tab. */
interface SceneSwitcher {
  /** Opens the scene `params` name (or the contents), dropping a chunk that comes too late. */
  open(params: URLSearchParams): void;
  /** Writes the URL now if a write is pending (before a new history entry). */
  flushUrl(): void;
  /** What the scene recorded and the URL does not show yet. */
  pendingParams(): Record<string, string> | undefined;
  /** The scene the URL names (known before its code arrives). */
  shown(): SceneEntry | undefined;
  /** Undoes or redoes in the scene shown; false when it has nothing to undo. */
  undo(action: 'undo' | 'redo'): boolean;
  readonly memory: ReturnType<typeof createTabMemory>;
  destroy(): void;
}

function createSceneSwitcher(options: SwitcherOptions): SceneSwitcher {
  const { host, header, exportMenu, notify, go } = options;
  // The scene the URL names: known at once; `current` only once its code has arrived and mounted.
  let shown: SceneEntry | undefined;
  let current: { entry: SceneEntry | undefined; instance: SceneInstance } | undefined;
  let opening = 0;
  let pendingParams: Record<string, string> | undefined;
  let urlTimer = 0;
  let notifiedSettings = false;
  // Each scene's last state in this tab: going back to a scene finds it as it was left.
  const memory = createTabMemory(() => window.sessionStorage);
  const answers: AnswerMemory = {
    recall: (key) => memory.recallAnswer(key),
    remember: (key, text) => memory.rememberAnswer(key, text),
  };

  function writeUrl(): void {
    urlTimer = 0;
    if (!current?.entry || !pendingParams) return;
    memory.rememberScene(current.entry.id, pendingParams);
    const query = new URLSearchParams({ scene: current.entry.id, ...pendingParams });
    const nextUrl = `${location.pathname}?${query.toString()}${location.hash}`;
    if (nextUrl !== `${location.pathname}${location.search}${location.hash}`) {
      history.replaceState(history.state, '', nextUrl);
    }
  }

  /** The scene being left: a write still pending is its memory's; then it goes. */
  function leave(): void {
    // By now the URL is the new one, but the scene's memory still takes the pending write.
    if (urlTimer && current?.entry && pendingParams) {
      memory.rememberScene(current.entry.id, pendingParams);
    }
    window.clearTimeout(urlTimer);
    urlTimer = 0;
    current?.instance.destroy();
    current = undefined;
    host.replaceChildren();
    pendingParams = undefined;
  }

  /** The header and the title for the scene the URL names, before its code arrives. */
  function announce(entry: SceneEntry | undefined): void {
    shown = entry;
    const index = entry ? SCENE_CATALOG.indexOf(entry) : -1;
    header.sceneSelect.value = entry?.id ?? '';
    header.prev.disabled = index <= 0 && !entry;
    header.next.disabled = index === SCENE_CATALOG.length - 1;
    document.title = entry
      ? `${entry.title} · Curves Lab`
      : 'Curves Lab — parametric cubic curves, live';
    exportMenu.show('loading');
  }

  /** The URL as the scene names it, with its state now (the URL itself is written a little later). */
  const sceneUrl = (id: string): string => {
    const query = new URLSearchParams({ scene: id });
    const params = {
      ...Object.fromEntries(new URLSearchParams(location.search)),
      ...pendingParams,
    };
    for (const [key, value] of Object.entries(params)) if (key !== 'scene') query.set(key, value);
    // "," and ";" need no escape in a query: g stays as readable as the app's own URL.
    const q = query.toString().replace(/%2C/gi, ',').replace(/%3B/gi, ';');
    // (Not location.origin: a page opened from a file has none.)
    return `${location.href.replace(/[?#].*$/, '')}?${q}`;
  };

  function open(params: URLSearchParams): void {
    leave();
    const ticket = sceneOpening();
    opening = ticket;
    const requested = params.get('scene');
    const entry = requested === null ? undefined : sceneEntry(requested);
    if (!entry && requested !== null) {
      notify([`There is no scene ${quote(requested)}; here are the contents instead.`]);
    }
    const repeated = repeatedKeyMessages(params);
    notify(repeated);
    // Whether the scene found anything in its URL to refuse while it mounted.
    let refused = repeated.length > 0;
    announce(entry);
    const context: SceneContext = {
      params,
      notify: (messages) => {
        if (opening !== ticket) return;
        if (messages.length) refused = true;
        notify(messages);
      },
      setParams(p) {
        if (opening !== ticket) return;
        pendingParams = { ...p };
        if (!urlTimer) urlTimer = window.setTimeout(writeUrl, URL_THROTTLE_MS);
      },
      theme: APP_THEME,
      answers,
    };
    const mount = (definition: SceneDefinition | undefined): void => {
      // A chunk that arrives after the user moved on must not mount over the newer scene.
      if (opening !== ticket) return;
      host.removeAttribute('aria-busy');
      host.dataset.scene = entry?.id ?? 'contents';
      const instance =
        entry && definition ? definition.mount(host, context, entry) : createContents(host, go);
      current = { entry, instance };
      if (entry) remember(entry, params, refused);
      exportMenu.show(
        entry
          ? { id: entry.id, title: entry.title, root: host, url: () => sceneUrl(entry.id) }
          : 'contents',
      );
      if (settingsProblem && !notifiedSettings) {
        notifiedSettings = true;
        notify([settingsProblem]);
      }
      sceneMounted(ticket);
    };
    if (!entry) {
      mount(undefined);
      return;
    }
    load(entry, ticket, mount);
  }

  /**
   * What the URL shows is the scene's state until it records another; a URL it refused in
   * part is not kept (coming back opens the scene as new rather than repeating the notice).
   */
  function remember(entry: SceneEntry, params: URLSearchParams, refused: boolean): void {
    if (pendingParams) return;
    const own = new URLSearchParams(params);
    own.delete('scene');
    memory.rememberScene(entry.id, refused ? undefined : Object.fromEntries(own));
  }

  function load(
    entry: SceneEntry,
    ticket: number,
    mount: (definition: SceneDefinition) => void,
  ): void {
    // Every scene typesets with KaTeX: fetch its faces beside the scene's code, not after it.
    loadKatexFonts();
    // The scene's code is its own chunk; until it arrives the host is empty and busy.
    host.setAttribute('aria-busy', 'true');
    delete host.dataset.scene;
    entry.load().then(mount, () => {
      if (opening !== ticket) return;
      host.removeAttribute('aria-busy');
      host.dataset.scene = entry.id;
      exportMenu.show('failed');
      notify([
        `The ${entry.title} scene could not be loaded (is the network down?). Reload the page to try again.`,
      ]);
      sceneMounted(ticket);
    });
  }

  return {
    open,
    flushUrl() {
      if (!urlTimer) return;
      window.clearTimeout(urlTimer);
      writeUrl();
    },
    pendingParams: () => pendingParams,
    shown: () => shown,
    undo(action) {
      const history = current?.instance.history;
      if (!history) return false;
      history[action]();
      return true;
    },
    memory,
    destroy() {
      opening = -1;
      window.clearTimeout(urlTimer);
      current?.instance.destroy();
      current = undefined;
    },
  };
}

function toggleFullscreen(): void {
  if (document.fullscreenElement) void document.exitFullscreen().catch(() => undefined);
  else void document.documentElement.requestFullscreen?.().catch(() => undefined);
}
