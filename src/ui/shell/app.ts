/**
 * The app shell: the header with lecture navigation, the scene named by the
 * URL (or the table of contents), polite notices, keyboard shortcuts for the
 * lecture hall, and the URL kept in step with the scene's state.
 */
import { Disposer, h } from '../kit/dom';
import type { ExportMenu } from './exportMenu';
import { createExportMenu } from './exportMenu';
import { createHelpDialog } from './helpDialog';
import type { Notices } from '../kit/notices';
import { createNotices } from '../kit/notices';
import { SCENE_CATALOG, sceneEntry } from '../scenes/catalog';
import { applyToDocument, onSettingsChange, setProjector, settings } from '../kit/settings';
import type { PrerenderedFormulas } from './prerendered';
import { SceneSwitcher } from './sceneSwitcher';
import { undoShortcut } from '../kit/undoKeys';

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

/** What the page's navigation does: the header's buttons, the browser's history, links, keys. */
function listenToTheHall(
  disposer: Disposer,
  header: Header,
  app: HallKeys & {
    go(id: string | undefined, state?: URLSearchParams): void;
    open(params: URLSearchParams): void;
  },
): void {
  disposer.listen(header.prev, 'click', () => app.step(-1));
  disposer.listen(header.next, 'click', () => app.step(1));
  disposer.listen(header.sceneSelect, 'change', () =>
    app.go(header.sceneSelect.value || undefined),
  );
  disposer.listen(header.projector, 'click', () => setProjector(!settings().projector));
  disposer.listen(header.helpButton, 'click', () => app.help());
  disposer.listen(window, 'popstate', () => app.open(new URLSearchParams(location.search)));
  disposer.listen(document, 'click', (e) => {
    const link = sceneLinkOf(e);
    if (link === undefined) return;
    e.preventDefault();
    app.go(link.id, link.state);
  });
  disposer.listen(document, 'keydown', (e) => onHallKey(e as KeyboardEvent, app));
}

interface AppPage {
  readonly notices: Notices;
  readonly exportMenu: ExportMenu;
  readonly header: Header;
  /** Where the scene (or the contents) goes. */
  readonly host: HTMLElement;
  readonly help: ReturnType<typeof createHelpDialog>;
}

/** The page: the header, the notices and the host of the scene, the help dialog. */
function createPage(
  root: HTMLElement,
  disposer: Disposer,
  params: () => Record<string, string>,
): AppPage {
  const notices = createNotices();
  const exportMenu = createExportMenu({
    notify: (messages) => notices.notify(messages),
    onEmbed(target) {
      const spec = { scene: target.id, params: params(), title: target.title };
      // The dialog and the exporters are their own chunks: few visits ever use them.
      void import('./exportEmbedDialog').then((m) => m.openEmbedDialog(spec));
    },
  });
  disposer.add(() => exportMenu.destroy());
  const header = createHeader(exportMenu);
  const host = h('div', { class: 'scene-host' });
  const main = h('main', { class: 'app-main', id: 'main' }, notices.element, host);
  const help = createHelpDialog();
  root.replaceChildren(header.element, main, help.element);
  const syncSettings = (): void => {
    header.projector.setAttribute('aria-pressed', String(settings().projector));
  };
  syncSettings();
  disposer.add(onSettingsChange(syncSettings));
  return { notices, exportMenu, header, host, help };
}

export interface AppOptions {
  /** The first scene's prerendered formulas (ui/shell/prerendered.ts). */
  readonly prerendered?: PrerenderedFormulas;
}

export function createApp(root: HTMLElement, options: AppOptions = {}): App {
  const disposer = new Disposer();
  applyToDocument();
  const { notices, exportMenu, header, host, help } = createPage(root, disposer, () =>
    currentParams(),
  );

  const scenes = new SceneSwitcher({
    host,
    nav: header,
    exportMenu,
    notify: notices.notify,
    go: (id) => go(id),
    prerendered: options.prerendered,
  });

  function open(params: URLSearchParams): void {
    notices.clear();
    scenes.open(params);
  }

  /** `state`: a link's own state (practice's "See it live"), which means what it says. */
  function go(id: string | undefined, state?: URLSearchParams): void {
    // Settle the scene being left in its own history entry first, then push the new one.
    scenes.flushUrl();
    const entry = id === undefined ? undefined : sceneEntry(id);
    const recalled = entry && !state ? scenes.memory.recallScene(entry.id, entry.title) : {};
    const params = state ?? new URLSearchParams(id ? { scene: id, ...recalled.params } : {});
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
  listenToTheHall(disposer, header, {
    go,
    step,
    open,
    undo: (action) => scenes.undo(action),
    help: () => help.open(),
  });

  open(new URLSearchParams(location.search));

  return {
    go,
    destroy() {
      scenes.destroy();
      disposer.dispose();
    },
  };
}

function toggleFullscreen(): void {
  if (document.fullscreenElement) void document.exitFullscreen().catch(() => undefined);
  else void document.documentElement.requestFullscreen?.().catch(() => undefined);
}
