/**
 * Paper, page by page. The print view lays its pages out itself rather than leaving the
 * breaks to the browser: each page is a box of the sheet's size with a footer, and every
 * block (a heading with what follows it, a paragraph, a figure, a matrix, a question) goes
 * whole onto the first page with room for it. So no figure or matrix is ever cut by a page
 * break, a footer with the QR code sits at the foot of every page, and the contents know
 * each scene's page. The pages measure on screen exactly as they print: sizes are in mm,
 * and the paper's styles are the same for both media.
 */
import { h } from '../../kit/dom';
import { qrSvg } from './qrCode';

/** The sheet: A4, US Letter, or `fit` — narrow as A4 and short as Letter, so it prints on both. */
export type PaperSize = 'a4' | 'letter' | 'fit';

export const PAPER_SIZES: readonly PaperSize[] = ['a4', 'letter', 'fit'];

/** One thing that goes whole onto a page. */
export interface Block {
  readonly element: HTMLElement;
  /** A heading: never the last block of a page, it moves on with the block after it. */
  readonly keepWithNext?: boolean;
}

/** What each page of a section says at its foot. */
export interface PageFooter {
  /** The section's title ("Hermite curves"). */
  readonly title: string;
  /** The live state the section shows, for the QR code and the link; none on the title page. */
  readonly link?: string;
}

export interface Section {
  readonly blocks: readonly Block[];
  readonly footer: PageFooter;
  /** A class for the section's pages (the title page is laid out apart). */
  readonly pageClass?: string;
  /** The scene the section shows: its copied parts keep their look (the scene's CSS is scoped by it). */
  readonly scene?: string;
}

export interface Paper {
  readonly element: HTMLElement;
  /** Lays the section out on new pages; returns the number (from 1) of its first page. */
  addSection(section: Section): number;
  /** The number of pages so far. */
  readonly pageCount: number;
  /** Writes "page i of n" into every footer; call once the last section is in. */
  finish(): void;
}

/** A page's body may end this little below its last block (layout rounding), in CSS px. */
const SLACK = 0.5;

/** The link as printed under the code: without its scheme, breakable after its punctuation. */
export function shortLink(url: string): string {
  return url.replace(/^https?:\/\//, '').replace(/^file:\/\//, '');
}

function footerElement(footer: PageFooter): HTMLElement {
  const text = h(
    'div',
    { class: 'paper-footer-text' },
    h('span', { class: 'paper-footer-title', text: `Curves Lab · ${footer.title}` }),
  );
  const element = h('footer', { class: 'paper-footer' });
  if (footer.link) {
    const code = h('div', { class: 'paper-qr' });
    code.append(qrSvg(footer.link, `QR code: the live page at ${footer.link}`));
    text.append(
      h('span', { class: 'paper-footer-hint', text: 'Scan or type to open it live:' }),
      h('span', { class: 'paper-link', text: shortLink(footer.link) }),
    );
    element.append(code);
  }
  element.append(text, h('span', { class: 'paper-page-number' }));
  return element;
}

function pageElement(section: Section): { page: HTMLElement; body: HTMLElement } {
  const body = h('div', { class: 'paper-body' });
  if (section.scene) body.dataset.scene = section.scene;
  const page = h(
    'section',
    { class: section.pageClass ? `paper-page ${section.pageClass}` : 'paper-page' },
    body,
    footerElement(section.footer),
  );
  return { page, body };
}

/** How far `element` reaches below the body's foot (> 0: it does not fit). */
function overflow(body: HTMLElement, element: HTMLElement): number {
  return element.getBoundingClientRect().bottom - body.getBoundingClientRect().bottom;
}

/** A block wider than the page (a long product of matrices) is set smaller until it fits. */
function fitWidth(body: HTMLElement, element: HTMLElement): void {
  const room = body.clientWidth;
  const wide = Math.max(element.scrollWidth, element.getBoundingClientRect().width);
  if (wide > room + SLACK) element.style.zoom = String(Math.floor((room / wide) * 1000) / 1000);
}

/** A block taller than a whole page is set smaller until it fits one. */
function fitHeight(body: HTMLElement, element: HTMLElement): void {
  const top = element.getBoundingClientRect().top;
  const room = body.getBoundingClientRect().bottom - top;
  const tall = element.getBoundingClientRect().height;
  if (tall > room + SLACK) {
    const zoom = Number(element.style.zoom || '1') * (room / tall);
    element.style.zoom = String(Math.floor(zoom * 1000) / 1000);
  }
}

/**
 * `root` must be in the document and laid out (on screen, or off it): the pages are measured
 * as each block goes in.
 */
export function createPaper(root: HTMLElement, size: PaperSize): Paper {
  root.classList.add('paper');
  root.dataset.paper = size;
  const pages: HTMLElement[] = [];

  function addSection(section: Section): number {
    const first = pages.length + 1;
    let { page, body } = pageElement(section);
    root.append(page);
    pages.push(page);
    const newPage = (): void => {
      ({ page, body } = pageElement(section));
      root.append(page);
      pages.push(page);
    };
    section.blocks.forEach((block) => {
      body.append(block.element);
      fitWidth(body, block.element);
      if (overflow(body, block.element) <= SLACK) return;
      // What moves on: this block and the headings right before it that must stay with it.
      const moving = [block.element];
      const children = [...body.children] as HTMLElement[];
      for (let i = children.length - 2; i >= 0; i--) {
        const el = children[i]!;
        if (el.dataset.keepWithNext !== 'true') break;
        moving.unshift(el);
      }
      if (moving.length < body.children.length) {
        newPage();
        body.append(...moving);
      }
      fitHeight(body, block.element);
    });
    return first;
  }

  return {
    element: root,
    addSection(section) {
      // Headings are marked before their section is laid out: the loop above reads the mark.
      for (const block of section.blocks)
        if (block.keepWithNext) block.element.dataset.keepWithNext = 'true';
      return addSection(section);
    },
    get pageCount() {
      return pages.length;
    },
    finish() {
      pages.forEach((page, i) => {
        page.dataset.page = String(i + 1);
        const number = page.querySelector('.paper-page-number');
        if (number) number.textContent = `${i + 1} / ${pages.length}`;
      });
    },
  };
}
