/**
 * Printing from the app (the Print action, Ctrl+P, the browser's menu, a phone's share sheet):
 * on `beforeprint` the scene on screen is composed for paper, synchronously, into a container
 * only print shows — the same composer and the same pages as `&view=print`, drawn from the
 * scene as it is now (its figures as laid out on this screen), in the light scheme and the
 * page's own type whatever the screen's scheme or projector setting; `afterprint` removes it
 * and puts the screen's settings back.
 */
import { h } from '../../kit/dom';
import { applyToDocument } from '../../kit/settings';
import { SCENE_CATALOG } from '../../scenes/catalog';
import { answersSection } from './handoutParts';
import { createPaper } from './paperPages';
import { composeScene, questionBlocks } from './sceneSheet';
import './paper.css';

/** The scene on screen, as the export menu knows it. */
export interface PrintTarget {
  readonly id: string;
  readonly title: string;
  readonly root: HTMLElement;
  /** The address of its state now: the QR code's. */
  url(): string;
}

/** Lays the scene out on pages inside `container` (in the document, laid out). */
export function paperOfScene(container: HTMLElement, target: PrintTarget): void {
  const paper = createPaper(container, 'fit');
  const entry = SCENE_CATALOG.find((e) => e.id === target.id);
  const number = entry ? `${SCENE_CATALOG.indexOf(entry) + 1}. ` : '';
  const composed = composeScene(target.root, {
    id: target.id,
    title: target.title,
    summary: entry?.summary ?? '',
    kicker: `Curves Lab · ${number}${target.title}`,
  });
  const link = target.url();
  paper.addSection({
    blocks: [...composed.blocks, ...questionBlocks(composed.questions)],
    footer: { title: target.title, link },
    scene: target.id,
  });
  if (composed.questions.length)
    paper.addSection(answersSection(target.title, composed.questions, link));
  paper.finish();
}

let installed = false;

/** Listens for printing for as long as the page lives; `current` is the scene shown, if any. */
export function installLivePrint(current: () => PrintTarget | undefined): void {
  if (installed) return;
  installed = true;
  let container: HTMLElement | undefined;
  const html = document.documentElement;
  window.addEventListener('beforeprint', () => {
    container?.remove();
    container = undefined;
    const target = current();
    if (!target) return;
    // Paper's type and scheme, not the screen's, while the pages are measured and printed.
    html.classList.remove('dark', 'projector');
    container = h('div', { class: 'paper-print paper-measuring', 'aria-hidden': 'true' });
    document.body.append(container);
    paperOfScene(container, target);
    container.classList.remove('paper-measuring');
    html.classList.add('paper-printing');
  });
  window.addEventListener('afterprint', () => {
    container?.remove();
    container = undefined;
    html.classList.remove('paper-printing');
    applyToDocument();
  });
}
