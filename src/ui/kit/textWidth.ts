/** A label's width in CSS px, for placing it (the Pen has no measureText; a spare context does). */
let measurer: CanvasRenderingContext2D | null | undefined;

export function textWidth(text: string, font: string): number {
  measurer ??= document.createElement('canvas').getContext('2d');
  if (!measurer) return text.length * 7;
  measurer.font = font;
  return measurer.measureText(text).width;
}
