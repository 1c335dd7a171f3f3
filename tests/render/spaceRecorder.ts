/**
 * A Pen that records what is drawn, for testing drawing code in Node: each stroke and fill with
 * the path's points and the style it was drawn in, and each text with its place. Its styles,
 * dash and save/restore are a canvas's (render/penState.ts), as recordingPen.ts's are.
 */
import type { Pen } from '../../src/render/pen';
import { PenState } from '../../src/render/penState';

export interface Mark {
  readonly kind: 'stroke' | 'fill' | 'text' | 'rect';
  /** Subpaths of the current path, each a list of [x, y] (arcs recorded by their centre). */
  readonly paths: readonly (readonly [number, number][])[];
  readonly style: string;
  readonly dash: readonly number[];
  readonly alpha: number;
  readonly text?: string;
}

export class RecordingPen extends PenState implements Pen {
  marks: Mark[] = [];
  private paths: [number, number][][] = [];

  beginPath(): void {
    this.paths = [];
  }
  closePath(): void {}
  moveTo(x: number, y: number): void {
    this.paths.push([[x, y]]);
  }
  lineTo(x: number, y: number): void {
    if (this.paths.length === 0) this.paths.push([]);
    this.paths[this.paths.length - 1]!.push([x, y]);
  }
  arc(x: number, y: number): void {
    this.paths.push([[x, y]]);
  }
  rect(x: number, y: number, w: number, h: number): void {
    this.paths.push([
      [x, y],
      [x + w, y + h],
    ]);
  }
  private record(kind: Mark['kind'], style: unknown, extra: Partial<Mark> = {}): void {
    this.marks.push({
      kind,
      paths: this.paths.map((p) => p.slice()),
      style: String(style),
      dash: this.dash.slice(),
      alpha: this.globalAlpha,
      ...extra,
    });
  }
  fill(): void {
    this.record('fill', this.fillStyle);
  }
  stroke(): void {
    this.record('stroke', this.strokeStyle);
  }
  fillRect(x: number, y: number, w: number, h: number): void {
    this.marks.push({
      kind: 'rect',
      paths: [
        [
          [x, y],
          [x + w, y + h],
        ],
      ],
      style: String(this.fillStyle),
      dash: [],
      alpha: this.globalAlpha,
    });
  }
  fillText(text: string, x: number, y: number): void {
    this.marks.push({
      kind: 'text',
      paths: [[[x, y]]],
      style: String(this.fillStyle),
      dash: [],
      alpha: this.globalAlpha,
      text,
    });
  }
}
