/**
 * A picture composed of drawings, as the exports make them: a scene's canvases placed as the
 * page arranges them, each in its own box and clipped to it as its canvas clips it on screen,
 * with their titles. Painted onto a canvas context (the PNG) or written as SVG.
 */
import type { Pen } from './pen';
import { SvgPen } from './svgPen';

/** One drawing in a picture, in its own box. */
export interface PicturePart {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
  draw(pen: Pen): void;
}

/** A title drawn above a part (left-aligned, on its baseline). */
export interface PictureCaption {
  readonly text: string;
  readonly x: number;
  readonly y: number;
  readonly font: string;
  readonly color: string;
}

/** A picture to export: its size, a background, its parts and their titles. */
export interface Picture {
  readonly width: number;
  readonly height: number;
  readonly background?: string;
  readonly parts: readonly PicturePart[];
  readonly captions: readonly PictureCaption[];
}

function drawCaptions(pen: Pen, captions: readonly PictureCaption[]): void {
  for (const c of captions) {
    pen.save();
    pen.fillStyle = c.color;
    pen.font = c.font;
    pen.textAlign = 'left';
    pen.textBaseline = 'alphabetic';
    pen.fillText(c.text, c.x, c.y);
    pen.restore();
  }
}

function drawBackground(pen: Pen, picture: Picture): void {
  if (!picture.background) return;
  pen.fillStyle = picture.background;
  pen.fillRect(0, 0, picture.width, picture.height);
}

/**
 * The picture onto a canvas `context` whose backing store is `scale` device pixels per CSS px.
 * (A real context, not a Pen: the parts' boxes need its translate and clip.)
 */
export function paintPicture(context: CanvasRenderingContext2D, picture: Picture, scale: number) {
  context.setTransform(scale, 0, 0, scale, 0, 0);
  drawBackground(context, picture);
  for (const part of picture.parts) {
    context.save();
    context.translate(part.x, part.y);
    context.beginPath();
    context.rect(0, 0, part.width, part.height);
    context.clip();
    context.beginPath();
    part.draw(context);
    context.restore();
  }
  drawCaptions(context, picture.captions);
}

/** The picture as a standalone SVG document: one clipped group per part. */
export function pictureSvg(picture: Picture, title = 'Curves Lab figure'): string {
  const pen = new SvgPen(picture.width, picture.height, title);
  drawBackground(pen, picture);
  picture.parts.forEach((part, i) => {
    pen.beginPart(part.x, part.y, part.width, part.height, String(i + 1));
    part.draw(pen);
    pen.endPart();
  });
  drawCaptions(pen, picture.captions);
  return `<?xml version="1.0" encoding="UTF-8"?>\n${pen.toString()}\n`;
}
