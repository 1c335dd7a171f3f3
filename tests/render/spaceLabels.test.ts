/**
 * The 3D view's words stay readable: the ground's numbers and axis names lie wholly inside the
 * view in every view and type size, and points' names do not cover each other, a point, or the
 * view's own words.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../../src/math';
import type { DraughtsmanView, OrbitCamera } from '../../src/render/camera3d';
import { defaultOrbitCamera, draughtsmanView, fitOrbitCamera } from '../../src/render/camera3d';
import type { Box } from '../../src/render/labelPlacement';
import { overlaps, placeLabels } from '../../src/render/labelPlacement';
import type { Theme } from '../../src/render/palette';
import { DARK_THEME, LIGHT_THEME, projectorTheme } from '../../src/render/palette';
import type { SpaceLabel } from '../../src/render/space';
import {
  drawInDepthOrder,
  drawLabels,
  drawSpaceBackdrop,
  groundFor,
  labelObstacles,
  markItem,
  movingPointItem,
  spaceFrame,
  VIEW_AXIS_NAMES,
  viewNameBox,
} from '../../src/render/space';
import type { Text } from './recordingPen';
import { recordingPen } from './recordingPen';

/** The lab's 3D default (scenes/lab): a Bezier curve with P1 at the origin. */
const LAB: Vec3[] = [
  [0, 0, 0],
  [0, 3, 3],
  [4, 2, 5],
  [6, 0, 2],
];

const sizeOf = (font: string) => Number(/(\d+(?:\.\d+)?)px/.exec(font)![1]);

/** A written text's box, from its place, alignment and baseline; 0.6 em a character (spaceFrame's measure). */
function textBox(t: Text): Box {
  const size = sizeOf(t.style.font);
  const w = t.text.length * size * 0.6;
  const align = t.style.textAlign;
  const x = align === 'center' ? t.x - w / 2 : align === 'right' || align === 'end' ? t.x - w : t.x;
  const base = t.style.textBaseline;
  const y = base === 'top' ? t.y : base === 'middle' ? t.y - size / 2 : t.y - size;
  return { x, y, w, h: size };
}

const inside = (b: Box, cam: OrbitCamera) =>
  b.x >= -0.01 && b.y >= -0.01 && b.x + b.w <= cam.width + 0.01 && b.y + b.h <= cam.height + 0.01;

/** Every text the backdrop writes in view `kind` seen by `cam`, with its box. */
function backdropTexts(
  kind: 'orbit' | DraughtsmanView,
  cam: OrbitCamera,
  th: Theme,
  viewName?: string,
) {
  const pen = recordingPen();
  const frame = spaceFrame(kind, cam, th);
  drawSpaceBackdrop(pen, frame, groundFor(LAB), viewName);
  // The ink of the words, not their halos (copies in the background colour).
  const ink = pen.texts.filter((t) => t.style.fillStyle !== th.background);
  return ink.map((t) => ({ text: t.text, box: textBox(t) }));
}

const themes: [string, Theme][] = [
  ['light', LIGHT_THEME],
  ['dark', DARK_THEME],
  ['projector', projectorTheme(LIGHT_THEME)],
];

describe('the ground’s numbers and axis names', () => {
  it('lie wholly inside the view where the lab’s fitted camera used to cut the bottom ones', () => {
    // The lab at dim=3 on a desktop: its 3D view 730 × 320 px, fitted as the view fits it.
    for (const [, th] of themes) {
      const cam = fitOrbitCamera(
        { ...defaultOrbitCamera(730, 320), width: 730, height: 320 },
        LAB,
        36,
      );
      const texts = backdropTexts('orbit', cam, th);
      expect(texts.length).toBeGreaterThan(8);
      for (const t of texts)
        expect(inside(t.box, cam), `${t.text} ${JSON.stringify(t.box)}`).toBe(true);
    }
  });

  it('lie wholly inside the view for any camera, projection, view and type size', () => {
    const views = ['orbit', 'top', 'front', 'side'] as const;
    fc.assert(
      fc.property(
        fc.constantFrom(...views),
        fc.constantFrom(...themes),
        fc.record({
          yaw: fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
          pitch: fc.double({ min: 0.05, max: 1.4, noNaN: true }),
          distance: fc.double({ min: 6, max: 60, noNaN: true }),
          width: fc.integer({ min: 160, max: 1400 }),
          height: fc.integer({ min: 140, max: 900 }),
          projection: fc.constantFrom('perspective', 'orthographic'),
          tx: fc.double({ min: -6, max: 10, noNaN: true }),
          ty: fc.double({ min: -6, max: 10, noNaN: true }),
        }),
        (kind, [, th], c) => {
          const base: OrbitCamera = {
            ...defaultOrbitCamera(c.width, c.height),
            yaw: c.yaw,
            pitch: c.pitch,
            distance: c.distance,
            projection: c.projection as OrbitCamera['projection'],
            target: [c.tx, c.ty, 1],
          };
          const cam = kind === 'orbit' ? base : draughtsmanView(base, kind);
          for (const t of backdropTexts(kind, cam, th))
            expect(inside(t.box, cam), `${kind} ${t.text} ${JSON.stringify(t.box)}`).toBe(true);
        },
      ),
      { numRuns: 600 },
    );
  });
});

describe('a draughtsman’s view’s name in its corner', () => {
  const NAMES = { top: 'Top (x, y)', front: 'Front (x, z)', side: 'Side (y, z)' } as const;
  const kinds = ['top', 'front', 'side'] as const;
  /** The phone's (390 × 844) four views, 186 × 176 px each: the lab's points fitted in each. */
  const phone = (kind: DraughtsmanView): OrbitCamera =>
    draughtsmanView(
      fitOrbitCamera(
        draughtsmanView({ ...defaultOrbitCamera(186, 176), width: 186, height: 176 }, kind),
        LAB,
        36,
      ),
      kind,
    );

  it('keeps off the grid’s axis names and numbers on a phone, where “y” and “z” sat under it', () => {
    for (const kind of kinds)
      for (const [, th] of themes) {
        const cam = phone(kind);
        const title = viewNameBox(spaceFrame(kind, cam, th), NAMES[kind]);
        const texts = backdropTexts(kind, cam, th, NAMES[kind]);
        // The case: the vertical axis runs up under the name.
        const [, up] = VIEW_AXIS_NAMES[kind];
        const name = texts.find((t) => t.text === up)!;
        expect(name, `${kind}: its ${up}`).toBeDefined();
        expect(name.box.x, `${kind}: ${up} under the name`).toBeLessThan(title.x + title.w);
        for (const t of texts)
          expect(overlaps(t.box, title), `${kind} ${t.text} ${JSON.stringify(t.box)}`).toBe(false);
        // Still at the top of its axis, just below the name, inside the view.
        expect(name.box.y).toBeGreaterThanOrEqual(title.y + title.h);
        expect(name.box.y).toBeLessThan(title.y + title.h + 12);
      }
  });

  it('keeps off them for any camera and type size, and the points’ names keep off all three', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(...kinds),
        fc.constantFrom(...themes),
        fc.record({
          distance: fc.double({ min: 6, max: 60, noNaN: true }),
          width: fc.integer({ min: 160, max: 700 }),
          height: fc.integer({ min: 140, max: 500 }),
          tx: fc.double({ min: -6, max: 10, noNaN: true }),
          ty: fc.double({ min: -6, max: 10, noNaN: true }),
          tz: fc.double({ min: -6, max: 10, noNaN: true }),
        }),
        (kind, [, th], c) => {
          const cam = draughtsmanView(
            {
              ...defaultOrbitCamera(c.width, c.height),
              distance: c.distance,
              target: [c.tx, c.ty, c.tz],
            },
            kind,
          );
          const frame = spaceFrame(kind, cam, th);
          const title = viewNameBox(frame, NAMES[kind]);
          for (const t of backdropTexts(kind, cam, th, NAMES[kind]))
            expect(overlaps(t.box, title), `${kind} ${t.text} ${JSON.stringify(t.box)}`).toBe(
              false,
            );
          // What points' names keep off is where the names are drawn.
          const drawn = backdropTexts(kind, cam, th, NAMES[kind]).filter((t) =>
            VIEW_AXIS_NAMES[kind].includes(t.text),
          );
          const hard = labelObstacles(frame, groundFor(LAB), [], NAMES[kind]).hard;
          for (const t of drawn)
            expect(
              hard.some((b) => Math.abs(b.y - t.box.y) < 2 && Math.abs(b.x - t.box.x) < 16),
            ).toBe(true);
        },
      ),
      { numRuns: 400 },
    );
  });
});

/** The lab in 3D after a switch to Catmull-Rom: P1 and P4 far below the ground, the rest crowded. */
const CATMULL: Vec3[] = [
  [-12, -9, -15],
  [0, 0, 0],
  [0.5, 0.4, 0.6],
  [14, 9, -18],
];

/** Paints the handles, Q(t) and their names as the 3D view does; returns the names' boxes. */
function paintNames(cam: OrbitCamera, th: Theme, points: readonly Vec3[], q: Vec3) {
  const frame = spaceFrame('orbit', cam, th);
  const ground = groundFor(points);
  const pen = recordingPen();
  const items = points.map((position, i) =>
    markItem(frame, { position, label: `P${i + 1}`, color: th.geometry[i]! }),
  );
  const labels: SpaceLabel[] = [];
  drawInDepthOrder(pen, frame, [...items, movingPointItem(frame, q, 'Q(0.3)')], labels);
  const before = pen.texts.length;
  drawLabels(pen, frame, labels, labelObstacles(frame, ground, labels));
  const written = pen.texts.slice(before).filter((t) => t.style.fillStyle !== th.background);
  return {
    names: written.map((t) => ({ text: t.text, box: textBox(t) })),
    words: labelObstacles(frame, ground, []).hard,
    points: labels.map((l) => [l.x, l.y] as const),
  };
}

describe('points’ names in the 3D view', () => {
  it('do not overlap each other, the axis names or another point in a crowded view', () => {
    // 1100 × 800 projected: the 3D view about 600 × 230 px; the fit frames P1 and P4 far below.
    const th = projectorTheme(LIGHT_THEME);
    const fitted = fitOrbitCamera(
      { ...defaultOrbitCamera(600, 230), width: 600, height: 230 },
      [...CATMULL, ...CATMULL.map((p): Vec3 => [p[0], p[1], 0])],
      36,
    );
    const { names, words, points } = paintNames(fitted, th, CATMULL, [0.3, 0.2, 0.35]);
    expect(names.map((n) => n.text).sort()).toEqual(['P1', 'P2', 'P3', 'P4', 'Q(0.3)']);
    for (const [i, a] of names.entries()) {
      expect(inside(a.box, fitted), a.text).toBe(true);
      for (const b of names.slice(i + 1))
        expect(overlaps(a.box, b.box), `${a.text} over ${b.text}`).toBe(false);
      for (const w of words) expect(overlaps(a.box, w), `${a.text} over an axis name`).toBe(false);
      const r = 7 * Math.sqrt(th.strokeScale);
      for (const [x, y] of points) {
        const disc = { x: x - r, y: y - r, w: 2 * r, h: 2 * r };
        expect(overlaps(a.box, disc), `${a.text} over the point at ${x}, ${y}`).toBe(false);
      }
    }
  });

  it('keep the first spot, up and to the right, when nothing is in the way', () => {
    const spots = placeLabels(
      [
        { at: [100, 100], w: 20, h: 14, offset: { dx: 10, dy: 6 } },
        { at: [300, 100], w: 20, h: 14, offset: { dx: 10, dy: 6 } },
      ],
      { width: 400, height: 300 },
      { hard: [] },
    );
    expect(spots.map((s) => [s.x, s.y])).toEqual([
      [110, 94],
      [310, 94],
    ]);
  });

  it('move aside for a name placed before them, and for a number only when there is room', () => {
    const offset = { dx: 10, dy: 6 };
    const [a, b] = placeLabels(
      [
        { at: [100, 100], w: 30, h: 14, offset },
        { at: [104, 100], w: 30, h: 14, offset },
      ],
      { width: 400, height: 300 },
      { hard: [] },
    );
    expect(overlaps(a!.box, b!.box)).toBe(false);
    // A number under every spot: the name goes over it rather than over a name.
    const everywhere = { x: 0, y: 0, w: 400, h: 300 };
    const [c] = placeLabels(
      [{ at: [100, 100], w: 30, h: 14, offset }],
      { width: 400, height: 300 },
      {
        hard: [],
        soft: [everywhere],
      },
    );
    expect([c!.x, c!.y]).toEqual([110, 94]);
  });
});

describe('the font of the points’ names', () => {
  it('is left set after them, so a canvas that writes them every frame keeps it', () => {
    const th = LIGHT_THEME;
    const frame = spaceFrame('orbit', defaultOrbitCamera(400, 300), th);
    const pen = recordingPen();
    const labels: SpaceLabel[] = [
      { text: 'P1', color: th.geometry[0]!, x: 100, y: 100 },
      { text: 'Q(0.3)', color: th.point, x: 200, y: 150, font: `600 ${th.fontSize + 1}px x` },
    ];
    drawLabels(pen, frame, labels);
    // Each name in its own font; the first one's stays on the pen, nothing else does.
    expect(pen.label('P1')!.style.font).toBe(`700 ${th.fontSize + 2}px ${th.fontFamily}`);
    expect(pen.label('Q(0.3)')!.style.font).toBe(`600 ${th.fontSize + 1}px x`);
    expect(pen.font).toBe(`700 ${th.fontSize + 2}px ${th.fontFamily}`);
    expect(pen.textBaseline).not.toBe('bottom');
  });
});
