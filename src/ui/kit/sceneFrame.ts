/**
 * The frame every lecture scene shares: a short title, two to four sentences
 * on what to notice, and — where the slide behind the scene has a slip listed
 * in ERRATA.md — a friendly "note on the slide" with the correct form.
 */
import { isAdoptedElement } from './adoption';
import { appendChildren, h } from './dom';
import { appendTexText, texParagraph } from './texText';
import type { Prose } from './texText';
import { createHistoryControls, watchGestures } from './undo';
import type { UndoHistory } from './undoHistory';

export interface SlideNote {
  /** What the slide writes, and what is right; prose with `$…$` math. */
  readonly text: string;
}

/** An exercise kind of the practice scene on this scene's idea, and the link's words. */
export interface PracticeLink {
  /** The practice scene's `kind` (src/practice: power-basis, hermite-point, …). */
  readonly kind: string;
  readonly label: string;
}

export interface SceneFrameOptions {
  readonly title: string;
  /** Sentences (with `$…$` math) saying what to notice; how to drag or click, for the screen alone. */
  readonly intro: readonly Prose[];
  readonly notes?: readonly SlideNote[];
  /** A reset button's action; omitted when the scene has nothing to reset. */
  readonly onReset?: () => void;
  /** The scene's undo history: Undo and Redo join Reset, and Reset becomes one step. */
  readonly history?: UndoHistory;
  /** "Practise this": links beside the title to the practice scene's exercises on this idea. */
  readonly practice?: readonly PracticeLink[];
}

export interface SceneFrame {
  readonly element: HTMLElement;
  /** Where the scene puts its figure and controls. */
  readonly body: HTMLElement;
  /** The row of controls at the top of the body (Reset sits at its end). */
  readonly toolbar: HTMLElement;
}

export function createSceneFrame(options: SceneFrameOptions): SceneFrame {
  const toolbar = h('div', {
    class: 'toolbar',
    role: 'toolbar',
    'aria-label': `${options.title} controls`,
  });
  if (options.history) {
    const { onReset } = options;
    appendChildren(
      toolbar,
      createHistoryControls(options.history, onReset ? { onReset } : undefined).element,
    );
  } else if (options.onReset) {
    const reset = h('button', { type: 'button', class: 'chip reset', text: 'Reset' });
    reset.addEventListener('click', options.onReset);
    appendChildren(toolbar, reset);
  }
  const notes = (options.notes ?? []).map((note) =>
    h(
      'aside',
      { class: 'slide-note', 'aria-label': 'Note on the slide' },
      h('strong', { class: 'slide-note-title', text: 'Note on the slide' }),
      appendTexText(h('span'), ` ${note.text}`),
    ),
  );
  const head = h(
    'header',
    { class: notes.length ? 'scene-head with-notes' : 'scene-head' },
    h(
      'div',
      { class: options.practice?.length ? 'scene-lead with-practice' : 'scene-lead' },
      h('h1', { class: 'scene-title', text: options.title }),
      ...(options.practice?.length ? [practiceLinks(options.practice)] : []),
      h('div', { class: 'scene-intro' }, ...options.intro.map((s) => texParagraph(s))),
    ),
    ...(notes.length ? [h('div', { class: 'scene-notes' }, ...notes)] : []),
  );
  const body = h('div', { class: 'scene-body' }, toolbar);
  const element = h('article', { class: 'scene' }, head, body);
  if (options.history) watchGestures(element, options.history);
  return { element, body, toolbar };
}

/**
 * "Practise this: a point Q(t) · …", plain links the app opens as a step of its own
 * (`?scene=practice&kind=…`: the exercise of the default seed, then "Next exercise").
 */
function practiceLinks(links: readonly PracticeLink[]): HTMLElement {
  const out = h('p', { class: 'scene-practice' }, 'Practise this: ');
  links.forEach((link, i) => {
    if (i > 0) appendChildren(out, ' · ');
    const query = new URLSearchParams({ scene: 'practice', kind: link.kind });
    appendChildren(out, h('a', { href: `?${query.toString()}`, text: link.label }));
  });
  return out;
}

/** Adds a control before Undo, Redo and Reset, keeping them last. */
export function addControl(frame: SceneFrame, ...controls: HTMLElement[]): void {
  const { toolbar } = frame;
  const end = toolbar.querySelector(':scope > .toolbar-end, :scope > .reset');
  for (const c of controls) {
    // A prerendered page's control is in its place already (kit/adoption.ts).
    if (isAdoptedElement(toolbar) && c.parentNode === toolbar && (!end || precedes(c, end)))
      continue;
    toolbar.insertBefore(c, end);
  }
}

const precedes = (a: Node, b: Node): boolean =>
  (a.compareDocumentPosition(b) & Node.DOCUMENT_POSITION_FOLLOWING) !== 0;
