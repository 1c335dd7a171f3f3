import { describe, expect, it } from 'vitest';
import type { SpriteContext, StampScreen } from '../../src/render/labelSprites';
import { stampLabels } from '../../src/render/labelSprites';
import { haloText } from '../../src/render/shapes';
import { defaultOrbitCamera } from '../../src/render/camera3d';
import { LIGHT_THEME } from '../../src/render/palette';
import { drawLabels, spaceFrame } from '../../src/render/space';
import { SvgPen } from '../../src/render/svgPen';
import { RecordingPen } from './recordingPen';

/** A bitmap's context: records what is drawn in it, measures "P2" as 16 × 12 px. */
class SpriteRecorder extends RecordingPen {
  transform: number[] = [1, 0, 0, 1, 0, 0];
  readonly canvas: { width: number; height: number };
  constructor(width: number, height: number) {
    super();
    this.canvas = { width, height };
  }
  measureText(): TextMetrics {
    return {
      actualBoundingBoxLeft: 0,
      actualBoundingBoxRight: 16,
      actualBoundingBoxAscent: 12,
      actualBoundingBoxDescent: 0,
    } as TextMetrics;
  }
  setTransform(...m: number[]): void {
    this.transform = m;
  }
}

/** A screen's context at a pixel ratio of 2 (CSS px): its label copies and its own text. */
class ScreenRecorder extends RecordingPen {
  readonly copies: { image: unknown; x: number; y: number; w: number; h: number }[] = [];
  getTransform(): DOMMatrix {
    return { a: 2, b: 0, c: 0, d: 2, e: 0, f: 0 } as DOMMatrix;
  }
  drawImage(image: unknown, x: number, y: number, w: number, h: number): void {
    this.copies.push({ image, x, y, w, h });
  }
}

function screen(): { pen: ScreenRecorder; sprites: SpriteRecorder[] } {
  const pen = new ScreenRecorder();
  const sprites: SpriteRecorder[] = [];
  stampLabels(pen as unknown as StampScreen, (w, h) => {
    const s = new SpriteRecorder(w, h);
    sprites.push(s);
    return s as unknown as SpriteContext;
  });
  return { pen, sprites };
}

const FONT = '700 14px sans-serif';

describe('halo labels on a screen', () => {
  it('are drawn once into a bitmap, then copied: one drawImage a label a frame, no text', () => {
    const { pen, sprites } = screen();
    for (let frame = 0; frame < 3; frame++)
      haloText(pen, 'P2', 100.3 + frame, 50, '#c05000', '#ffffff', FONT);
    expect(pen.calls('fillText')).toEqual([]);
    expect(pen.copies).toHaveLength(3);
    // One bitmap (and the measurer): the label's nine texts, halo first, in the label's font.
    const [, bitmap] = sprites;
    expect(sprites).toHaveLength(2);
    const texts = bitmap!.calls('fillText');
    expect(texts).toHaveLength(9);
    expect(texts.map((c) => c.style.fillStyle)).toEqual([...Array(8).fill('#ffffff'), '#c05000']);
    expect(texts.every((c) => c.style.font === FONT && c.args[0] === 'P2')).toBe(true);
    expect(bitmap!.transform).toEqual([2, 0, 0, 2, 0, 0]);
    // 3 px of room each side at ×2: 44 × 36 device px, the text's corner at (6, 30).
    expect(bitmap!.canvas).toEqual({ width: 44, height: 36 });
    expect(texts[8]!.args.slice(1)).toEqual([3, 15]);
    // Copied at whole device pixels, the text's corner where the text would stand.
    for (const [i, c] of pen.copies.entries()) {
      expect(c.image).toBe(bitmap!.canvas);
      expect([c.w, c.h]).toEqual([22, 18]);
      expect(Number.isInteger(c.x * 2) && Number.isInteger(c.y * 2)).toBe(true);
      expect(Math.abs(c.x + 3 - (100.3 + i))).toBeLessThanOrEqual(0.25);
      expect(c.y + 15).toBe(50);
    }
  });

  it('get a bitmap each for another text, colour or font', () => {
    const { pen, sprites } = screen();
    haloText(pen, 'P2', 10, 10, '#c05000', '#ffffff', FONT);
    haloText(pen, 'P3', 10, 10, '#c05000', '#ffffff', FONT);
    haloText(pen, 'P2', 10, 10, '#008060', '#ffffff', FONT);
    haloText(pen, 'P2', 10, 10, '#c05000', '#000000', FONT);
    haloText(pen, 'P2', 10, 10, '#c05000', '#ffffff', `600 ${FONT.slice(4)}`);
    haloText(pen, 'P2', 10, 10, '#c05000', '#ffffff', FONT);
    expect(sprites).toHaveLength(1 + 5);
    expect(new Set(pen.copies.map((c) => c.image)).size).toBe(5);
  });

  it('stay text for every other pen: the SVG export and print get real words', () => {
    const svg = new SvgPen(200, 100);
    haloText(svg, 'P2', 100, 50, '#c05000', '#ffffff', FONT);
    expect(svg.toString().match(/>P2</g)).toHaveLength(9);
    const plain = new RecordingPen();
    haloText(plain, 'P2', 100, 50, '#c05000', '#ffffff', FONT);
    expect(plain.calls('fillText')).toHaveLength(9);
  });

  it('fall back to text when the screen has no bitmaps to give', () => {
    const pen = new ScreenRecorder();
    stampLabels(pen as unknown as StampScreen, () => null);
    haloText(pen, 'P2', 100, 50, '#c05000', '#ffffff', FONT);
    expect(pen.copies).toEqual([]);
    expect(pen.calls('fillText')).toHaveLength(9);
  });

  it('copy the 3D views’ point names too, each with its halo, where other pens get text', () => {
    const frame = spaceFrame('orbit', defaultOrbitCamera(400, 300), LIGHT_THEME);
    const labels = [
      { text: 'P1', color: '#c05000', x: 100, y: 100 },
      { text: 'Q(0.3)', color: '#2060c0', x: 200, y: 150, font: `600 13px sans-serif` },
    ];
    const { pen, sprites } = screen();
    drawLabels(pen, frame, labels);
    expect(pen.calls('fillText')).toEqual([]);
    expect(pen.copies).toHaveLength(2);
    // The measurer, then a bitmap a name: its nine texts, the halo in the background colour.
    const texts = sprites.slice(1).map((b) => b.calls('fillText'));
    expect(texts.map((t) => [t.length, t[8]!.args[0], t[8]!.style.fillStyle])).toEqual([
      [9, 'P1', '#c05000'],
      [9, 'Q(0.3)', '#2060c0'],
    ]);
    expect(texts[0]![0]!.style.fillStyle).toBe(LIGHT_THEME.background);
    const exported = new RecordingPen();
    drawLabels(exported, frame, labels);
    expect(exported.calls('fillText')).toHaveLength(18);
  });
});
