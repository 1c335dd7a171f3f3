/**
 * What a 3D view keeps as bitmaps while a point is dragged (spaceViewPaint.ts): its ground and
 * its name are drawn once and copied on every frame after, drawn again when the camera or the
 * theme changes, never because a handle moved; the points' names are written on every frame.
 */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import type { Vec3 } from '../../src/math';
import type { OrbitCamera } from '../../src/render/camera3d';
import { defaultOrbitCamera, draughtsmanView } from '../../src/render/camera3d';
import type { Theme } from '../../src/render/palette';
import { LIGHT_THEME, projectorTheme } from '../../src/render/palette';
import { createBackdropCache } from '../../src/ui/parts/backdropCache';
import type { SpaceHandle, Stage } from '../../src/ui/parts/spaceStage';
import type { PainterContext } from '../../src/ui/parts/spaceViewPaint';
import { createSpacePainter } from '../../src/ui/parts/spaceViewPaint';
import { RecordingPen } from '../render/recordingPen';

/** An OffscreenCanvas whose context records what is drawn into it, and how it is placed. */
class FakeOffscreen {
  static made: FakeOffscreen[] = [];
  readonly context = Object.assign(new RecordingPen(), {
    transforms: [] as number[][],
    setTransform(...m: number[]) {
      this.transforms.push(m);
    },
    clearRect: () => undefined,
  });
  constructor(
    public width: number,
    public height: number,
  ) {
    FakeOffscreen.made.push(this);
  }
  getContext() {
    return this.context;
  }
}

/** The view's canvas: a recording pen that also takes a blit, with where it went. */
function screen(width: number, height: number) {
  const pen = new RecordingPen();
  const blits: { image: unknown; x: number; y: number }[] = [];
  Object.assign(pen, {
    canvas: { width, height },
    setTransform: () => undefined,
    drawImage: (image: unknown, x: number, y: number) => blits.push({ image, x, y }),
  });
  return { pen, ctx: pen as unknown as CanvasRenderingContext2D, blits };
}

const NAME = 'Top (x, y)';

describe('the 3D view’s painter', () => {
  let theme: Theme;
  let handles: SpaceHandle[];
  const stage = (): Stage =>
    ({
      id: 'top',
      surface: { dpr: 2 },
      backdrop: createBackdropCache(),
      nameStamp: createBackdropCache(),
    }) as unknown as Stage;
  const painter = () =>
    createSpacePainter({
      options: {
        label: 'Test',
        handles: () => handles,
        moveHandle: () => undefined,
        draw: () => undefined,
        fitPoints: () => [
          [-2, -2, 0],
          [2, 2, 1],
        ],
        describe: () => '',
        announce: () => '',
      },
      theme: { current: () => theme, projector: () => false, onChange: () => () => undefined },
      holding: () => true,
      emphasis: () => () => 'none',
      threeViews: () => true,
      createButton: () => ({}) as HTMLButtonElement,
    } as PainterContext);
  const at = (p: Vec3): SpaceHandle => ({ label: 'P1', position: p, color: '#0072b2' });
  const cam = (yaw = 0): OrbitCamera => ({
    ...draughtsmanView(defaultOrbitCamera(300, 200), 'top'),
    yaw,
  });

  beforeEach(() => {
    vi.stubGlobal('OffscreenCanvas', FakeOffscreen);
    // No canvas to measure text with in Node: textWidth's estimate.
    vi.stubGlobal('document', { createElement: () => ({ getContext: () => null }) });
    FakeOffscreen.made = [];
    theme = LIGHT_THEME;
    handles = [at([1, 1, 0.5])];
  });
  afterEach(() => vi.unstubAllGlobals());

  /** One frame of view `s`: what it wrote on its canvas, and what it copied there. */
  function frame(p: ReturnType<typeof painter>, s: Stage, camera = cam()) {
    const out = screen(600, 400);
    p.paint(out.ctx, s, camera, handles, out.ctx);
    return out;
  }

  it('copies its ground and its name from bitmaps while a point moves, and writes the point’s name every frame', () => {
    const p = painter();
    const s = stage();
    // Seen once: drawn straight.
    const first = frame(p, s);
    expect(first.blits).toHaveLength(0);
    expect(first.pen.label(NAME)).toBeDefined();
    // Seen again: each drawn once into its bitmap, then copied.
    const second = frame(p, s);
    expect(FakeOffscreen.made).toHaveLength(2);
    expect(second.blits).toHaveLength(2);
    expect(second.pen.label(NAME)).toBeUndefined();
    const drawnInto = FakeOffscreen.made.map((b) => b.context.texts.length);
    // The point moves for three frames: copies only, nothing drawn into the bitmaps again.
    for (let i = 1; i <= 3; i++) {
      handles = [at([1 + i / 10, 1, 0.5])];
      const moved = frame(p, s);
      expect(moved.blits.map((b) => b.image)).toEqual(second.blits.map((b) => b.image));
      expect(moved.pen.label(NAME)).toBeUndefined();
      expect(moved.pen.label('P1'), 'the point’s name').toBeDefined();
    }
    expect(FakeOffscreen.made).toHaveLength(2);
    expect(FakeOffscreen.made.map((b) => b.context.texts.length)).toEqual(drawnInto);
  });

  it('works out its bitmaps’ keys and its own words once while a point moves', () => {
    const p = painter();
    const s = stage();
    frame(p, s);
    frame(p, s);
    const keys = vi.spyOn(JSON, 'stringify');
    for (let i = 1; i <= 3; i++) {
      handles = [at([1 + i / 10, 1, 0.5])];
      expect(frame(p, s).pen.label('P1'), 'the point’s name').toBeDefined();
    }
    expect(keys).not.toHaveBeenCalled();
    // A turn of the view: new keys (the backdrop's and the name's), once.
    frame(p, s, cam(0.3));
    expect(keys).toHaveBeenCalledTimes(2);
    keys.mockRestore();
  });

  it('draws its ground again when the camera turns, and its name again when the theme changes', () => {
    const p = painter();
    const s = stage();
    frame(p, s);
    frame(p, s);
    const [ground, name] = FakeOffscreen.made;
    const groundInk = ground!.context.marks.length;
    // The view turned: its ground is drawn straight, then into its bitmap; its name is copied.
    expect(frame(p, s, cam(0.3)).blits).toHaveLength(1);
    expect(frame(p, s, cam(0.3)).blits).toHaveLength(2);
    expect(ground!.context.marks.length).toBe(2 * groundInk);
    expect(name!.context.label(NAME)).toBeDefined();
    const nameInk = name!.context.texts.length;
    // Projector type: the name is written again (straight, then into its bitmap).
    theme = projectorTheme(LIGHT_THEME);
    const projected = frame(p, s, cam(0.3));
    expect(projected.pen.label(NAME)?.style.font).toContain(`${theme.fontSize}px`);
    frame(p, s, cam(0.3));
    expect(name!.context.texts.length).toBe(2 * nameInk);
  });

  it('keeps the name as the device pixels of its corner, drawn where it would be on screen', () => {
    const p = painter();
    const s = stage();
    frame(p, s);
    const copied = frame(p, s);
    const name = FakeOffscreen.made[1]!;
    const blit = copied.blits.find((b) => b.image === name)!;
    // A corner of whole device pixels (pixel ratio 2), not the whole canvas.
    expect(Number.isInteger(blit.x) && Number.isInteger(blit.y)).toBe(true);
    expect(name.width).toBeLessThan(300);
    expect(name.height).toBeLessThan(100);
    // Drawn at the pixel ratio, moved by the corner: each glyph lands on the pixels it would.
    expect(name.context.transforms.at(-1)).toEqual([2, 0, 0, 2, -blit.x, -blit.y]);
    const text = name.context.label(NAME)!;
    const straight = frame(painter(), stage()).pen.label(NAME)!;
    expect([text.x, text.y]).toEqual([straight.x, straight.y]);
  });
});

describe('the 3D view’s buttons', () => {
  /** A button that counts what is written to it. */
  function button() {
    const writes: string[] = [];
    return {
      writes,
      dataset: new Proxy({} as Record<string, string>, {
        set: (o, k, v: string) => (writes.push(`data-${String(k)}`), (o[k as string] = v), true),
      }),
      style: {
        setProperty: () => writes.push('--handle-color'),
        set transform(v: string) {
          writes.push(`transform ${v}`);
        },
      },
      setAttribute: (name: string) => writes.push(name),
    };
  }

  it('are left as they are for a handle given again, and only follow it on the picture', () => {
    const buttons = [button(), button()];
    let made = 0;
    const s = {
      id: 'main',
      buttons: [],
      shown: [],
      layer: { append: () => undefined },
    } as unknown as Stage;
    const p = createSpacePainter({
      createButton: () => buttons[made++],
    } as unknown as PainterContext);
    // Its name is read when the button is given it, not on every frame.
    let named = 0;
    const a: SpaceHandle = {
      label: 'P1',
      position: [1, 2, 3],
      color: '#0072b2',
      get description() {
        named++;
        return 'P1, a joint';
      },
    };
    const b: SpaceHandle = { label: 'P2', position: [4, 5, 6], color: '#0072b2' };
    const screenAt = (x: number) => [
      { x, y: 10, depth: 5, visible: true },
      { x: 50, y: 10, depth: 5, visible: true },
    ];
    p.syncButtons(s, [a, b], screenAt(10));
    expect(buttons[0]!.writes).toEqual([
      'data-handle',
      '--handle-color',
      'aria-label',
      'data-world',
      'transform translate(10px, 10px)',
    ]);
    // The view turned: a is given again and only moves on the screen; b, moved, is a new object.
    buttons.forEach((x) => (x.writes.length = 0));
    const b2 = { ...b, position: [4, 5, 7] as Vec3 };
    p.syncButtons(s, [a, b2], screenAt(12));
    expect(buttons[0]!.writes).toEqual(['transform translate(12px, 10px)']);
    expect(named).toBe(1);
    expect(buttons[1]!.writes).toEqual(['aria-label', 'data-world']);
  });
});
