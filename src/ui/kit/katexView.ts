/**
 * The one place that calls KaTeX. Output keeps its MathML (screen readers and
 * tests read it); `trust` stays false, so TeX can never make links or HTML.
 *
 * KaTeX (≈80 kB gzip) is its own chunk, fetched only when a formula is not in the typeset
 * cache (texCache.ts): a scene that arrives prerendered (issue 20) shows its first frame
 * without it, and the app fetches it once that frame is up. A formula asked for before KaTeX
 * has arrived waits for it; `whenTexSettled` says when none is waiting.
 */
import type { MatrixTexOptions } from '../../tex/matrixTex';
import { bmatrix } from '../../tex/matrixTex';
import { isAdoptedElement, keepTypeset, placedAll } from './adoption';
import { canMorph, morphNode } from './morph';
import { whenIdle } from './idle';
import { cachedTypeset, hasTypeset, peekTypeset, rememberTypeset } from './texCache';

export const KATEX_OPTIONS = {
  output: 'htmlAndMathml',
  throwOnError: false,
  trust: false,
  strict: 'ignore',
} as const;

type Katex = typeof import('katex').default;

let katex: Katex | undefined;
let loading: Promise<void> | undefined;

/** Whether KaTeX has arrived (a formula not in the cache typesets at once). */
export function katexLoaded(): boolean {
  return katex !== undefined;
}

/** Fetches KaTeX (once); resolves when it can typeset. A failed fetch may be tried again. */
export function loadKatex(): Promise<void> {
  loading ??= import('katex').then(
    (module) => {
      katex = module.default;
    },
    (error: unknown) => {
      loading = undefined;
      throw error;
    },
  );
  return loading;
}

interface Waiting {
  readonly tex: string;
  readonly displayMode: boolean;
  readonly done?: () => void;
  /** What the element held when it began to wait: the formula replaces only that. */
  readonly stale: readonly ChildNode[];
}

/** Elements whose formula waits for KaTeX: the latest TeX of each. */
const waiting = new Map<HTMLElement, Waiting>();
let settledWaiters: (() => void)[] = [];

/** Resolves when no formula waits for KaTeX (at once if none does). */
export function whenTexSettled(): Promise<void> {
  return waiting.size === 0
    ? Promise.resolve()
    : new Promise((resolve) => settledWaiters.push(resolve));
}

function settle(): void {
  if (waiting.size) return;
  const done = settledWaiters;
  settledWaiters = [];
  for (const resolve of done) resolve();
}

/** KaTeX has arrived: typeset what waited for it. */
function typesetWaiting(): void {
  for (const [element, w] of [...waiting]) {
    waiting.delete(element);
    const node = typeset(element.ownerDocument, w.tex, w.displayMode);
    if (!node) renderTex(element, w.tex, w.displayMode, w.done);
    else {
      replaceStale(element, w, node);
      w.done?.();
    }
  }
  settle();
}

/**
 * What waited is replaced by `node`; what was appended to the element meanwhile stays after it
 * (the punctuation prose glues to a formula, kit/texText.ts).
 */
function replaceStale(element: HTMLElement, w: Waiting, node: Node): void {
  for (const child of w.stale) if (child.parentNode === element) child.remove();
  element.prepend(node);
}

/** KaTeX could not be fetched (offline, no cached copy): the formulas show as their TeX. */
function showWaitingAsSource(): void {
  for (const [element, w] of [...waiting]) {
    waiting.delete(element);
    replaceStale(element, w, sourceText(element.ownerDocument, w.tex));
  }
  settle();
}

/** The typeset node for `tex`: a copy from the cache, else KaTeX's (kept), else undefined. */
function typeset(
  doc: Document,
  tex: string,
  displayMode: boolean,
  count: 'katexRuns' | 'warmRuns' = 'katexRuns',
): Element | undefined {
  if (!texMode.naive) {
    const hit = cachedTypeset(tex, displayMode);
    // Already a fresh copy: moved into the page (from a prerendered page's document), not
    // copied a second time (a basis switch's M, labels and legend: 0.8 ms at load 9).
    if (hit) return hit.ownerDocument === doc ? hit : doc.adoptNode(hit);
  }
  if (!katex) return undefined;
  const holder = doc.createElement('span');
  texStats[count]++;
  try {
    katex.render(tex, holder, { ...KATEX_OPTIONS, displayMode });
  } catch {
    // TeX errors typeset as text (throwOnError: false); this is KaTeX refusing the page itself.
    return sourceText(doc, tex);
  }
  const node = holder.firstElementChild;
  if (node) rememberTypeset(tex, displayMode, node);
  return node ?? sourceText(doc, tex);
}

/** A formula that cannot be typeset, shown as its TeX (never as markup). */
function sourceText(doc: Document, tex: string): Element {
  const span = doc.createElement('span');
  span.className = 'tex-unavailable';
  span.title = 'This formula could not be typeset; this is its TeX source.';
  span.textContent = tex;
  return span;
}

/**
 * Typesets `tex` into `element`, replacing what was there; `done` runs once it is in place
 * (now, or when KaTeX has arrived).
 */
export function renderTex(
  element: HTMLElement,
  tex: string,
  displayMode = false,
  done?: () => void,
): void {
  const shown = (): void => {
    waiting.delete(element);
    done?.();
    settle();
  };
  // The prerendered page's formula, adopted in place (kit/adoption.ts): nothing to typeset.
  // A cached formula is read, not copied: only what differs is (a switch's M, labels, legend).
  if (keepTypeset(element, tex, displayMode) || morphInto(element, peekTypeset(tex, displayMode))) {
    shown();
    return;
  }
  const node = typeset(element.ownerDocument, tex, displayMode);
  if (node) {
    if (!morphInto(element, node)) {
      element.replaceChildren(node);
      placedAll(element);
    }
    shown();
    return;
  }
  const first = waiting.size === 0;
  const stale = waiting.get(element)?.stale ?? [...element.childNodes];
  waiting.set(element, { tex, displayMode, done, stale });
  if (first) loadKatex().then(typesetWaiting, showWaitingAsSource);
}

/**
 * The formula `element` shows, written into so that it becomes `next` (kit/morph.ts), when it
 * holds one formula and nothing else: a basis switch then keeps what M, its labels and the
 * legend share with the last basis's, instead of making the browser style and lay out all anew.
 */
function morphInto(element: HTMLElement, next: Element | undefined): boolean {
  const old = element.firstChild;
  if (!next || !old || old !== element.lastChild || texMode.naive) return false;
  if (isAdoptedElement(element) || !canMorph(old, next)) return false;
  morphNode(old, next);
  return true;
}

/** How much of an idle period a warm-up leaves to the page (ms). */
const WARM_SLACK_MS = 4;

/**
 * Typesets, while the page is idle, inline formulas it is likely to ask for next (the lab's
 * other bases: M, the panel's labels, the legend), into the cache only, so that the switch
 * itself copies rather than typesets. `formulas` is read when the work starts. Returns the
 * function that stops it (the scene is gone).
 */
export function warmTypesets(formulas: () => readonly string[]): () => void {
  let stopped = false;
  const doc = document;
  whenIdle(() => {
    if (stopped) return;
    void loadKatex().then(
      () => {
        const queue = stopped ? [] : formulas().filter((tex) => !hasTypeset(tex, false));
        const slice = (deadline?: IdleDeadline): void => {
          do {
            const tex = queue.shift();
            if (tex !== undefined && !stopped) typeset(doc, tex, false, 'warmRuns');
          } while (queue.length && (deadline?.timeRemaining() ?? 0) > WARM_SLACK_MS);
          if (queue.length && !stopped) whenIdle(slice);
        };
        whenIdle(slice);
      },
      () => undefined,
    );
  });
  return () => {
    stopped = true;
  };
}

/**
 * Counts typesets, so the bench and tests can see how much work an update did: `renders` live
 * TeX set anew (from the cache or not), `katexRuns` KaTeX's own runs for the page (`warmRuns` those
 * of a warm-up, at idle), `cellUpdates` numbers written into a matrix in place.
 */
export const texStats = { renders: 0, katexRuns: 0, warmRuns: 0, cellUpdates: 0 };

/**
 * The bench's naive baseline (`npm run bench`): every live matrix typeset
 * again on every update, as a simple implementation would. Never on in the app.
 */
export const texMode = { naive: false };

/**
 * A piece of live TeX that is typeset again only when its TeX changed: a drag
 * that leaves T and M alone costs nothing for them.
 */
export class LiveTex {
  private tex = '';
  constructor(readonly element: HTMLElement) {}

  set(tex: string): void {
    if (tex === this.tex && !texMode.naive) return;
    this.tex = tex;
    texStats.renders++;
    renderTex(this.element, tex);
  }

  /** Forgets the cached TeX, so the next `set` typesets. */
  invalidate(): void {
    this.tex = '';
  }

  get source(): string {
    return this.tex;
  }
}

/** A decimal as formatDecimal writes it; only these cells are updated in place. */
const PLAIN_NUMBER = /^-?\d+(\.\d+)?$/;

interface CellNodes {
  /** The span KaTeX wraps a cell's content in (HTML side). */
  readonly html: HTMLElement;
  /** The element holding the cell's <mo>/<mn> (MathML side). */
  readonly math: Element;
}

/** How long a live matrix's numbers stay unchanged before its columns fit them again (ms). */
const SETTLE_MS = 200;

/**
 * Whether a handle is held now in `node`'s document or shadow root: the plane marks the handle
 * it drags, the 3D view its canvas (`.dragging`). Read when the numbers have rested, never in a
 * frame; no listener is left on the page (the embed's figures come and go).
 */
function handleHeld(node: Node): boolean {
  const root = node.getRootNode() as Partial<ParentNode>;
  const held = root.querySelector?.('.handle.dragging, canvas.dragging');
  return held !== null && held !== undefined;
}

/** A decimal's shape: sign, digits before the point, digits after it. */
interface NumberShape {
  readonly sign: boolean;
  readonly whole: number;
  readonly fraction: number;
}

function shapeOf(cell: string): NumberShape {
  const sign = cell.startsWith('-') || cell.startsWith('\u2212');
  const body = sign ? cell.slice(1) : cell;
  const point = body.indexOf('.');
  return point < 0
    ? { sign, whole: body.length, fraction: 0 }
    : { sign, whole: point, fraction: body.length - point - 1 };
}

const widerShape = (a: NumberShape, b: NumberShape): NumberShape => ({
  sign: a.sign || b.sign,
  whole: Math.max(a.whole, b.whole),
  fraction: Math.max(a.fraction, b.fraction),
});

const sameShape = (a: NumberShape, b: NumberShape): boolean =>
  a.sign === b.sign && a.whole === b.whole && a.fraction === b.fraction;

/** The number of that shape as wide as any (tabular figures: every digit as wide as 0). */
const roomOf = (s: NumberShape): string =>
  `${s.sign ? '\u2212' : ''}${'0'.repeat(s.whole)}${s.fraction ? `.${'0'.repeat(s.fraction)}` : ''}`;

/**
 * A live matrix of decimals (G, C = M·G, Q(t), T). The first time, and whenever
 * its shape or colours change, KaTeX typesets it; after that a changed number is
 * written into its cell in place — in the HTML and in the MathML copy, with the
 * TeX annotation kept true — which costs a few DOM writes instead of a typeset.
 * The cells KaTeX makes for a decimal are simple and stable: one `mord` span for
 * the digits, preceded by one for the minus sign (U+2212); MathML `<mo>−</mo><mn>…</mn>`.
 *
 * While its numbers keep changing (a drag, Play), a column keeps the room of the widest number
 * it has held (all the while a handle is held), and of `floor` (one for every column, or one a column: T's three decimals):
 * styles.css, `.live-matrix`. So a drag moves no box of the page but when a column first needs
 * a wider number (a sign, one more digit). SETTLE_MS after the last change each column is as
 * wide as its numbers again: the matrices are as narrow as a fresh typeset, which the projected
 * lecture needs (e2e/fold.spec.ts), and look exactly like one (e2e/matrices.spec.ts).
 */
export class LiveMatrix {
  private cells: string[][] = [];
  private layoutKey = '';
  private nodes: CellNodes[][] | undefined;
  private annotation: Element | null = null;
  private rooms: NumberShape[] = [];
  private settleTimer = 0;
  /** The numbers have kept still for SETTLE_MS: fit the columns, unless a handle is still held. */
  private readonly settle = (): void => {
    // A matrix taken off the page (an embedded figure removed mid-drag) waits for nothing.
    if (!this.element.isConnected) {
      this.settleTimer = 0;
      return;
    }
    this.settleTimer = handleHeld(this.element)
      ? window.setTimeout(this.settle, SETTLE_MS)
      : (this.fitRooms(false), 0);
  };

  constructor(
    readonly element: HTMLElement,
    private readonly floor: string | readonly string[] = '',
  ) {
    element.classList.add('live-matrix');
  }

  /** Column j's room for `cells`, at least its floor (and what it had, when `grow`). */
  private roomFor(j: number, column: readonly string[], grow: boolean): NumberShape {
    let room = shapeOf(typeof this.floor === 'string' ? this.floor : (this.floor[j] ?? ''));
    if (grow && this.rooms[j]) room = widerShape(room, this.rooms[j]);
    for (const cell of column) room = widerShape(room, shapeOf(cell));
    return room;
  }

  /** Writes column j's room into its cells' boxes (a style write: the one relayout it costs). */
  private showRoom(j: number): void {
    const text = JSON.stringify(roomOf(this.rooms[j]!));
    for (const row of this.nodes ?? []) row[j]?.html.style.setProperty('--widest-cell', text);
  }

  set(cells: readonly (readonly string[])[], options: MatrixTexOptions = {}): void {
    const key = `${cells.length}x${cells[0]?.length ?? 0}|${options.rowColors?.join() ?? ''}|${options.columnColors?.join() ?? ''}`;
    if (
      !texMode.naive &&
      key === this.layoutKey &&
      this.nodes &&
      cells.every((row) => row.every((c) => PLAIN_NUMBER.test(c)))
    ) {
      let changed = false;
      cells.forEach((row, i) =>
        row.forEach((cell, j) => {
          if (cell === this.cells[i]?.[j]) return;
          changed = true;
          this.writeCell(i, j, cell, options.rowColors?.[i] ?? options.columnColors?.[j]);
        }),
      );
      // The TeX is built only for a change: most of a drag's frames leave most matrices alone.
      if (changed) {
        if (this.annotation) setText(this.annotation, bmatrix(cells, options));
        this.cells = cells.map((row) => [...row]);
        this.fitRooms(true);
        clearTimeout(this.settleTimer);
        this.settleTimer = window.setTimeout(this.settle, SETTLE_MS);
      }
      return;
    }
    texStats.renders++;
    this.cells = cells.map((row) => [...row]);
    this.layoutKey = key;
    this.nodes = undefined;
    renderTex(this.element, bmatrix(cells, options), false, () => {
      this.nodes = this.index(cells.length, cells[0]?.length ?? 0);
      this.annotation = this.element.querySelector('annotation');
      // Typeset anew: each column as wide as its numbers (and its floor), no wider.
      this.rooms = (cells[0] ?? []).map((_, j) => this.roomFor(j, columnOf(cells, j), false));
      this.rooms.forEach((_, j) => this.showRoom(j));
    });
  }

  /**
   * Gives each column the room its numbers need: at least what it had (`keep`, while the
   * numbers change) or just theirs (once they have settled).
   */
  private fitRooms(keep: boolean): void {
    this.rooms.forEach((room, j) => {
      const next = this.roomFor(j, columnOf(this.cells, j), keep);
      if (sameShape(next, room)) return;
      this.rooms[j] = next;
      this.showRoom(j);
    });
  }

  /** Finds each cell's nodes in KaTeX's output; undefined (so: always typeset) if the shape is not the one expected. */
  private index(rows: number, cols: number): CellNodes[][] | undefined {
    const columns = this.element.querySelectorAll<HTMLElement>(
      '.katex-html .mtable > .col-align-c',
    );
    const mathRows = this.element.querySelectorAll('.katex-mathml mtr');
    if (columns.length !== cols || mathRows.length !== rows) return undefined;
    const out: CellNodes[][] = [];
    for (let i = 0; i < rows; i++) out.push([]);
    for (let j = 0; j < cols; j++) {
      const boxes = columns[j]!.querySelectorAll<HTMLElement>(
        ':scope > .vlist-t > .vlist-r > .vlist > span > .mord',
      );
      if (boxes.length !== rows) return undefined;
      for (let i = 0; i < rows; i++) {
        const mtd = mathRows[i]!.children[j];
        let math: Element | null | undefined = mtd?.firstElementChild;
        // A coloured cell nests one more <mstyle mathcolor>.
        if (math?.firstElementChild?.getAttribute('mathcolor')) math = math.firstElementChild;
        if (!math) return undefined;
        out[i]!.push({ html: boxes[i]!, math });
      }
    }
    return out;
  }

  private writeCell(i: number, j: number, cell: string, color: string | undefined): void {
    const nodes = this.nodes?.[i]?.[j];
    if (!nodes) return;
    texStats.cellUpdates++;
    const negative = cell.startsWith('-');
    const digits = negative ? cell.slice(1) : cell;
    // The sign is as before (the common case while dragging): only the digits' text changes.
    const parts = negative ? 2 : 1;
    if (nodes.html.childElementCount === parts && nodes.math.childElementCount === parts) {
      setText(nodes.html.lastElementChild!, digits);
      setText(nodes.math.lastElementChild!, digits);
      return;
    }
    const doc = this.element.ownerDocument;
    const span = (text: string): HTMLElement => {
      const s = doc.createElement('span');
      s.className = 'mord';
      if (color) s.style.color = color;
      s.textContent = text;
      return s;
    };
    nodes.html.replaceChildren(...(negative ? [span('\u2212'), span(digits)] : [span(digits)]));
    const ns = 'http://www.w3.org/1998/Math/MathML';
    const mn = doc.createElementNS(ns, 'mn');
    mn.textContent = digits;
    if (negative) {
      const mo = doc.createElementNS(ns, 'mo');
      mo.textContent = '\u2212';
      nodes.math.replaceChildren(mo, mn);
    } else {
      nodes.math.replaceChildren(mn);
    }
  }
}

const columnOf = (cells: readonly (readonly string[])[], j: number): string[] =>
  cells.map((row) => row[j] ?? '');

/** Rewrites an element's one text node in place (no node is created or dropped). */
function setText(el: Element, text: string): void {
  const only = el.firstChild;
  if (only && only === el.lastChild && only.nodeType === Node.TEXT_NODE) {
    if ((only as Text).data !== text) (only as Text).data = text;
  } else el.textContent = text;
}
