/**
 * The app shell: the header with lecture navigation, the scene named by the
 * URL (or the table of contents), polite notices, keyboard shortcuts for the
 * lecture hall, and the URL kept in step with the scene's state.
 */
import { Disposer, h } from './dom';
import { createHelpDialog } from './helpDialog';
import { loadKatexFonts } from './katexFonts';
import { sceneMounted, sceneOpening } from './readiness';
import type { Scene, SceneContext, SceneInstance } from './scene';
import { SCENE_CATALOG, sceneEntry } from './sceneCatalog';
import type { SceneEntry } from './sceneCatalog';
import { createContents } from './contents';
import {
  applyToDocument,
  onSettingsChange,
  setProjector,
  settings,
  settingsProblem,
} from './settings';
import { undoShortcut } from './undoKeys';
import { quote, repeatedKeyMessages } from './urlState';

const URL_THROTTLE_MS = 250;

export interface App {
  /** Opens a scene by id (or the contents with undefined), as a new history entry. */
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
  const chip = (text: string, label: string): HTMLButtonElement =>
    h('button', { type: 'button', class: 'chip export-chip', 'aria-label': label, text });
  const embedButton = chip('Embed', 'Embed this figure in a course page');
  const pngButton = chip('PNG', 'Download the figure as a PNG image');
  const svgButton = chip('SVG', 'Download the figure as an SVG drawing');
  const texButton = chip('TeX', 'Copy the matrices as TeX');
  const header = h(
    'header',
    { class: 'app-header' },
    h('a', { class: 'brand', href: './', text: 'Curves Lab' }),
    h('nav', { class: 'lecture-nav', 'aria-label': 'Lecture' }, prev, sceneSelect, next),
    h(
      'div',
      { class: 'header-actions' },
      embedButton,
      pngButton,
      svgButton,
      texButton,
      projector,
      helpButton,
    ),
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

  function writeUrl(): void {
    urlTimer = 0;
    if (!current?.scene || !pendingParams) return;
    const query = new URLSearchParams({ scene: current.scene.id, ...pendingParams });
    const nextUrl = `${location.pathname}?${query.toString()}${location.hash}`;
    if (nextUrl !== `${location.pathname}${location.search}${location.hash}`) {
      history.replaceState(history.state, '', nextUrl);
    }
  }
  disposer.add(() => window.clearTimeout(urlTimer));

  function open(params: URLSearchParams): void {
    // A write still pending belongs to the scene being left: by now the URL is the new one.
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
    notify(repeatedKeyMessages(params));
    shown = entry;
    const index = entry ? SCENE_CATALOG.indexOf(entry) : -1;
    sceneSelect.value = entry?.id ?? '';
    prev.disabled = index <= 0 && !entry;
    next.disabled = index === SCENE_CATALOG.length - 1;
    document.title = entry
      ? `${entry.title} · Curves Lab`
      : 'Curves Lab — parametric cubic curves, live';
    embedButton.disabled = pngButton.disabled = svgButton.disabled = texButton.disabled = true;
    const context: SceneContext = {
      params,
      notify: (messages) => {
        if (opening === ticket) notify(messages);
      },
      setParams(p) {
        if (opening !== ticket) return;
        pendingParams = { ...p };
        if (!urlTimer) urlTimer = window.setTimeout(writeUrl, URL_THROTTLE_MS);
      },
    };
    const mount = (scene: Scene | undefined): void => {
      // A chunk that arrives after the user moved on must not mount over the newer scene.
      if (opening !== ticket) return;
      host.removeAttribute('aria-busy');
      host.dataset.scene = scene?.id ?? 'contents';
      const instance = scene ? scene.mount(host, context) : createContents(host, go);
      current = { scene, instance };
      embedButton.disabled = !scene;
      pngButton.disabled = svgButton.disabled = !instance.figure;
      texButton.disabled = !host.querySelector('[data-matrix]');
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
      notify([
        `The ${entry.title} scene could not be loaded (is the network down?). Reload the page to try again.`,
      ]);
      sceneMounted(ticket);
    });
  }
  let notifiedSettings = false;

  function go(id: string | undefined): void {
    const url = id ? `${location.pathname}?scene=${encodeURIComponent(id)}` : location.pathname;
    // Settle the scene being left in its own history entry first, then push the new one.
    if (urlTimer) {
      window.clearTimeout(urlTimer);
      writeUrl();
    }
    history.pushState(null, '', url);
    open(new URLSearchParams(id ? { scene: id } : {}));
    window.scrollTo(0, 0);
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
  disposer.listen(embedButton, 'click', () => {
    const s = current?.scene;
    if (!s) return;
    const spec = { scene: s.id, params: currentParams(), title: s.title };
    // The dialog and the exporters are their own chunks: few visits ever use them.
    void import('./exportEmbedDialog').then((m) => m.openEmbedDialog(spec));
  });
  disposer.listen(pngButton, 'click', () => {
    const f = current?.instance.figure;
    const id = current?.scene?.id;
    if (f) void import('./export').then((m) => m.downloadFigurePng(f, id));
  });
  disposer.listen(svgButton, 'click', () => {
    const f = current?.instance.figure;
    const id = current?.scene?.id;
    if (f) void import('./export').then((m) => m.downloadFigureSvg(f, id));
  });
  disposer.listen(texButton, 'click', () => {
    const id = current?.scene?.id;
    void import('./export')
      .then((m) => m.copyMatricesTex(host, id))
      .then((how) =>
        notify([
          how === 'copied'
            ? 'The matrices are on the clipboard as TeX.'
            : 'The matrices were saved as a .tex file.',
        ]),
      );
  });
  disposer.listen(prev, 'click', () => step(-1));
  disposer.listen(next, 'click', () => step(1));
  disposer.listen(sceneSelect, 'change', () => go(sceneSelect.value || undefined));
  disposer.listen(window, 'popstate', () => open(new URLSearchParams(location.search)));
  disposer.listen(document, 'keydown', (e) => {
    const ev = e as KeyboardEvent;
    const undo = undoShortcut(ev);
    if (undo && current?.instance.history) {
      ev.preventDefault();
      current.instance.history[undo]();
      return;
    }
    if (ev.ctrlKey || ev.metaKey || ev.altKey || ev.defaultPrevented) return;
    // Presentation clickers send PageUp/PageDown: honour them everywhere but in text fields.
    const inText =
      ev.target instanceof HTMLElement &&
      ev.target.closest('input[type="text"], textarea, select, dialog');
    if ((ev.key === 'PageDown' || ev.key === 'PageUp') && !inText) {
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
