/**
 * A Pen that writes SVG: the same drawing code that paints the canvas records
 * its paths, fills, strokes and labels as vector elements (the export of the
 * curve view). Canvas semantics kept: one current path per beginPath, state
 * saved and restored as a stack, arcs in the canvas's y-down angle sense.
 */
import type { Pen } from './pen';
import { PenState, paint } from './penState';

const TAU = Math.PI * 2;

/** Coordinates to a hundredth of a pixel: exact enough, and short. */
const num = (v: number): string => String(Math.round(v * 100) / 100 || 0);

export function escapeXml(text: string): string {
  return text
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;');
}

const ANCHOR: Record<CanvasTextAlign, string> = {
  left: 'start',
  start: 'start',
  center: 'middle',
  right: 'end',
  end: 'end',
};

const BASELINE: Record<CanvasTextBaseline, string> = {
  top: 'text-before-edge',
  hanging: 'hanging',
  middle: 'central',
  alphabetic: 'alphabetic',
  ideographic: 'ideographic',
  bottom: 'text-after-edge',
};

export class SvgPen extends PenState implements Pen {
  private path = '';
  private current: [number, number] | undefined;
  private subpathStart: [number, number] | undefined;
  private readonly elements: string[] = [];
  private readonly defs: string[] = [];
  private parts = 0;
  private idPrefix = '';

  constructor(
    readonly width: number,
    readonly height: number,
    /** Read by screen readers and file browsers. */
    readonly title = 'Curves Lab figure',
  ) {
    super();
  }

  beginPath(): void {
    this.path = '';
    this.current = undefined;
    this.subpathStart = undefined;
  }

  closePath(): void {
    if (!this.current) return;
    this.path += 'Z';
    this.current = this.subpathStart;
  }

  moveTo(x: number, y: number): void {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    this.path += `M${num(x)} ${num(y)}`;
    this.current = [x, y];
    this.subpathStart = [x, y];
  }

  lineTo(x: number, y: number): void {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    if (!this.current) {
      this.moveTo(x, y);
      return;
    }
    this.path += `L${num(x)} ${num(y)}`;
    this.current = [x, y];
  }

  rect(x: number, y: number, w: number, h: number): void {
    this.moveTo(x, y);
    this.lineTo(x + w, y);
    this.lineTo(x + w, y + h);
    this.lineTo(x, y + h);
    this.closePath();
  }

  arc(
    x: number,
    y: number,
    radius: number,
    startAngle: number,
    endAngle: number,
    counterclockwise = false,
  ): void {
    if (![x, y, radius, startAngle, endAngle].every(Number.isFinite) || radius < 0) return;
    const at = (a: number): [number, number] => [
      x + radius * Math.cos(a),
      y + radius * Math.sin(a),
    ];
    const start = at(startAngle);
    // Like the canvas, an arc joins the current point with a straight line.
    if (this.current) this.lineTo(start[0], start[1]);
    else this.moveTo(start[0], start[1]);
    const travel = counterclockwise ? startAngle - endAngle : endAngle - startAngle;
    const sweepFlag = counterclockwise ? 0 : 1;
    const r = num(radius);
    if (travel >= TAU) {
      // A full circle: two half arcs (one SVG arc cannot end where it starts).
      const half = at(startAngle + (counterclockwise ? -Math.PI : Math.PI));
      this.path += `A${r} ${r} 0 1 ${sweepFlag} ${num(half[0])} ${num(half[1])}`;
      this.path += `A${r} ${r} 0 1 ${sweepFlag} ${num(start[0])} ${num(start[1])}`;
      this.current = start;
      return;
    }
    const amount = ((travel % TAU) + TAU) % TAU;
    const end = at(startAngle + (counterclockwise ? -amount : amount));
    this.path += `A${r} ${r} 0 ${amount > Math.PI ? 1 : 0} ${sweepFlag} ${num(end[0])} ${num(end[1])}`;
    this.current = end;
  }

  fill(_fillRule?: unknown): void {
    if (!this.path) return;
    this.elements.push(
      `<path d="${this.path}" fill="${escapeXml(paint(this.fillStyle))}"${this.alpha()}/>`,
    );
  }

  stroke(_path?: unknown): void {
    if (!this.path) return;
    this.elements.push(`<path d="${this.path}" fill="none"${this.strokeAttributes()}/>`);
  }

  fillRect(x: number, y: number, w: number, h: number): void {
    this.elements.push(
      `<rect x="${num(x)}" y="${num(y)}" width="${num(w)}" height="${num(h)}" fill="${escapeXml(paint(this.fillStyle))}"${this.alpha()}/>`,
    );
  }

  fillText(text: string, x: number, y: number, _maxWidth?: number): void {
    this.elements.push(
      `<text x="${num(x)}" y="${num(y)}" fill="${escapeXml(paint(this.fillStyle))}" style="font: ${escapeXml(this.font)}" text-anchor="${ANCHOR[this.textAlign]}" dominant-baseline="${BASELINE[this.textBaseline]}"${this.alpha()}>${escapeXml(text)}</text>`,
    );
  }

  /**
   * Starts a part of a composed picture: what is drawn until `endPart` is in the box at
   * (x, y), in the box's own coordinates, clipped to it as its canvas clips it on screen.
   */
  beginPart(x: number, y: number, width: number, height: number, name: string): void {
    // Unique beyond this document too: two exports inlined in one page keep their own clips.
    this.idPrefix ||= `cl${Math.random().toString(36).slice(2, 8)}-`;
    const id = `${this.idPrefix}part-${++this.parts}`;
    this.defs.push(
      `<clipPath id="${id}"><rect width="${num(width)}" height="${num(height)}"/></clipPath>`,
    );
    this.elements.push(
      `<g class="figure-part" data-part="${escapeXml(name)}" transform="translate(${num(x)} ${num(y)})" clip-path="url(#${id})">`,
    );
    this.save();
    this.beginPath();
  }

  endPart(): void {
    this.restore();
    this.beginPath();
    this.elements.push('</g>');
  }

  /** The finished document. */
  override toString(): string {
    const w = num(this.width);
    const h = num(this.height);
    const defs = this.defs.length ? `<defs>${this.defs.join('')}</defs>` : '';
    return (
      `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">` +
      `<title>${escapeXml(this.title)}</title>${defs}${this.elements.join('')}</svg>`
    );
  }

  private alpha(): string {
    return this.globalAlpha < 1 ? ` opacity="${num(this.globalAlpha)}"` : '';
  }

  private strokeAttributes(): string {
    let out = ` stroke="${escapeXml(paint(this.strokeStyle))}" stroke-width="${num(this.lineWidth)}"`;
    if (this.lineCap !== 'butt') out += ` stroke-linecap="${this.lineCap}"`;
    if (this.lineJoin !== 'miter') out += ` stroke-linejoin="${this.lineJoin}"`;
    if (this.dash.length && this.dash.some((d) => d > 0))
      out += ` stroke-dasharray="${this.dash.map(num).join(' ')}"`;
    return out + this.alpha();
  }
}
