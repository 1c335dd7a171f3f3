/**
 * A panel that folds to its title line: on a screen too short for everything,
 * the secondary panels of a scene start folded so the figure, its key matrices
 * and the controls stay above the fold; on a tall screen they start open.
 * The student opens or folds each one with a click; the content is the same.
 */
import './foldPanel.css';
import { appendChildren, h } from '../kit/dom';
import type { FigureTheme } from '../kit/figureTheme';
import { appendTexText } from '../kit/texText';

/** Screens at least this tall, in the normal setting, show every panel open (1920×1080 and up). */
export const TALL_SCREEN = '(min-height: 1000px)';

/** Whether a scene's secondary panels should start open: a tall screen, normal type. */
export function roomForEverything(theme: FigureTheme): boolean {
  return window.matchMedia(TALL_SCREEN).matches && !theme.projector();
}

export interface FoldOptions {
  /** The summary line (prose with `$…$` math); omitted, the panel's own (live) title moves there. */
  readonly title?: string;
  /** Whether it starts open. */
  readonly open: boolean;
  /** A class for the details element, for a scene's layout and its tests. */
  readonly className?: string;
}

/** Wraps a `.part` panel in a `<details>` whose summary is the panel's title. */
export function foldPanel(panel: HTMLElement, options: FoldOptions): HTMLDetailsElement {
  const own = panel.querySelector(':scope > .part-title');
  const summary = h('summary', { class: 'part-title fold-title' });
  if (options.title !== undefined) {
    own?.remove();
    // One flex item for the words and their formulas, so they flow (and wrap) as one line.
    appendChildren(summary, appendTexText(h('span', { class: 'fold-label' }), options.title));
  } else if (own) {
    // The live title (say "… at t = 0.3") keeps updating inside the summary.
    own.classList.remove('part-title');
    appendChildren(summary, own);
  }
  // The card is the details'; the panel inside loses its own.
  panel.classList.add('fold-body');
  return h(
    'details',
    { class: `part fold-panel ${options.className ?? ''}`.trim(), open: options.open },
    summary,
    panel,
  );
}
