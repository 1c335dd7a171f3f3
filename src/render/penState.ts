/**
 * The state a Pen keeps as a canvas keeps it: the styles, the dash pattern, and save/restore
 * as a stack. The pens that are not a canvas (SvgPen for the exports, the tests' recording
 * pen) extend it, so they agree with the canvas and with each other.
 */

/** The styles at one moment, paints as strings. */
export interface PenStyle {
  readonly fillStyle: string;
  readonly strokeStyle: string;
  readonly lineWidth: number;
  readonly font: string;
  readonly textAlign: CanvasTextAlign;
  readonly textBaseline: CanvasTextBaseline;
  readonly lineCap: CanvasLineCap;
  readonly lineJoin: CanvasLineJoin;
  readonly globalAlpha: number;
  readonly lineDash: readonly number[];
}

/** A paint as a colour string (gradients and patterns are not drawn by our code). */
export const paint = (style: unknown): string => (typeof style === 'string' ? style : '#000');

export abstract class PenState {
  fillStyle: string | CanvasGradient | CanvasPattern = '#000000';
  strokeStyle: string | CanvasGradient | CanvasPattern = '#000000';
  lineWidth = 1;
  font = '10px sans-serif';
  textAlign: CanvasTextAlign = 'start';
  textBaseline: CanvasTextBaseline = 'alphabetic';
  lineCap: CanvasLineCap = 'butt';
  lineJoin: CanvasLineJoin = 'miter';
  globalAlpha = 1;

  protected dash: number[] = [];
  private readonly stack: PenStyle[] = [];

  /** The current styles. */
  style(): PenStyle {
    return {
      fillStyle: paint(this.fillStyle),
      strokeStyle: paint(this.strokeStyle),
      lineWidth: this.lineWidth,
      font: this.font,
      textAlign: this.textAlign,
      textBaseline: this.textBaseline,
      lineCap: this.lineCap,
      lineJoin: this.lineJoin,
      globalAlpha: this.globalAlpha,
      lineDash: [...this.dash],
    };
  }

  save(): void {
    this.stack.push(this.style());
  }

  restore(): void {
    const s = this.stack.pop();
    if (!s) return;
    this.fillStyle = s.fillStyle;
    this.strokeStyle = s.strokeStyle;
    this.lineWidth = s.lineWidth;
    this.font = s.font;
    this.textAlign = s.textAlign;
    this.textBaseline = s.textBaseline;
    this.lineCap = s.lineCap;
    this.lineJoin = s.lineJoin;
    this.globalAlpha = s.globalAlpha;
    this.dash = [...s.lineDash];
  }

  /** Saves not yet restored: a drawing function leaves as many as it found. */
  get depth(): number {
    return this.stack.length;
  }

  setLineDash(segments: number[]): void {
    // The canvas ignores a pattern with a negative or non-finite entry, and repeats an odd one.
    if (!segments.every((v) => Number.isFinite(v) && v >= 0)) return;
    this.dash = segments.length % 2 ? [...segments, ...segments] : [...segments];
  }
}
