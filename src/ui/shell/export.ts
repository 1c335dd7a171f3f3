/**
 * Exports, each one click: a scene's figure — every canvas it shows, composed into one
 * picture as the page arranges them — as a PNG at 2× (drawn afresh onto an offscreen
 * canvas, not copied from the screen, so it is crisp whatever the screen's ratio) and as
 * SVG (vector, through SvgPen, each canvas a clipped group), and the scene's matrices as a
 * LaTeX snippet built from the parts' state (src/tex/latex.ts), in colour or plain.
 */
import type { Pen } from '../../render/pen';
import type { Picture, PictureCaption, PicturePart } from '../../render/picture';
import { paintPicture, pictureSvg } from '../../render/picture';
import type { TexColors } from '../../tex/latex';
import { latexSnippet } from '../../tex/latex';
import { figureParts, texEquations } from '../kit/exportSources';
import { layoutPicture } from './pictureLayout';
import { theme } from '../kit/settings';
import { textWidth } from '../kit/textWidth';

/** What can be exported as a picture on its own: a curve view (CurveView) or any plane figure. */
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

/** One figure as a picture of its own (the embed's toPNG and toSVG). */
export function figurePicture(figure: ExportableFigure): Picture {
  const { width, height } = figureSize(figure);
  return {
    width,
    height,
    parts: [{ x: 0, y: 0, width, height, draw: (pen) => figure.drawTo(pen, width, height) }],
    captions: [],
  };
}

/** A title that fits `width`: in a smaller face if need be, cut short with "…" at the last. */
function fitCaption(text: string, width: number, size: number, family: string): [string, string] {
  const fontAt = (px: number): string => `600 ${px}px ${family}`;
  for (const px of [size, Math.round(size * 0.88), Math.round(size * 0.78)]) {
    if (textWidth(text, fontAt(px)) <= width) return [text, fontAt(px)];
  }
  const font = fontAt(Math.round(size * 0.78));
  let cut = text;
  while (cut.length > 1 && textWidth(`${cut}…`, font) > width) cut = cut.slice(0, -1);
  return [`${cut.trimEnd()}…`, font];
}

/**
 * Every canvas shown under `root` (a scene), composed as the page arranges them, each
 * with its title where it has one; undefined when the scene has no canvas to show.
 */
export function scenePicture(root: ParentNode): Picture | undefined {
  const shown = figureParts(root);
  if (shown.length === 0) return undefined;
  const th = theme();
  const size = th.fontSize + 1;
  const boxes = shown.map((s) => ({
    left: s.rect.left,
    top: s.rect.top,
    width: s.width,
    height: s.height,
    caption: s.part.caption?.() || undefined,
  }));
  const layout = layoutPicture(boxes, Math.round(size * 1.6));
  const captions: PictureCaption[] = [];
  const parts = shown.map((s, i): PicturePart => {
    const at = layout.placed[i]!;
    const caption = boxes[i]!.caption;
    if (caption && at.captionY !== undefined) {
      const [text, font] = fitCaption(caption, at.width, size, th.fontFamily);
      captions.push({ text, x: at.x + 2, y: at.captionY, font, color: th.label });
    }
    return {
      x: at.x,
      y: at.y,
      width: at.width,
      height: at.height,
      draw: (pen) => s.part.draw(pen),
    };
  });
  return { width: layout.width, height: layout.height, background: th.background, parts, captions };
}

/** The picture as a PNG at `scale` device pixels per CSS px (2 by default). */
export function picturePng(picture: Picture, scale = 2): Promise<Blob> {
  const canvas = document.createElement('canvas');
  canvas.width = Math.round(picture.width * scale);
  canvas.height = Math.round(picture.height * scale);
  const context = canvas.getContext('2d');
  if (!context) return Promise.reject(new Error('Canvas 2D is not available in this browser.'));
  paintPicture(context, picture, scale);
  return new Promise((resolve, reject) =>
    canvas.toBlob(
      (blob) => (blob ? resolve(blob) : reject(new Error('The PNG could not be made.'))),
      'image/png',
    ),
  );
}

/** One figure as a PNG (the embed's toPNG). */
export const figurePng = (figure: ExportableFigure, scale = 2): Promise<Blob> =>
  picturePng(figurePicture(figure), scale);

/** One figure as an SVG document (the embed's toSVG). */
export const figureSvg = (figure: ExportableFigure, title?: string): string =>
  pictureSvg(figurePicture(figure), title);

/**
 * The matrices shown under `root` as a LaTeX snippet (src/tex/latex.ts), built from the
 * parts' state; undefined when there are none.
 */
export function sceneTex(
  root: ParentNode,
  colors: TexColors,
  comments: readonly string[] = [],
): string | undefined {
  const equations = texEquations(root);
  return equations.length ? latexSnippet(equations, { colors, comments }) : undefined;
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

/** What a scene is called in its exports' file names and titles. */
export interface ExportScene {
  readonly id: string;
  readonly title: string;
}

/** Downloads the scene's picture as a PNG; false when it has none. */
export async function downloadScenePng(root: ParentNode, scene: ExportScene): Promise<boolean> {
  const picture = scenePicture(root);
  if (!picture) return false;
  downloadBlob(await picturePng(picture), exportName(scene.id, 'png'));
  return true;
}

/** Downloads the scene's picture as an SVG drawing; false when it has none. */
export function downloadSceneSvg(root: ParentNode, scene: ExportScene): boolean {
  const picture = scenePicture(root);
  if (!picture) return false;
  const svg = pictureSvg(picture, `Curves Lab — ${scene.title}`);
  downloadBlob(new Blob([svg], { type: 'image/svg+xml' }), exportName(scene.id, 'svg'));
  return true;
}

/**
 * Copies the scene's matrices as LaTeX to the clipboard; where the clipboard is refused
 * (insecure origin, sandbox, file://), downloads them as a .tex file instead.
 */
export async function copySceneTex(
  root: ParentNode,
  scene: ExportScene,
  colors: TexColors,
  comments: readonly string[] = [],
): Promise<'copied' | 'downloaded' | 'none'> {
  const text = sceneTex(root, colors, comments);
  if (!text) return 'none';
  try {
    await navigator.clipboard.writeText(text);
    return 'copied';
  } catch {
    const name = exportName(colors === 'plain' ? `${scene.id}-plain` : scene.id, 'tex');
    downloadBlob(new Blob([text], { type: 'application/x-tex' }), name);
    return 'downloaded';
  }
}
