/**
 * What a scene can export, registered by the parts that draw or typeset it: each
 * canvas registers a painter (PNG and SVG draw every canvas of the scene afresh,
 * through the same drawing code), and each group of live matrices registers a
 * function that builds their TeX from the part's state. The exporters find them
 * under a scene's root in page order, so every scene exports what it shows with
 * no list to keep in step; a part removed from the page is forgotten with it.
 */
import type { Pen } from '../../render/pen';
import type { TexEquation } from '../../tex/latex';

export interface FigurePart {
  /** The picture's size in CSS px: the canvas's as drawn on screen (0 while it has none). */
  size(): { width: number; height: number };
  /** Draws the picture onto `pen` at that size, as the screen shows it now. */
  draw(pen: Pen): void;
  /** A short title drawn above the part in an export (the screen shows it as a heading). */
  caption?(): string;
}

const parts = new WeakMap<HTMLCanvasElement, FigurePart>();
const texSources = new WeakMap<Element, () => readonly TexEquation[]>();
const TEX_SOURCE = 'data-tex-source';

/** Makes `canvas`'s picture exportable. */
export function registerFigurePart(canvas: HTMLCanvasElement, part: FigurePart): void {
  parts.set(canvas, part);
}

/** Makes the matrices typeset inside `element` exportable as TeX, built by `tex` from state. */
export function registerTexSource(element: HTMLElement, tex: () => readonly TexEquation[]): void {
  element.setAttribute(TEX_SOURCE, '');
  texSources.set(element, tex);
}

/** True when some canvas under `root` is registered (shown or not yet laid out). */
export function hasFigureParts(root: ParentNode): boolean {
  for (const canvas of root.querySelectorAll('canvas')) if (parts.has(canvas)) return true;
  return false;
}

/** True when some part under `root` typesets matrices the TeX export holds. */
export function hasTexSources(root: ParentNode): boolean {
  return root.querySelector(`[${TEX_SOURCE}]`) !== null;
}

/** A canvas under a root with its painter and its place on the page. */
export interface PlacedPart {
  readonly part: FigurePart;
  /** The canvas's box in viewport px (getBoundingClientRect). */
  readonly rect: { left: number; top: number };
  readonly width: number;
  readonly height: number;
}

/** Every registered canvas under `root` that is shown (has a size), in page order. */
export function figureParts(root: ParentNode): PlacedPart[] {
  const out: PlacedPart[] = [];
  for (const canvas of root.querySelectorAll('canvas')) {
    const part = parts.get(canvas);
    if (!part) continue;
    const { width, height } = part.size();
    // A hidden canvas (a folded panel, a singular basis's empty plot) is not in the picture.
    if (width < 2 || height < 2 || canvas.getClientRects().length === 0) continue;
    const r = canvas.getBoundingClientRect();
    out.push({ part, rect: { left: r.left, top: r.top }, width, height });
  }
  return out;
}

/** The TeX of every registered matrix group under `root`, in page order. */
export function texEquations(root: ParentNode): TexEquation[] {
  const out: TexEquation[] = [];
  for (const el of root.querySelectorAll(`[${TEX_SOURCE}]`)) {
    const source = texSources.get(el);
    if (source) out.push(...source());
  }
  return out;
}
