/**
 * The header's export actions: Embed, PNG, SVG, TeX (in colour or plain) and Print (the paper
 * layout, print/livePrint.ts). On a wide screen they are chips, TeX opening a small choice; on
 * a phone (≤ 900 px) they sit in one "Export" menu. Both are disclosures (a button with aria-expanded and the group it shows),
 * so they work by touch, by mouse and from the keyboard: Enter or Space opens, the arrow
 * keys move between the actions, Escape closes and returns to the button. An action that
 * cannot act says why: in its tooltip, in its accessible description, and in a notice
 * when it is pressed anyway (a touch screen shows no tooltips). The exporters themselves
 * load on first use.
 */
import { appendChildren, clearChildren, Disposer, h } from '../kit/dom';
import { hasFigureParts, hasTexSources } from '../kit/exportSources';

/** The scene the actions act on, as the app knows it. */
export interface ExportTarget {
  readonly id: string;
  readonly title: string;
  /** The scene's root on the page. */
  readonly root: HTMLElement;
  /** The address of the scene's state now, for the TeX's comment. */
  url(): string;
}

export interface ExportMenuOptions {
  onEmbed(target: ExportTarget): void;
  notify(messages: readonly string[]): void;
}

export interface ExportMenu {
  readonly element: HTMLElement;
  /** A scene mounted (`target`), the contents (`'contents'`), or one on its way (`'loading'`). */
  show(state: ExportTarget | 'contents' | 'loading' | 'failed'): void;
  destroy(): void;
}

type Action = 'embed' | 'png' | 'svg' | 'tex' | 'tex-color' | 'tex-plain' | 'print';

let menuCounter = 0;

/**
 * A button that shows one text as a chip and a longer one as a menu item; in the menu, where
 * no tooltip shows, a disabled one says why under its name (`.export-why`, not part of it).
 */
function actionButton(
  action: Action,
  short: string,
  long: string,
  label: string,
): HTMLButtonElement {
  return h(
    'button',
    { type: 'button', class: 'chip export-chip', 'data-export': action, 'aria-label': label },
    h('span', { class: 'export-short', text: short }),
    h('span', { class: 'export-long', text: long }),
    h('span', { class: 'export-why', 'aria-hidden': 'true' }),
  );
}

/** Why each action cannot act in `state`, or undefined where it can. */
function reasons(
  state: ExportTarget | 'contents' | 'loading' | 'failed',
): Record<Action, string | undefined> {
  if (state === 'loading' || state === 'failed') {
    const why = state === 'loading' ? 'The scene is still loading.' : 'The scene did not load.';
    return {
      embed: why,
      png: why,
      svg: why,
      tex: why,
      'tex-color': why,
      'tex-plain': why,
      print: why,
    };
  }
  if (state === 'contents') {
    const picture = 'The contents have no figure to export: open a scene first.';
    const tex = 'The contents have no matrices: open a scene first.';
    return {
      embed: 'The contents cannot be embedded: open a scene first.',
      png: picture,
      svg: picture,
      tex,
      'tex-color': tex,
      'tex-plain': tex,
      print: 'The contents have no paper layout: open a scene to print it.',
    };
  }
  const picture = hasFigureParts(state.root)
    ? undefined
    : 'This scene has no figure to export as a picture.';
  const tex = hasTexSources(state.root)
    ? undefined
    : 'This scene shows no matrices, so there is no TeX to export.';
  return {
    embed: undefined,
    png: picture,
    svg: picture,
    tex,
    'tex-color': tex,
    'tex-plain': tex,
    print: undefined,
  };
}

/**
 * A disclosure: `toggle` shows and hides `panel` (the class `open` on `box`), closes on
 * Escape, on a click elsewhere and when focus leaves, and the arrow keys walk its buttons.
 */
function disclosure(
  disposer: Disposer,
  box: HTMLElement,
  toggle: HTMLButtonElement,
  panel: HTMLElement,
  canOpen: () => boolean,
): { close(focusToggle?: boolean): void } {
  const items = (): HTMLButtonElement[] =>
    [...panel.querySelectorAll<HTMLButtonElement>('button')].filter((b) => b.offsetParent);
  const setOpen = (open: boolean): void => {
    box.classList.toggle('open', open);
    toggle.setAttribute('aria-expanded', String(open));
  };
  const close = (focusToggle = false): void => {
    if (!box.classList.contains('open')) return;
    setOpen(false);
    if (focusToggle) toggle.focus();
  };
  disposer.listen(toggle, 'click', (e) => {
    if (!canOpen()) return;
    const open = !box.classList.contains('open');
    setOpen(open);
    // Opened from the keyboard (a click with no pointer): focus goes to the first action.
    if (open && (e as MouseEvent).detail === 0) items()[0]?.focus();
  });
  disposer.listen(box, 'keydown', (e) => {
    const ev = e as KeyboardEvent;
    if (!box.classList.contains('open')) return;
    if (ev.key === 'Escape') {
      ev.preventDefault();
      ev.stopPropagation();
      close(true);
      return;
    }
    // Left and right would leave the scene (the app's lecture keys): in an open menu they stay.
    if (ev.key === 'ArrowLeft' || ev.key === 'ArrowRight') ev.preventDefault();
    if (ev.key !== 'ArrowDown' && ev.key !== 'ArrowUp') return;
    const list = items();
    if (!list.length) return;
    ev.preventDefault();
    const at = list.indexOf(document.activeElement as HTMLButtonElement);
    const step = ev.key === 'ArrowDown' ? 1 : -1;
    list[(at + step + list.length) % list.length]?.focus();
  });
  disposer.listen(document, 'pointerdown', (e) => {
    if (!box.contains(e.target as Node)) close();
  });
  disposer.listen(box, 'focusout', (e) => {
    const to = (e as FocusEvent).relatedTarget as Node | null;
    if (to && !box.contains(to)) close();
  });
  return { close };
}

/** The one "Export" button a phone shows instead of the chips, opening `actionsId`. */
function exportToggle(actionsId: string): HTMLButtonElement {
  return h(
    'button',
    {
      type: 'button',
      class: 'chip export-toggle',
      'aria-expanded': 'false',
      'aria-controls': actionsId,
      'aria-label': 'Export',
    },
    // The word where there is room for it; on the narrowest screens only "⋯".
    h('span', { class: 'export-toggle-word', text: 'Export' }),
    h('span', { class: 'caret', 'aria-hidden': 'true', text: '▾' }),
    h('span', { class: 'export-toggle-icon', 'aria-hidden': 'true', text: '⋯' }),
  );
}

/**
 * An action that cannot act says why (`reason`): in its tooltip, in its accessible description
 * (a span in `why` with `descriptionId`) and in its own words; one that can shows its title.
 */
function markBlocked(
  button: HTMLButtonElement,
  action: Action,
  reason: string | undefined,
  why: HTMLElement,
  descriptionId: string,
): void {
  button.querySelector('.export-why')!.textContent = reason ?? '';
  if (reason) {
    // aria-disabled, not disabled: the button stays focusable, so its reason can be read.
    button.setAttribute('aria-disabled', 'true');
    appendChildren(why, h('span', { id: descriptionId, text: reason }));
    button.setAttribute('aria-describedby', descriptionId);
    button.title = reason;
  } else {
    button.removeAttribute('aria-disabled');
    button.removeAttribute('aria-describedby');
    const title = TITLES[action];
    if (title) button.title = title;
    else button.removeAttribute('title');
  }
}

/** PNG, SVG or TeX of `target` through the export module `m`, and what became of it, said. */
async function exportFile(
  m: typeof import('./export'),
  target: ExportTarget,
  action: Action,
  notify: ExportMenuOptions['notify'],
): Promise<void> {
  const scene = { id: target.id, title: target.title };
  if (action === 'png' || action === 'svg') {
    const done =
      action === 'png'
        ? await m.downloadScenePng(target.root, scene)
        : m.downloadSceneSvg(target.root, scene);
    if (!done) notify(['The figure is hidden: open its panel to export it.']);
    return;
  }
  const colors = action === 'tex-plain' ? 'plain' : 'color';
  const comments = [`Curves Lab — ${target.title}`, `Live: ${target.url()}`];
  const how = await m.copySceneTex(target.root, scene, colors, comments);
  if (how === 'none') return;
  const what =
    colors === 'plain'
      ? 'LaTeX, plain (it needs amsmath)'
      : 'LaTeX in colour (it needs amsmath and xcolor)';
  notify([
    how === 'copied'
      ? `The matrices are on the clipboard as ${what}.`
      : `The matrices were saved as a .tex file: ${what}.`,
  ]);
}

/** The menu's chips: one button per action, the TeX pair in a group of its own. */
function exportActions(id: string): {
  buttons: Record<Action, HTMLButtonElement>;
  texMenu: HTMLElement;
  texChoices: HTMLElement;
  actions: HTMLElement;
} {
  const buttons: Record<Action, HTMLButtonElement> = {
    embed: actionButton('embed', 'Embed', 'Embed in a course page…', 'Embed in a course page'),
    png: actionButton('png', 'PNG', 'Download PNG image', 'Download PNG image of the figure'),
    svg: actionButton('svg', 'SVG', 'Download SVG drawing', 'Download SVG drawing of the figure'),
    tex: actionButton('tex', 'TeX', 'TeX', 'TeX of the matrices'),
    'tex-color': actionButton(
      'tex-color',
      'Copy TeX in colour',
      'Copy TeX in colour',
      'Copy TeX in colour (xcolor)',
    ),
    'tex-plain': actionButton('tex-plain', 'Copy TeX, plain', 'Copy TeX, plain', 'Copy TeX, plain'),
    print: actionButton('print', 'Print', 'Print (paper layout)', 'Print the paper layout'),
  };
  buttons.tex.classList.add('tex-toggle');
  buttons.tex.setAttribute('aria-controls', `${id}-tex`);
  buttons.tex.setAttribute('aria-expanded', 'false');
  appendChildren(buttons.tex, h('span', { class: 'caret', 'aria-hidden': 'true', text: '▾' }));
  const texChoices = h(
    'div',
    { class: 'tex-choices', id: `${id}-tex`, role: 'group', 'aria-label': 'TeX' },
    buttons['tex-color'],
    buttons['tex-plain'],
  );
  const texMenu = h('div', { class: 'tex-menu' }, buttons.tex, texChoices);
  const actions = h(
    'div',
    { class: 'export-actions', id: `${id}-actions`, role: 'group', 'aria-label': 'Export' },
    buttons.embed,
    buttons.png,
    buttons.svg,
    texMenu,
    buttons.print,
  );
  return { buttons, texMenu, texChoices, actions };
}

type LivePrint = typeof import('./print/livePrint');

/**
 * Printing is composed on `beforeprint`, which cannot wait for code to arrive: its chunk is
 * fetched once the first scene has been shown a while (the browser's menu and a phone's share
 * sheet print too), and at once by the Print action.
 */
function printLoader(
  disposer: Disposer,
  current: () => ExportTarget | undefined,
): { load(): Promise<LivePrint>; prefetch(): void } {
  let printing: Promise<LivePrint> | undefined;
  const load = (): Promise<LivePrint> =>
    (printing ??= import('./print/livePrint').then((m) => {
      m.installLivePrint(current);
      return m;
    }));
  let printTimer = 0;
  disposer.add(() => window.clearTimeout(printTimer));
  return {
    load,
    prefetch() {
      if (printing || printTimer) return;
      printTimer = window.setTimeout(() => {
        const idle = window.requestIdleCallback ?? ((fn: () => void) => window.setTimeout(fn, 0));
        idle(() => void load());
      }, PRINT_PREFETCH_MS);
    },
  };
}

export function createExportMenu(options: ExportMenuOptions): ExportMenu {
  const disposer = new Disposer();
  const id = `export-${++menuCounter}`;
  const { buttons, texMenu, texChoices, actions } = exportActions(id);
  const toggle = exportToggle(`${id}-actions`);
  // The reasons a disabled action gives: its accessible description.
  const why = h('div', { class: 'visually-hidden' });
  const element = h('div', { class: 'export-menu' }, toggle, actions, why);

  let state: ExportTarget | 'contents' | 'loading' | 'failed' = 'loading';
  let blocked = reasons(state);
  const outer = disclosure(disposer, element, toggle, actions, () => true);
  const tex = disclosure(disposer, texMenu, buttons.tex, texChoices, () => {
    if (blocked.tex) options.notify([blocked.tex]);
    return !blocked.tex;
  });

  function show(next: typeof state): void {
    state = next;
    if (typeof next !== 'string') printing.prefetch();
    blocked = reasons(next);
    clearChildren(why);
    for (const [action, button] of Object.entries(buttons) as [Action, HTMLButtonElement][])
      markBlocked(button, action, blocked[action], why, `${id}-why-${action}`);
    if (blocked.tex) tex.close();
  }

  const printing = printLoader(disposer, () => (typeof state === 'string' ? undefined : state));

  async function act(action: Action): Promise<void> {
    const target = state;
    if (typeof target === 'string') return;
    if (action === 'embed') {
      options.onEmbed(target);
      return;
    }
    if (action === 'print') {
      await (await printing.load()).printComposed(target);
      return;
    }
    const m = await import('./export');
    await exportFile(m, target, action, options.notify);
  }

  for (const [action, button] of Object.entries(buttons) as [Action, HTMLButtonElement][]) {
    if (action === 'tex') continue;
    disposer.listen(button, 'click', () => {
      const reason = blocked[action];
      if (reason) {
        options.notify([reason]);
        return;
      }
      // The menu closes on a choice; focus goes back to the button that opened it.
      if (element.classList.contains('open')) outer.close(true);
      else if (texMenu.classList.contains('open')) tex.close(true);
      void act(action);
    });
  }
  show(state);

  return {
    element,
    show,
    destroy() {
      disposer.dispose();
    },
  };
}

/** What an action does, as its tooltip (where the chip's word alone says little). */
const TITLES: Partial<Record<Action, string>> = {
  embed: 'Embed this figure in a course page',
  png: 'Download the figure as a PNG image',
  svg: 'Download the figure as an SVG drawing',
  tex: 'The matrices as LaTeX, in colour or plain',
  'tex-color': 'LaTeX with the colours of the page: needs amsmath and xcolor',
  'tex-plain': 'LaTeX without colour: needs amsmath only',
  print: 'Print this scene as paper: vector figures, the matrices, a QR code to this state',
};

/** How long a scene is shown before the print code is fetched (after the first render's work). */
const PRINT_PREFETCH_MS = 2500;
