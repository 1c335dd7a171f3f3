/**
 * Halo labels on a screen canvas as bitmaps (issue 20, item 3). A label with its halo is nine
 * fillText calls, each shaping and rasterising its text again, in every frame of a drag. On a
 * screen canvas each label (its text, font, colours and the pixel scale) is drawn once into an
 * OffscreenCanvas, then copied with one drawImage at a whole device pixel. Only a screen surface
 * asks for this (render/surface.ts): the SVG export, print and the PNG export draw through
 * other pens and keep real text.
 */
import type { Pen } from './pen';

/** A label as haloText draws it: the text filled in `color` over its halo. */
export interface HaloLabel {
  readonly text: string;
  readonly color: string;
  readonly halo: string;
  readonly font: string;
}

/** Draws `label` with its baseline-bottom left corner at (x, y) on `pen` (haloText's own drawing). */
export type PaintLabel = (pen: Pen, label: HaloLabel, x: number, y: number) => void;

/** What a screen context stamps its labels with. */
export interface LabelStamp {
  /** Copies the label's bitmap to (x, y); false when it cannot, and the caller draws text. */
  stamp(label: HaloLabel, x: number, y: number, paint: PaintLabel): boolean;
}

/** The part of a screen's context a stamp uses. */
export type StampScreen = Pick<CanvasRenderingContext2D, 'getTransform' | 'drawImage'>;

/** A bitmap's 2D context: a Pen that also measures. */
export type SpriteContext = Pen &
  Pick<CanvasRenderingContext2D, 'measureText' | 'setTransform' | 'canvas'>;

/** Makes a bitmap of w × h device px (an OffscreenCanvas in the page). */
export type MakeSprite = (w: number, h: number) => SpriteContext | null;

/** Room around the text for the halo's 1.5 px and a pixel of antialiasing, each side (CSS px). */
const PAD = 3;
/** Labels kept, the least recently drawn dropped first: the names, Q(t) as t moves, the plots'. */
const KEEP = 128;

interface Sprite {
  readonly image: CanvasImageSource;
  /** Where (x, y) falls in the bitmap, in device px. */
  readonly ox: number;
  readonly oy: number;
  /** The bitmap's size, in device px. */
  readonly w: number;
  readonly h: number;
}

const stamps = new WeakMap<object, LabelStamp>();

/** The stamp a pen draws its labels with, if it is a screen's context that has one. */
export function labelStampOf(pen: Pen): LabelStamp | undefined {
  return stamps.get(pen);
}

const offscreenSprite: MakeSprite = (w, h) =>
  typeof OffscreenCanvas === 'undefined'
    ? null
    : (new OffscreenCanvas(w, h).getContext('2d') as unknown as SpriteContext | null);

/** Gives a screen's context its label stamp (`make`: where bitmaps come from, for tests). */
export function stampLabels(screen: StampScreen, make: MakeSprite = offscreenSprite): void {
  stamps.set(screen, createLabelStamp(screen, make));
}

function createLabelStamp(screen: StampScreen, make: MakeSprite): LabelStamp {
  const sprites = new Map<string, Sprite>();
  let measurer: SpriteContext | null | undefined;

  function drawSprite(label: HaloLabel, scale: number, paint: PaintLabel): Sprite | undefined {
    measurer ??= make(1, 1);
    if (!measurer) return undefined;
    measurer.font = label.font;
    measurer.textAlign = 'left';
    measurer.textBaseline = 'bottom';
    const m = measurer.measureText(label.text);
    const ox = Math.ceil((m.actualBoundingBoxLeft + PAD) * scale);
    const oy = Math.ceil((m.actualBoundingBoxAscent + PAD) * scale);
    const w = ox + Math.ceil((m.actualBoundingBoxRight + PAD) * scale);
    const h = oy + Math.ceil((m.actualBoundingBoxDescent + PAD) * scale);
    if (!(w > 0 && h > 0)) return undefined;
    const g = make(w, h);
    if (!g) return undefined;
    g.setTransform(scale, 0, 0, scale, 0, 0);
    paint(g, label, ox / scale, oy / scale);
    return { image: g.canvas as CanvasImageSource, ox, oy, w, h };
  }

  return {
    stamp(label, x, y, paint) {
      const t = screen.getTransform();
      // CSS px at a pixel ratio, as a surface draws; anything else draws text.
      if (t.b !== 0 || t.c !== 0 || t.a !== t.d || !(t.a > 0)) return false;
      const scale = t.a;
      const key = `${scale} ${label.font}|${label.color}|${label.halo}|${label.text}`;
      let sprite = sprites.get(key);
      if (sprite) sprites.delete(key);
      else sprite = drawSprite(label, scale, paint);
      if (!sprite) return false;
      sprites.set(key, sprite);
      if (sprites.size > KEEP) sprites.delete(sprites.keys().next().value!);
      // At a whole device pixel, so the copy is not resampled (the text moves by < ½ px).
      const left = Math.round(x * scale + t.e) - sprite.ox;
      const top = Math.round(y * scale + t.f) - sprite.oy;
      screen.drawImage(
        sprite.image,
        (left - t.e) / scale,
        (top - t.f) / scale,
        sprite.w / scale,
        sprite.h / scale,
      );
      return true;
    },
  };
}
