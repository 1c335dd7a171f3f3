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
import { SCENE_CATALOG, sceneEntry } from '../../scenes/catalog';
import { answersSection } from './handoutParts';
import { createPaper } from './paperPages';
import { composeScene, questionBlocks } from './sceneSheet';
import { stageScene } from './stage';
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
/** The paper the Print action composed, ready before the print starts: beforeprint keeps it. */
let composed: HTMLElement | undefined;
let container: HTMLElement | undefined;

/** Paper's type and scheme, not the screen's, while pages are measured and printed. */
function paperContainer(): HTMLElement {
  container?.remove();
  document.documentElement.classList.remove('dark', 'projector');
  container = h('div', { class: 'paper-print paper-measuring', 'aria-hidden': 'true' });
  document.body.append(container);
  return container;
}

function shown(paper: HTMLElement): void {
  paper.classList.remove('paper-measuring');
  document.documentElement.classList.add('paper-printing');
}

/**
 * The Print action: the scene in its state now, mounted again out of sight at the desktop's
 * width in the light scheme and the page's type, as `&view=print` lays it out — so a phone and
 * a projector print the same pages as a laptop. Then the browser's print.
 */
export async function printComposed(target: PrintTarget): Promise<void> {
  const entry = sceneEntry(target.id);
  if (!entry) {
    window.print();
    return;
  }
  const paper = paperContainer();
  const state = new URL(target.url(), location.href).searchParams;
  const staged = await stageScene(await entry.load(), entry, state);
  try {
    paperOfScene(paper, { ...target, root: staged.host });
  } finally {
    staged.destroy();
  }
  shown(paper);
  composed = paper;
  window.print();
}

/** Listens for printing for as long as the page lives; `current` is the scene shown, if any. */
export function installLivePrint(current: () => PrintTarget | undefined): void {
  if (installed) return;
  installed = true;
  const html = document.documentElement;
  // The browser's own print (Ctrl+P, its menu): composed at once from the scene on screen.
  window.addEventListener('beforeprint', () => {
    if (composed && composed === container) return;
    container?.remove();
    container = undefined;
    const target = current();
    if (!target) return;
    const paper = paperContainer();
    paperOfScene(paper, target);
    shown(paper);
  });
  window.addEventListener('afterprint', () => {
    container?.remove();
    container = composed = undefined;
    html.classList.remove('paper-printing');
    applyToDocument();
  });
}
