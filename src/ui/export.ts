/**
 * Exports of a figure, each one click: the curve view as a PNG at 2× (drawn
 * afresh onto an offscreen canvas, not copied from the screen, so it is crisp
 * whatever the screen's ratio), the same picture as SVG (vector, handles
 * included, through SvgPen), and the live matrices as TeX — the exact
 * `bmatrix` sources KaTeX keeps in each `[data-matrix]` element's MathML.
 */
import type { Pen } from '../render/pen';
import { SvgPen } from '../render/svgPen';

/** What can be exported as a picture: a curve view (CurveView) or any plane figure. */
export interface ExportableFigure {
  readonly element: HTMLElement;
  drawTo(pen: Pen, width: number, height: number): void;
}

/** The picture's size in CSS px: the stage's box as shown (the legend below it is not drawn). */
export function figureSize(figure: ExportableFigure): { width: number; height: number } {
  const stage = figure.element.querySelector<HTMLElement>('.plane') ?? figure.element;
  const width = Math.round(stage.clientWidth);
  const height = Math.round(stage.clientHeight);
  // A hidden figure has no box: export at a sensible default rather than 0×0.
  return width > 1 && height > 1 ? { width, height } : { width: 800, height: 560 };
}

/** The figure as a PNG at `scale` device pixels per CSS px (2 by default). */
export function figurePng(figure: ExportableFigure, scale = 2): Promise<Blob> {
  const { width, height } = figureSize(figure);
  const canvas = document.createElement('canvas');
  canvas.width = Math.round(width * scale);
  canvas.height = Math.round(height * scale);
  const context = canvas.getContext('2d');
  if (!context) return Promise.reject(new Error('Canvas 2D is not available in this browser.'));
  context.setTransform(scale, 0, 0, scale, 0, 0);
  figure.drawTo(context, width, height);
  return new Promise((resolve, reject) =>
    canvas.toBlob(
      (blob) => (blob ? resolve(blob) : reject(new Error('The PNG could not be made.'))),
      'image/png',
    ),
  );
}

/** The figure as a standalone SVG document. */
export function figureSvg(figure: ExportableFigure, title = 'Curves Lab figure'): string {
  const { width, height } = figureSize(figure);
  const pen = new SvgPen(width, height, title);
  figure.drawTo(pen, width, height);
  return `<?xml version="1.0" encoding="UTF-8"?>\n${pen.toString()}\n`;
}

export interface MatrixTex {
  /** The `data-matrix` name: T, M, G, C, Q or A. */
  readonly name: string;
  /** The bmatrix source, exactly as typeset. */
  readonly tex: string;
}

/** Every live matrix under `root`, in page order, with its exact TeX source. */
export function matricesTex(root: ParentNode): MatrixTex[] {
  const out: MatrixTex[] = [];
  for (const el of root.querySelectorAll<HTMLElement>('[data-matrix]')) {
    const tex = el.querySelector('annotation[encoding="application/x-tex"]')?.textContent?.trim();
    if (tex) out.push({ name: el.dataset.matrix ?? '', tex });
  }
  return out;
}

const TEX_NAMES: Record<string, string> = {
  T: '\\mathbf{T}(t)',
  M: '\\mathbf{M}',
  G: '\\mathbf{G}',
  C: '\\mathbf{C}',
  Q: '\\mathbf{Q}(t)',
  A: '\\mathbf{A}',
};

/**
 * The matrices as TeX lines, `name = \begin{bmatrix}…\end{bmatrix}`, one per
 * matrix, ready for a `\[ … \]` or an `align` environment; each line typesets
 * on its own.
 */
export function matricesTexDocument(root: ParentNode, heading?: string): string {
  const lines = matricesTex(root).map(
    ({ name, tex }) => `${TEX_NAMES[name] ?? `\\mathbf{${name}}`} = ${tex}`,
  );
  return `${heading ? `% ${heading}\n` : ''}${lines.join('\n')}\n`;
}

/** Offers `blob` as a download named `filename`. */
export function downloadBlob(blob: Blob, filename: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  a.rel = 'noopener';
  a.style.display = 'none';
  document.body.append(a);
  a.click();
  a.remove();
  // After the click has started the download.
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** A file name from a scene id: `curves-lab-hermite.png`. */
export const exportName = (scene: string, ext: string): string =>
  `curves-lab-${scene.replace(/[^a-z0-9-]/gi, '') || 'figure'}.${ext}`;

export async function downloadFigurePng(figure: ExportableFigure, scene = 'figure'): Promise<void> {
  downloadBlob(await figurePng(figure), exportName(scene, 'png'));
}

export function downloadFigureSvg(figure: ExportableFigure, scene = 'figure'): void {
  const svg = figureSvg(figure, `Curves Lab — ${scene}`);
  downloadBlob(new Blob([svg], { type: 'image/svg+xml' }), exportName(scene, 'svg'));
}

/**
 * Copies the matrices' TeX to the clipboard; where the clipboard is refused
 * (insecure origin, sandbox, file://), downloads it as a .tex file instead.
 */
export async function copyMatricesTex(
  root: ParentNode,
  scene = 'figure',
): Promise<'copied' | 'downloaded'> {
  const text = matricesTexDocument(root, `Curves Lab — ${scene}`);
  try {
    await navigator.clipboard.writeText(text);
    return 'copied';
  } catch {
    downloadBlob(new Blob([text], { type: 'application/x-tex' }), exportName(scene, 'tex'));
    return 'downloaded';
  }
}
