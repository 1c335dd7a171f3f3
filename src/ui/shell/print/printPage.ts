/**
 * The paper page (PRODUCT.md: `&view=print` on any scene URL): the scene the URL names, in
 * the state it names, laid out on pages — vector figures, matrices in KaTeX, what the
 * controls are set to in words, no controls, a QR code at the foot of every page to the same
 * state live. Also the lecture handout (`?view=handout`: a title page, the contents, every
 * lecture scene in lecture order, the check-yourself answers; or `&state=<query>` repeated for
 * an instructor's own list) and the practice sheets (`?scene=practice&…&view=print`, `&key=1`
 * for the answer key). `&paper=a4|letter` sizes the pages (default: a page that fits both).
 * On screen the pages show as sheets under a small bar with Print; printed, only the sheets.
 */
import { h } from '../../kit/dom';
import { loadKatex } from '../../kit/katexView';
import { loadKatexFonts } from '../../kit/katexFonts';
import { sceneMounted, sceneOpening } from '../../kit/readiness';
import { drawOnPaper } from '../../kit/settings';
import { SCENE_CATALOG, sceneEntry } from '../../scenes/catalog';
import type { SceneEntry } from '../../scenes/catalog';
import {
  LECTURE_TITLE,
  answersSection,
  contentsSection,
  fillContents,
  titleSection,
} from './handoutParts';
import type { PaperSize } from './paperPages';
import { PAPER_SIZES, createPaper } from './paperPages';
import type { Paper } from './paperPages';
import { practicePaper } from './practiceSheet';
import type { PaperQuestion } from './sceneSheet';
import { composeScene, questionBlocks } from './sceneSheet';
import { stageScene } from './stage';
import './paper.css';

/** The parameters that say how to print, not what: the live link leaves them out. */
const PRINT_ONLY = ['view', 'paper', 'link', 'title', 'state', 'key'];

/** Scenes the lecture handout leaves out: free play, and practice (it prints as sheets). */
const NOT_IN_HANDOUT = new Set(['lab', 'practice']);

/** The address the QR codes open: `link` (an http(s) address) if given, else this page's. */
function linkBase(params: URLSearchParams): string {
  const given = params.get('link');
  if (given && /^https?:\/\/[^\s]+$/i.test(given)) {
    const url = new URL(given);
    return `${url.origin}${url.pathname}`;
  }
  return location.href.replace(/[?#].*$/, '');
}

/** A scene's live address: `base?scene=…&…`, its `,` and `;` kept readable (as the app writes it). */
export function liveUrl(base: string, state: URLSearchParams): string {
  const query = new URLSearchParams();
  const scene = state.get('scene');
  if (scene !== null) query.set('scene', scene);
  for (const [key, value] of state)
    if (key !== 'scene' && !PRINT_ONLY.includes(key)) query.append(key, value);
  const q = query.toString().replace(/%2C/gi, ',').replace(/%3B/gi, ';');
  return q ? `${base}?${q}` : base;
}

function paperSize(params: URLSearchParams): PaperSize {
  const asked = params.get('paper');
  return PAPER_SIZES.find((s) => s === asked) ?? 'fit';
}

interface PageChrome {
  readonly paper: Paper;
  notify(messages: readonly string[]): void;
}

/** The screen-only bar (Print, the live page), the notices, and the sheets' container. */
function pageChrome(root: HTMLElement, size: PaperSize, title: string, live: string): PageChrome {
  const print = h('button', { type: 'button', class: 'chip', text: 'Print' });
  print.addEventListener('click', () => window.print());
  const notices = h('div', { class: 'paper-notices', role: 'status', 'aria-live': 'polite' });
  const bar = h(
    'div',
    { class: 'paper-bar' },
    h('p', { class: 'paper-bar-title', text: `${title}: the paper layout` }),
    print,
    h('a', { class: 'chip', href: live, text: 'Open it live' }),
  );
  const sheets = h('main', { class: 'paper-sheets', 'aria-label': 'Pages' });
  root.replaceChildren(bar, notices, sheets);
  return {
    paper: createPaper(sheets, size),
    notify(messages) {
      for (const text of messages) notices.append(h('p', { class: 'notice', text }));
    },
  };
}

interface ComposedScene {
  readonly first: number;
  readonly questions: PaperQuestion[];
}

/** Mounts `entry` in `state`, lays it out on new pages, takes it down. */
async function printScene(
  chrome: PageChrome,
  entry: SceneEntry,
  state: URLSearchParams,
  link: string,
  numbering: { kicker?: string; firstQuestion: number },
): Promise<ComposedScene> {
  const scene = await entry.load();
  const staged = await stageScene(scene, entry, state);
  try {
    chrome.notify(staged.messages.map((m) => `${entry.title}: ${m}`));
    const composed = composeScene(staged.host, { ...entry, kicker: numbering.kicker });
    const first = chrome.paper.addSection({
      blocks: [...composed.blocks, ...questionBlocks(composed.questions, numbering.firstQuestion)],
      footer: { title: entry.title, link },
      scene: entry.id,
    });
    return { first, questions: composed.questions };
  } finally {
    staged.destroy();
  }
}

/** One scene's paper, with its answers on a page of their own after it. */
async function singleScene(
  root: HTMLElement,
  entry: SceneEntry,
  params: URLSearchParams,
): Promise<void> {
  const link = liveUrl(linkBase(params), params);
  document.title = `${entry.title} · Curves Lab (print)`;
  const chrome = pageChrome(root, paperSize(params), entry.title, link);
  const index = SCENE_CATALOG.indexOf(entry);
  const kicker = `Curves Lab · ${index + 1}. ${entry.title}`;
  const { questions } = await printScene(chrome, entry, params, link, { kicker, firstQuestion: 1 });
  if (questions.length) chrome.paper.addSection(answersSection(entry.title, questions, link));
  chrome.paper.finish();
}

/** Which scenes a handout holds, in order: the `state` list, or every lecture scene. */
function handoutStates(params: URLSearchParams): {
  states: { entry: SceneEntry; state: URLSearchParams }[];
  messages: string[];
} {
  const asked = params.getAll('state');
  const messages: string[] = [];
  if (asked.length === 0) {
    const states = SCENE_CATALOG.filter((e) => !NOT_IN_HANDOUT.has(e.id)).map((entry) => ({
      entry,
      state: new URLSearchParams({ scene: entry.id }),
    }));
    return { states, messages };
  }
  const states = asked.flatMap((raw, i) => {
    const state = new URLSearchParams(raw.replace(/^[^?]*\?/, ''));
    const id = state.get('scene');
    const entry = id === null ? undefined : sceneEntry(id);
    if (!entry || entry.id === 'practice') {
      messages.push(
        `State ${i + 1} (“${raw.slice(0, 80)}”) was left out: it names no scene that prints as a page.`,
      );
      return [];
    }
    return [{ entry, state }];
  });
  return { states, messages };
}

async function handout(root: HTMLElement, params: URLSearchParams): Promise<void> {
  const base = linkBase(params);
  const custom = params.getAll('state').length > 0;
  const title =
    params.get('title')?.trim().slice(0, 120) || (custom ? 'A Curves Lab handout' : LECTURE_TITLE);
  document.title = `${title} · Curves Lab handout`;
  const chrome = pageChrome(root, paperSize(params), title, base);
  const { states, messages } = handoutStates(params);
  chrome.notify(messages);
  const subtitle = custom
    ? `${states.length} scene${states.length === 1 ? '' : 's'} from Curves Lab`
    : 'Hermite and Bezier curves, basis matrices, blending functions and continuity: the lecture’s scenes, each on paper, with the check-yourself questions and their answers at the end.';
  chrome.paper.addSection(titleSection(title, subtitle, base));
  const contents = contentsSection(
    title,
    [
      ...states.map((s) => s.entry),
      {
        title: 'Check yourself: the answers',
        summary: 'The questions of the scenes again, each with its answer.',
      },
    ],
    base,
  );
  chrome.paper.addSection(contents.section);
  const pages: number[] = [];
  const questions: PaperQuestion[] = [];
  for (const [i, { entry, state }] of states.entries()) {
    const link = liveUrl(base, state);
    const kicker = `${i + 1}. ${entry.title}`;
    const done = await printScene(chrome, entry, state, link, {
      kicker,
      firstQuestion: questions.length + 1,
    });
    pages.push(done.first);
    questions.push(...done.questions);
  }
  if (questions.length) pages.push(chrome.paper.addSection(answersSection(title, questions, base)));
  else contents.entries.at(-1)?.page.closest('.paper-toc-entry')?.remove();
  fillContents(contents.entries, pages);
  chrome.paper.finish();
}

function practice(root: HTMLElement, params: URLSearchParams): void {
  const sheet = practicePaper(params);
  const link = liveUrl(linkBase(params), params);
  document.title = `${sheet.title} · Curves Lab (print)`;
  const chrome = pageChrome(root, paperSize(params), sheet.title, link);
  chrome.notify(sheet.messages);
  chrome.paper.addSection({ blocks: sheet.blocks, footer: { title: sheet.title, link } });
  chrome.paper.finish();
}

/** Builds the paper page the URL asks for into `root` (the app's element). */
export async function createPrintPage(root: HTMLElement): Promise<void> {
  const params = new URLSearchParams(location.search);
  // This document is paper: light, the page's own type, whatever the screen's settings.
  drawOnPaper(true);
  document.documentElement.classList.add('paper-view');
  const ticket = sceneOpening();
  void loadKatexFonts();
  try {
    // Paper typesets all of its formulas at once: KaTeX first, rather than formula by formula.
    await loadKatex();
    const id = params.get('scene');
    if (params.get('view') === 'handout' || id === null) await handout(root, params);
    else if (id === 'practice') practice(root, params);
    else {
      const entry = sceneEntry(id);
      if (entry) await singleScene(root, entry, params);
      else {
        await handout(root, new URLSearchParams({ view: 'handout' }));
        root.querySelector('.paper-notices')?.append(
          h('p', {
            class: 'notice',
            text: `There is no scene “${id.slice(0, 40)}”; here is the lecture handout instead.`,
          }),
        );
      }
    }
  } catch (error) {
    root.append(
      h('p', {
        class: 'notice',
        text: `The paper layout could not be made (${error instanceof Error ? error.message : String(error)}). Reload the page to try again.`,
      }),
    );
  }
  sceneMounted(ticket);
}
