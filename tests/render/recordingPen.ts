/**
 * A Pen that remembers what was drawn, for testing drawing functions in Node: every stroke and
 * fill with the path it painted (subpaths of points, arcs, rectangles) and the style it was
 * painted in, every text with its place, font and colour. Its styles, dash and save/restore
 * are render/penState.ts's, as SvgPen's are; `depth` counts the saves not yet restored.
 *
 * It also keeps every call in order with the style at that moment (`calls('fillText')`,
 * `{ op, args, style }`), for tests that ask what was drawn in which order.
 */
import type { Pen } from '../../src/render/pen';
import type { PenStyle } from '../../src/render/penState';
import { PenState } from '../../src/render/penState';

type Point = readonly [number, number];

export type Style = PenStyle;

export interface Arc {
  readonly x: number;
  readonly y: number;
  readonly r: number;
  readonly start: number;
  readonly end: number;
}

export interface Rect {
  readonly x: number;
  readonly y: number;
  readonly w: number;
  readonly h: number;
}

/** One stroke or fill: the path as it was when painted, and the pen's style then. */
export interface Mark {
  readonly kind: 'stroke' | 'fill' | 'fillRect';
  /** Polylines, one per moveTo (an arc or a rect is listed apart, not as points). */
  readonly subpaths: readonly (readonly Point[])[];
  readonly arcs: readonly Arc[];
  readonly rects: readonly Rect[];
  readonly style: Style;
}

export interface Text {
  readonly text: string;
  readonly x: number;
  readonly y: number;
  readonly style: Style;
}

/** A method call, with the style the pen had at that moment. */
export interface PenCall {
  readonly op: string;
  readonly args: readonly unknown[];
  readonly style: Style;
}

export class RecordingPen extends PenState implements Pen {
  /** Every call, in order. */
  readonly log: PenCall[] = [];
  readonly marks: Mark[] = [];
  readonly texts: Text[] = [];
  private subpaths: Point[][] = [];
  private arcs: Arc[] = [];
  private rects: Rect[] = [];

  beginPath(): void {
    this.record('beginPath', []);
    this.subpaths = [];
    this.arcs = [];
    this.rects = [];
  }

  closePath(): void {
    this.record('closePath', []);
    const last = this.subpaths[this.subpaths.length - 1];
    if (last && last.length > 0) last.push(last[0]!);
  }

  moveTo(x: number, y: number): void {
    this.record('moveTo', [x, y]);
    this.subpaths.push([[x, y]]);
  }

  lineTo(x: number, y: number): void {
    this.record('lineTo', [x, y]);
    const last = this.subpaths[this.subpaths.length - 1];
    if (last) last.push([x, y]);
    else this.moveTo(x, y);
  }

  arc(x: number, y: number, r: number, start: number, end: number, ccw?: boolean): void {
    this.record('arc', ccw === undefined ? [x, y, r, start, end] : [x, y, r, start, end, ccw]);
    this.arcs.push({ x, y, r, start, end });
  }

  rect(x: number, y: number, w: number, h: number): void {
    this.record('rect', [x, y, w, h]);
    this.rects.push({ x, y, w, h });
  }

  fill(): void {
    this.record('fill', []);
    this.mark('fill');
  }

  stroke(): void {
    this.record('stroke', []);
    this.mark('stroke');
  }

  fillRect(x: number, y: number, w: number, h: number): void {
    this.record('fillRect', [x, y, w, h]);
    this.marks.push({
      kind: 'fillRect',
      subpaths: [],
      arcs: [],
      rects: [{ x, y, w, h }],
      style: this.style(),
    });
  }

  fillText(text: string, x: number, y: number): void {
    this.record('fillText', [text, x, y]);
    this.texts.push({ text, x, y, style: this.style() });
  }

  override save(): void {
    this.record('save', []);
    super.save();
  }

  override restore(): void {
    super.restore();
    this.record('restore', []);
  }

  override setLineDash(segments: number[]): void {
    super.setLineDash(segments);
    this.record('setLineDash', [segments]);
  }

  /** The calls of one method (or all calls), in order. */
  calls(op?: string): PenCall[] {
    return this.log.filter((c) => op === undefined || c.op === op);
  }

  private record(op: string, args: unknown[]): void {
    this.log.push({ op, args, style: this.style() });
  }

  private mark(kind: 'stroke' | 'fill'): void {
    this.marks.push({
      kind,
      subpaths: this.subpaths.map((s) => [...s]),
      arcs: [...this.arcs],
      rects: [...this.rects],
      style: this.style(),
    });
  }

  // ---- Questions tests ask ----

  strokes(color?: string): Mark[] {
    return this.marks.filter(
      (m) => m.kind === 'stroke' && (!color || m.style.strokeStyle === color),
    );
  }

  fills(color?: string): Mark[] {
    return this.marks.filter((m) => m.kind !== 'stroke' && (!color || m.style.fillStyle === color));
  }

  /**
   * The texts as a reader sees them: haloText writes each label nine times (eight halo copies
   * in the background colour, then the label), so only the last of a run of equal words at
   * nearly one place is kept.
   */
  labels(): Text[] {
    const out: Text[] = [];
    for (const t of this.texts) {
      const prev = out[out.length - 1];
      if (prev && prev.text === t.text && Math.hypot(prev.x - t.x, prev.y - t.y) < 3) out.pop();
      out.push(t);
    }
    return out;
  }

  /** The label reading exactly `text` (the last one, if several). */
  label(text: string): Text | undefined {
    return this.labels()
      .filter((t) => t.text === text)
      .pop();
  }

  /** Every arc painted (each full circle once per paint: a fill and a stroke count twice). */
  arcsOf(kind?: Mark['kind'], color?: string): Arc[] {
    return this.marks
      .filter((m) => !kind || m.kind === kind)
      .filter(
        (m) => !color || (kind === 'stroke' ? m.style.strokeStyle : m.style.fillStyle) === color,
      )
      .flatMap((m) => m.arcs);
  }
}

/** A new recording pen. */
export const recordingPen = (): RecordingPen => new RecordingPen();

/** Distance from `p` to the nearest point of a polyline. */
export function distanceToPolyline(p: Point, line: readonly Point[]): number {
  let best = Infinity;
  for (let i = 0; i < line.length; i++) {
    const a = line[i]!;
    const b = line[i + 1] ?? a;
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const len2 = dx * dx + dy * dy;
    const u =
      len2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2)) : 0;
    best = Math.min(best, Math.hypot(p[0] - (a[0] + u * dx), p[1] - (a[1] + u * dy)));
  }
  return best;
}

/** Whether some subpath of the mark passes within `tolerance` px of `p`. */
export function passesThrough(mark: Mark, p: Point, tolerance = 0.5): boolean {
  return mark.subpaths.some((s) => distanceToPolyline(p, s) <= tolerance);
}

/** Whether some arc of the mark is centred within `tolerance` px of `p`. */
export function hasArcAt(arcs: readonly Arc[], p: Point, tolerance = 0.5): boolean {
  return arcs.some((a) => Math.hypot(a.x - p[0], a.y - p[1]) <= tolerance);
}
