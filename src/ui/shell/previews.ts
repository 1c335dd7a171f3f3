/** The contents page's previews on their canvases, crisp at the screen's pixel ratio. */
import { drawPreview as drawPreviewOn, hasPreview } from '../../render/previews';

export function drawPreview(canvas: HTMLCanvasElement, id: string): void {
  const ctx = canvas.getContext('2d');
  if (!ctx || !hasPreview(id)) return;
  const dpr = Math.min(3, window.devicePixelRatio || 1);
  const w = canvas.width;
  const hgt = canvas.height;
  canvas.width = w * dpr;
  canvas.height = hgt * dpr;
  canvas.style.aspectRatio = `${w} / ${hgt}`;
  ctx.scale(dpr, dpr);
  drawPreviewOn(ctx, id, w, hgt);
}
