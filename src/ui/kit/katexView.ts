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
import { whenIdle } from './idle';
import { cachedTypeset, hasTypeset, rememberTypeset } from './texCache';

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
    renderTex(element, w.tex, w.displayMode, w.done);
  }
  settle();
}

/** KaTeX could not be fetched (offline, no cached copy): the formulas show as their TeX. */
function showWaitingAsSource(): void {
  for (const [element, w] of [...waiting]) {
    waiting.delete(element);
    element.replaceChildren(sourceText(element.ownerDocument, w.tex));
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
    if (hit) return doc.importNode(hit, true);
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
  const node = typeset(element.ownerDocument, tex, displayMode);
  if (node) {
    waiting.delete(element);
    element.replaceChildren(node);
    done?.();
    settle();
    return;
  }
  const first = waiting.size === 0;
  waiting.set(element, { tex, displayMode, done });
  if (first) loadKatex().then(typesetWaiting, showWaitingAsSource);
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

/**
 * The widest number a live matrix of geometry-derived decimals keeps room for by default: a
 * sign, a digit before the point and two after, as a drag in a fitted view writes a point
 * (snapped to a hundredth of the grid's step). A wider number widens its column.
 */
export const WIDEST_DECIMAL = '\u22120.00';

/**
 * A live matrix of decimals (G, C = M·G, Q(t), T). The first time, and whenever
 * its shape or colours change, KaTeX typesets it; after that a changed number is
 * written into its cell in place — in the HTML and in the MathML copy, with the
 * TeX annotation kept true — which costs a few DOM writes instead of a typeset.
 * The cells KaTeX makes for a decimal are simple and stable: one `mord` span for
 * the digits, preceded by one for the minus sign (U+2212); MathML `<mo>−</mo><mn>…</mn>`.
 *
 * Each cell keeps room for `widest` (styles.css, `.live-matrix`; one for every cell, or one a
 * column), so a digit written while a point is dragged changes no box on the page.
 */
export class LiveMatrix {
  private cells: string[][] = [];
  private layoutKey = '';
  private nodes: CellNodes[][] | undefined;
  private annotation: Element | null = null;

  constructor(
    readonly element: HTMLElement,
    private readonly widest: string | readonly string[] = WIDEST_DECIMAL,
  ) {
    element.classList.add('live-matrix');
    if (typeof widest === 'string')
      element.style.setProperty('--widest-cell', JSON.stringify(widest));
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
        const room = this.widest[j];
        if (typeof this.widest !== 'string' && room !== undefined)
          boxes[i]!.style.setProperty('--widest-cell', JSON.stringify(room));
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

/** Rewrites an element's one text node in place (no node is created or dropped). */
function setText(el: Element, text: string): void {
  const only = el.firstChild;
  if (only && only === el.lastChild && only.nodeType === Node.TEXT_NODE) {
    if ((only as Text).data !== text) (only as Text).data = text;
  } else el.textContent = text;
}
