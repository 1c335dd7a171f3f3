/**
 * A scene on paper, composed from the scene as it is mounted: its title, its sentences and
 * its note on the slide (the page's own typeset text), what its controls are set to (in
 * words), every figure it shows drawn again as SVG by the figure's own painter
 * (exportSources.ts) in the light scheme, every matrix typeset by KaTeX from the TeX the
 * parts build from their state, and its check-yourself questions with room to answer (their
 * answers go to the end of the paper). Nothing interactive is carried over: no button, no
 * field, no canvas.
 */
import { SvgPen } from '../../../render/svgPen';
import type { TexEquation } from '../../../tex/latex';
import { uniqueEquations } from '../../../tex/latex';
import { h } from '../../kit/dom';
import { figureParts, texEquations } from '../../kit/exportSources';
import type { PlacedPart } from '../../kit/exportSources';
import { renderTex } from '../../kit/katexView';
import { appendTexText } from '../../kit/texText';
import { drawOnPaper, theme } from '../../kit/settings';
import { controlReadings } from './controlReadings';
import type { Block } from './paperPages';

/** The scene as the paper names it. */
export interface SceneHeading {
  readonly id: string;
  readonly title: string;
  /** Its one line in the contents: the head of a scene without sentences of its own (the lab). */
  readonly summary: string;
  /** "Scene 5 of 10", or nothing. */
  readonly kicker?: string;
}

/** A check-yourself question, and its answer for the end of the paper. */
export interface PaperQuestion {
  /** The scene it belongs to. */
  readonly scene: string;
  readonly question: HTMLElement;
  readonly answer: readonly HTMLElement[];
}

export interface ScenePaper {
  readonly blocks: Block[];
  readonly questions: PaperQuestion[];
}

/** How large a figure prints: its screen size times this, at most the page's width. */
const FIGURE_SCALE = 0.8;

/** What a field or menu holds, as text on paper (its live value: a copy keeps only the markup's). */
function valueText(el: Element): string | undefined {
  if (el instanceof HTMLSelectElement) return el.selectedOptions[0]?.textContent?.trim();
  if (el instanceof HTMLInputElement) {
    if (el.type === 'checkbox' || el.type === 'radio') return el.checked ? '☑' : '☐';
    if (el.type === 'range') return el.getAttribute('aria-valuetext') ?? el.value;
    if (el.type === 'button' || el.type === 'submit' || el.type === 'hidden') return undefined;
    return el.value;
  }
  if (el instanceof HTMLTextAreaElement) return el.value;
  return undefined;
}

/**
 * What says something else on paper: a figure's own controls, in words, what they show (the 3D
 * view's bar: "Perspective view"), rather than print as controls; and words in a sentence for
 * the screen alone, how to drag, click or press (kit/texText.ts screenWords), as paper says it
 * (with `$…$` math). An empty word prints nothing.
 */
export const PAPER_WORDS = '[data-paper-words]';

function paperWords(el: Element): HTMLElement {
  const words = (el as HTMLElement).dataset.paperWords ?? '';
  if (el.tagName === 'SPAN') return appendTexText(h('span'), words);
  return h('p', { class: 'paper-view-words', text: words });
}

/**
 * A copy of a part of the page for paper: its typeset text as it is, every field and menu
 * replaced by what it holds, no button, no canvas, no ids (they would repeat), links as words
 * (the live page is the QR code's).
 */
export function paperCopy<T extends Element>(el: T): T {
  if (el.matches(PAPER_WORDS)) return paperWords(el) as unknown as T;
  const copy = el.cloneNode(true) as T;
  // A folded section holds what the screen does not show (and may not have built yet).
  // So does what it hides (a field for a typed t while a menu's t is chosen): the copy shows
  // everything it holds once its `hidden` is gone. The element itself may be hidden (an answer).
  const folded = 'details:not([open]), [hidden]';
  for (const d of copy.querySelectorAll(folded)) d.remove();
  const fields = [...el.querySelectorAll('input, select, textarea')].filter((f) => {
    const out = f.closest(folded);
    return !out || out === el;
  });
  [...copy.querySelectorAll('input, select, textarea')].forEach((field, i) => {
    const value = fields[i] ? valueText(fields[i]!) : undefined;
    // A slider's value is written beside it already (its <output>).
    const shownBeside =
      field.matches('[type="range"]') && field.parentElement?.querySelector('output');
    if (value === undefined || value === '' || shownBeside) field.remove();
    else field.replaceWith(h('span', { class: 'paper-value', text: value }));
  });
  for (const node of [copy, ...copy.querySelectorAll('*')]) {
    for (const name of [
      'id',
      'for',
      'aria-describedby',
      'aria-labelledby',
      'aria-controls',
      'tabindex',
      'hidden',
      'aria-live',
      'role',
    ])
      node.removeAttribute(name);
  }
  for (const x of copy.querySelectorAll(
    'button, canvas, .visually-hidden, .handle-layer, .fit-button',
  ))
    x.remove();
  for (const bar of copy.querySelectorAll(PAPER_WORDS)) bar.replaceWith(paperWords(bar));
  for (const a of copy.querySelectorAll('a')) a.replaceWith(...a.childNodes);
  // A folded section prints open: paper has no fold.
  for (const d of copy.querySelectorAll('details')) d.setAttribute('open', '');
  return copy;
}

function headBlocks(root: HTMLElement, heading: SceneHeading): Block[] {
  const head = h(
    'header',
    { class: 'paper-scene-head' },
    heading.kicker ? h('p', { class: 'paper-kicker', text: heading.kicker }) : undefined,
    h('h1', { class: 'paper-title', text: heading.title }),
  );
  const blocks: Block[] = [{ element: head, keepWithNext: true }];
  const intro = [...root.querySelectorAll<HTMLElement>('.scene-intro > p')];
  if (intro.length === 0)
    blocks.push({ element: h('p', { class: 'paper-text', text: heading.summary }) });
  for (const p of intro) {
    const copy = paperCopy(p);
    copy.className = 'paper-text';
    blocks.push({ element: copy });
  }
  for (const note of root.querySelectorAll<HTMLElement>('.slide-note')) {
    const copy = paperCopy(note);
    copy.className = 'paper-note';
    blocks.push({ element: copy });
  }
  return blocks;
}

function settingsBlock(root: HTMLElement): Block | undefined {
  const readings = controlReadings(root);
  if (readings.length === 0) return undefined;
  const p = h('p', { class: 'paper-settings' }, h('strong', { text: 'As set: ' }));
  readings.forEach((reading, i) => {
    if (i) p.append(h('span', { class: 'paper-sep', 'aria-hidden': 'true', text: ' · ' }));
    p.append(h('span', { class: 'paper-setting', text: reading }));
  });
  return { element: p };
}

/** The part drawn again by its painter, as an <svg> of vector paths and text. */
export function figureSvg(part: PlacedPart, title: string): SVGSVGElement {
  const { width, height } = part;
  const pen = new SvgPen(width, height, title);
  pen.fillStyle = theme().background;
  pen.fillRect(0, 0, width, height);
  pen.beginPart(0, 0, width, height, '1');
  part.part.draw(pen);
  pen.endPart();
  const doc = new DOMParser().parseFromString(pen.toString(), 'image/svg+xml');
  const svg = document.importNode(doc.documentElement, true) as unknown as SVGSVGElement;
  svg.removeAttribute('width');
  svg.removeAttribute('height');
  svg.setAttribute('class', 'paper-svg');
  svg.setAttribute('role', 'img');
  svg.setAttribute('aria-label', title);
  return svg;
}

/** The panel a canvas is shown in (`.part`), if it shows no other registered canvas. */
function panelOf(
  canvas: Element,
  root: HTMLElement,
  registered: readonly Element[],
): HTMLElement | undefined {
  const part = canvas.parentElement?.closest<HTMLElement>('.part');
  if (!part || !root.contains(part)) return undefined;
  return registered.filter((c) => part.contains(c)).length === 1 ? part : undefined;
}

/** `panel`'s content in order, with `svg` where the canvas's figure was; its title as a caption. */
function panelFigure(panel: HTMLElement, canvas: Element, svg: SVGSVGElement): HTMLElement {
  const figure = h('figure', { class: 'paper-figure' });
  const fill = (from: Element): void => {
    for (const child of from.children) {
      if (child.contains(canvas)) {
        // The plane (or its canvas) becomes the drawing; a wrapper around it is opened up.
        if (child === canvas || child.classList.contains('plane')) figure.append(svg);
        else fill(child);
        continue;
      }
      if (child.getClientRects().length === 0 || !(child.textContent ?? '').trim()) continue;
      const copy = paperCopy(child);
      if (child.matches('.part-title')) copy.className = 'paper-caption';
      else copy.classList.add('paper-legend');
      figure.append(copy);
    }
  };
  fill(panel);
  return figure;
}

function figureBlocks(root: HTMLElement, heading: SceneHeading): Block[] {
  const canvases = [...root.querySelectorAll('canvas')];
  const placed = figureParts(root);
  // The canvases that have painters, found again by their boxes (figureParts gives parts, not nodes).
  const canvasOf = (p: PlacedPart): HTMLCanvasElement | undefined =>
    canvases.find((c) => {
      const r = c.getBoundingClientRect();
      return Math.abs(r.left - p.rect.left) < 1 && Math.abs(r.top - p.rect.top) < 1;
    });
  const registered = placed.map(canvasOf).filter((c): c is HTMLCanvasElement => !!c);
  return placed.map((part, i) => {
    const caption = part.part.caption?.();
    const canvas = canvasOf(part);
    const panel = canvas && panelOf(canvas, root, registered);
    const title =
      caption ||
      panel?.querySelector('.part-title')?.textContent?.trim() ||
      `${heading.title}: figure ${i + 1}`;
    const svg = figureSvg(part, title);
    let figure: HTMLElement;
    if (panel && canvas) figure = panelFigure(panel, canvas, svg);
    else {
      figure = h('figure', { class: 'paper-figure' });
      if (caption) figure.append(h('figcaption', { class: 'paper-caption', text: caption }));
      figure.append(svg);
    }
    figure.style.width = `min(100%, ${Math.round(part.width * FIGURE_SCALE)}px)`;
    return { element: figure };
  });
}

/**
 * The scene's other panels — tables, readouts, derivations — copied as text: those with no
 * figure, no matrix the TeX export holds, no check-yourself prompt, and, where the scene shows
 * matrices, no table of the numbers those matrices hold.
 */
function textBlocks(root: HTMLElement): Block[] {
  const withMatrices = root.querySelector('[data-tex-source]') !== null;
  return [...root.querySelectorAll<HTMLElement>('.part')]
    .filter((part) => {
      if (part.parentElement?.closest('.part')) return false;
      // Hidden, or a fold the screen keeps closed (only its summary line would print).
      if (part.getClientRects().length === 0 || part.closest('details:not([open])')) return false;
      if (part.querySelector('canvas, [data-tex-source], [data-check]')) return false;
      if (part.matches('[data-tex-source], [data-check]')) return false;
      if (withMatrices && part.querySelector('.geometry-table, table input')) return false;
      if (withMatrices && part.matches('.geometry')) return false;
      return (part.textContent ?? '').trim().length > 0;
    })
    .map((part) => {
      const copy = paperCopy(part);
      copy.className = 'paper-panel';
      for (const t of copy.querySelectorAll('.part-title')) t.className = 'paper-panel-title';
      return { element: copy };
    });
}

/** `symbol = relation = value`, each matrix once (as the TeX export writes them). */
export function equationTex(same: readonly TexEquation[]): string {
  const first = same[0]!;
  const relations = same.map((e) => e.relation).filter((r): r is string => !!r);
  return [first.symbol, ...relations, first.tex].join(' = ');
}

function matrixBlocks(root: HTMLElement): Block[] {
  const groups = uniqueEquations(texEquations(root));
  if (groups.length === 0) return [];
  const title = h('h2', { class: 'paper-heading', text: 'The matrices' });
  return [
    { element: title, keepWithNext: true },
    ...groups.map((same) => {
      const el = h('div', { class: 'paper-equation' });
      renderTex(el, equationTex(same), true);
      return { element: el };
    }),
  ];
}

/**
 * The scene's check-yourself prompts: `[data-check="prompt"]`, each with its
 * `[data-check="question"]` and `[data-check="answer"]` (the summary's, the cubic's, the
 * continuity scene's).
 */
export function sceneQuestions(root: HTMLElement, scene: string): PaperQuestion[] {
  return [...root.querySelectorAll<HTMLElement>('[data-check="prompt"]')].flatMap((prompt) => {
    const question = prompt.querySelector<HTMLElement>('[data-check="question"]');
    if (!question) return [];
    const answer = [...prompt.querySelectorAll<HTMLElement>('[data-check="answer"]')];
    // The question's words only (a <summary> or a <p> on screen), to sit in a sentence.
    const words = h('span', { class: 'paper-q' }, ...paperCopy(question).childNodes);
    return [{ scene, question: words, answer: answer.map((a) => paperCopy(a)) }];
  });
}

/** The questions as a scene's page prints them: numbered, with ruled room to answer. */
export function questionBlocks(questions: readonly PaperQuestion[], first = 1): Block[] {
  if (questions.length === 0) return [];
  const title = h('h2', { class: 'paper-heading', text: 'Check yourself' });
  return [
    { element: title, keepWithNext: true },
    ...questions.map((q, i) => {
      const text = h('div', { class: 'paper-question-text' }, q.question);
      const element = h(
        'div',
        { class: 'paper-question' },
        h('span', { class: 'paper-question-number', text: `${first + i}.` }),
        text,
        h('div', { class: 'paper-answer-lines', 'aria-hidden': 'true' }),
      );
      return { element };
    }),
  ];
}

/**
 * The scene mounted under `root` (laid out, drawn at least once), composed for paper. Its
 * painters draw in the light scheme whatever the screen's.
 */
export function composeScene(root: HTMLElement, heading: SceneHeading): ScenePaper {
  const was = drawOnPaper(true);
  try {
    const questions = sceneQuestions(root, heading.title);
    const settings = settingsBlock(root);
    return {
      blocks: [
        ...headBlocks(root, heading),
        ...(settings ? [settings] : []),
        ...figureBlocks(root, heading),
        ...matrixBlocks(root),
        ...textBlocks(root),
      ],
      questions,
    };
  } finally {
    drawOnPaper(was);
  }
}
