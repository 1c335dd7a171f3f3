/**
 * The app shell: the header with lecture navigation, the scene named by the
 * URL (or the table of contents), polite notices, keyboard shortcuts for the
 * lecture hall, and the URL kept in step with the scene's state.
 */
import { Disposer, h } from '../kit/dom';
import { createExportMenu } from './exportMenu';
import { createHelpDialog } from './helpDialog';
import { loadKatexFonts } from '../kit/katexFonts';
import { sceneMounted, sceneOpening } from '../kit/readiness';
import type { AnswerMemory, Scene, SceneContext, SceneInstance } from '../kit/scene';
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

export function createApp(root: HTMLElement): App {
  const disposer = new Disposer();
  applyToDocument();

  const prev = h('button', {
    type: 'button',
    class: 'chip nav-prev',
    'aria-label': 'Previous scene',
    text: '←',
  });
  const next = h('button', {
    type: 'button',
    class: 'chip nav-next',
    'aria-label': 'Next scene',
    text: '→',
  });
  const sceneSelect = h(
    'select',
    { class: 'select scene-select', 'aria-label': 'Scene' },
    h('option', { value: '', text: 'Contents' }),
    ...SCENE_CATALOG.map((s, i) => h('option', { value: s.id, text: `${i + 1}. ${s.title}` })),
  );
  const projector = h('button', {
    type: 'button',
    class: 'chip',
    'aria-pressed': 'false',
    text: 'Projector',
  });
  const helpButton = h('button', {
    type: 'button',
    class: 'chip',
    'aria-label': 'Keyboard help',
    text: '?',
  });
  const exportMenu = createExportMenu({
    notify: (messages) => notify(messages),
    onEmbed(target) {
      const spec = { scene: target.id, params: currentParams(), title: target.title };
      // The dialog and the exporters are their own chunks: few visits ever use them.
      void import('./exportEmbedDialog').then((m) => m.openEmbedDialog(spec));
    },
  });
  disposer.add(() => exportMenu.destroy());
  const header = h(
    'header',
    { class: 'app-header' },
    h('a', { class: 'brand', href: './', text: 'Curves Lab' }),
    h('nav', { class: 'lecture-nav', 'aria-label': 'Lecture' }, prev, sceneSelect, next),
    h('div', { class: 'header-actions' }, exportMenu.element, projector, helpButton),
  );
  const notices = h('div', { class: 'notices', role: 'status', 'aria-live': 'polite' });
  const host = h('div', { class: 'scene-host' });
  const main = h('main', { class: 'app-main', id: 'main' }, notices, host);
  const help = createHelpDialog();
  root.replaceChildren(header, main, help.element);

  const syncSettings = (): void => {
    projector.setAttribute('aria-pressed', String(settings().projector));
  };
  syncSettings();
  disposer.add(onSettingsChange(syncSettings));
  disposer.listen(projector, 'click', () => setProjector(!settings().projector));
  disposer.listen(helpButton, 'click', () => help.open());

  function notify(messages: readonly string[]): void {
    for (const text of messages) {
      const close = h('button', {
        type: 'button',
        class: 'notice-close',
        'aria-label': 'Dismiss this message',
        text: '×',
      });
      const item = h('p', { class: 'notice' }, h('span', { text }), close);
      close.addEventListener('click', () => item.remove());
      notices.append(item);
    }
  }

  // The scene the URL names: known at once; `current` only once its code has arrived and mounted.
  let shown: SceneEntry | undefined;
  let current: { scene: Scene | undefined; instance: SceneInstance } | undefined;
  let opening = 0;
  let pendingParams: Record<string, string> | undefined;
  let urlTimer = 0;
  // Each scene's last state in this tab: going back to a scene finds it as it was left.
  const memory = createTabMemory(() => window.sessionStorage);
  const answers: AnswerMemory = {
    recall: (key) => memory.recallAnswer(key),
    remember: (key, text) => memory.rememberAnswer(key, text),
  };

  function writeUrl(): void {
    urlTimer = 0;
    if (!current?.scene || !pendingParams) return;
    memory.rememberScene(current.scene.id, pendingParams);
    const query = new URLSearchParams({ scene: current.scene.id, ...pendingParams });
    const nextUrl = `${location.pathname}?${query.toString()}${location.hash}`;
    if (nextUrl !== `${location.pathname}${location.search}${location.hash}`) {
      history.replaceState(history.state, '', nextUrl);
    }
  }
  disposer.add(() => window.clearTimeout(urlTimer));

  function open(params: URLSearchParams): void {
    // A write still pending belongs to the scene being left: by now the URL is the new one,
    // but the scene's memory still takes it.
    if (urlTimer && current?.scene && pendingParams) {
      memory.rememberScene(current.scene.id, pendingParams);
    }
    window.clearTimeout(urlTimer);
    urlTimer = 0;
    current?.instance.destroy();
    current = undefined;
    host.replaceChildren();
    notices.replaceChildren();
    pendingParams = undefined;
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
    shown = entry;
    const index = entry ? SCENE_CATALOG.indexOf(entry) : -1;
    sceneSelect.value = entry?.id ?? '';
    prev.disabled = index <= 0 && !entry;
    next.disabled = index === SCENE_CATALOG.length - 1;
    document.title = entry
      ? `${entry.title} · Curves Lab`
      : 'Curves Lab — parametric cubic curves, live';
    exportMenu.show('loading');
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
      answers,
    };
    const mount = (scene: Scene | undefined): void => {
      // A chunk that arrives after the user moved on must not mount over the newer scene.
      if (opening !== ticket) return;
      host.removeAttribute('aria-busy');
      host.dataset.scene = scene?.id ?? 'contents';
      const instance = scene ? scene.mount(host, context) : createContents(host, go);
      current = { scene, instance };
      // What the URL shows is the scene's state until it records another; a URL it refused in
      // part is not kept (coming back opens the scene as new rather than repeating the notice).
      if (scene && !pendingParams) {
        const own = new URLSearchParams(params);
        own.delete('scene');
        memory.rememberScene(scene.id, refused ? undefined : Object.fromEntries(own));
      }
      exportMenu.show(
        scene
          ? { id: scene.id, title: scene.title, root: host, url: () => sceneUrl(scene.id) }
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
  let notifiedSettings = false;

  /** `state`: a link's own state (practice's "See it live"), which means what it says. */
  function go(id: string | undefined, state?: URLSearchParams): void {
    // Settle the scene being left in its own history entry first, then push the new one.
    if (urlTimer) {
      window.clearTimeout(urlTimer);
      writeUrl();
    }
    const entry = id === undefined ? undefined : sceneEntry(id);
    const recalled = entry && !state ? memory.recallScene(entry.id, entry.title) : {};
    const params = state ?? new URLSearchParams(id ? { scene: id, ...recalled.params } : {});
    history.pushState(
      null,
      '',
      id ? `${location.pathname}?${params.toString()}` : location.pathname,
    );
    open(params);
    if (recalled.problem) notify([recalled.problem]);
    window.scrollTo(0, 0);
  }

  /**
   * A link to a scene as an app step: a plain `?scene=id` (the summary's, the answers') opens
   * the scene as this tab left it; a link with a state of its own (practice's "See it live" and
   * "Practise this", an author's) opens that state, as a URL opened as such always does.
   */
  function sceneLinkOf(e: MouseEvent): { id: string; state?: URLSearchParams } | undefined {
    if (e.defaultPrevented || e.button !== 0 || e.ctrlKey || e.metaKey || e.shiftKey || e.altKey)
      return undefined;
    const link = e.target instanceof Element ? e.target.closest('a[href]') : null;
    if (!(link instanceof HTMLAnchorElement) || (link.target && link.target !== '_self'))
      return undefined;
    const url = new URL(link.href);
    if (url.origin !== location.origin || url.pathname !== location.pathname) return undefined;
    const id = url.searchParams.get('scene');
    if (id === null || !sceneEntry(id)) return undefined;
    return url.searchParams.size === 1 ? { id } : { id, state: url.searchParams };
  }

  /** Steps through the lecture: contents → scenes in order → lab. */
  function step(delta: 1 | -1): void {
    const id = shown?.id;
    const order = [undefined, ...SCENE_CATALOG.map((s) => s.id)];
    const at = order.indexOf(id);
    const to = at + delta;
    if (to < 0 || to >= order.length) return;
    go(order[to]);
  }

  const currentParams = (): Record<string, string> => ({
    ...Object.fromEntries(new URLSearchParams(location.search)),
    ...pendingParams,
  });
  /** The scene's address with its state now (the URL itself is written a little later). */
  const sceneUrl = (id: string): string => {
    const query = new URLSearchParams({ scene: id });
    for (const [key, value] of Object.entries(currentParams()))
      if (key !== 'scene') query.set(key, value);
    // "," and ";" need no escape in a query: g stays as readable as the app's own URL.
    const q = query.toString().replace(/%2C/gi, ',').replace(/%3B/gi, ';');
    // (Not location.origin: a page opened from a file has none.)
    return `${location.href.replace(/[?#].*$/, '')}?${q}`;
  };
  disposer.listen(prev, 'click', () => step(-1));
  disposer.listen(next, 'click', () => step(1));
  disposer.listen(sceneSelect, 'change', () => go(sceneSelect.value || undefined));
  disposer.listen(window, 'popstate', () => open(new URLSearchParams(location.search)));
  disposer.listen(document, 'click', (e) => {
    const link = sceneLinkOf(e);
    if (link === undefined) return;
    e.preventDefault();
    go(link.id, link.state);
  });
  disposer.listen(document, 'keydown', (e) => {
    const ev = e as KeyboardEvent;
    const undo = undoShortcut(ev);
    if (undo && current?.instance.history) {
      ev.preventDefault();
      current.instance.history[undo]();
      return;
    }
    if (ev.ctrlKey || ev.metaKey || ev.altKey || ev.defaultPrevented) return;
    // Presentation clickers send PageUp/PageDown: honour them but on a control that uses them.
    if ((ev.key === 'PageDown' || ev.key === 'PageUp') && !pageKeysBelongToControl(ev.target)) {
      ev.preventDefault();
      step(ev.key === 'PageDown' ? 1 : -1);
      return;
    }
    if (keyBelongsToControl(ev.target)) return;
    if (ev.key === 'ArrowRight' || ev.key === 'ArrowLeft') {
      ev.preventDefault();
      step(ev.key === 'ArrowRight' ? 1 : -1);
    } else if (ev.key === 'f' || ev.key === 'F') {
      ev.preventDefault();
      toggleFullscreen();
    } else if (ev.key === '?') {
      ev.preventDefault();
      help.open();
    } else if (ev.key === 'p' || ev.key === 'P') {
      setProjector(!settings().projector);
    }
  });

  open(new URLSearchParams(location.search));

  return {
    go,
    destroy() {
      opening = -1;
      current?.instance.destroy();
      disposer.dispose();
    },
  };
}

function toggleFullscreen(): void {
  if (document.fullscreenElement) void document.exitFullscreen().catch(() => undefined);
  else void document.documentElement.requestFullscreen?.().catch(() => undefined);
}
