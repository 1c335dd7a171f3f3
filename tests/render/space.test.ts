/** Drawing in space through a Pen (src/render/space.ts), recorded: what lands where, in what order. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../../src/math';
import type { OrbitCamera } from '../../src/render/camera3d';
import {
  NEAR_FRACTION,
  clipSegment,
  defaultOrbitCamera,
  draughtsmanView,
  project,
  viewBasis,
} from '../../src/render/camera3d';
import { worldToScreen } from '../../src/render/camera';
import { LIGHT_THEME } from '../../src/render/palette';
import {
  drawDropLines,
  drawInDepthOrder,
  drawLabels,
  drawSpaceBackdrop,
  glyphItem,
  groundFor,
  markItem,
  planeCameraOf,
  spaceFrame,
  strokePolyline3,
} from '../../src/render/space';
import type { SpaceLabel } from '../../src/render/space';
import { drawSpaceCurve, spaceCurveMarks } from '../../src/render/spaceCurve';
import { RecordingPen } from './spaceRecorder';

const th = LIGHT_THEME;
const coordinate = fc.double({ min: -50, max: 50, noNaN: true });
const point: fc.Arbitrary<Vec3> = fc.tuple(coordinate, coordinate, coordinate);
const near = (a: readonly number[], b: readonly number[], eps = 1e-6) =>
  a.every((v, i) => Math.abs(v - b[i]!) <= eps * Math.max(1, Math.abs(v)));

/** Where a clipped end is drawn: on the near plane, projected (not the placeholder of a hidden point). */
function seen(cam: OrbitCamera, p: Vec3, cut: readonly [Vec3, Vec3]): [number, number] {
  const other = p === cut[0] ? cut[1] : cut[0];
  const q: Vec3 = [0, 1, 2].map((i) => p[i]! + 1e-12 * (other[i]! - p[i]!)) as unknown as Vec3;
  const at = project(cam, project(cam, p).visible ? p : q);
  return [at.x, at.y];
}

const orbit = (over: Partial<OrbitCamera> = {}): OrbitCamera => ({
  ...defaultOrbitCamera(600, 400),
  ...over,
});

describe('a draughtsman view is the plane’s picture of its two coordinates', () => {
  it('planeCameraOf maps every point where the 3D camera projects it', () => {
    fc.assert(
      fc.property(point, point, fc.double({ min: 2, max: 200, noNaN: true }), (p, target, d) => {
        for (const view of ['top', 'front', 'side'] as const) {
          const cam = { ...draughtsmanView(orbit({ target, distance: d }), view) };
          const axes = { top: [0, 1], front: [0, 2], side: [1, 2] }[view];
          const flat = worldToScreen(planeCameraOf(cam, view), p[axes[0]!]!, p[axes[1]!]!);
          const seen = project(cam, p);
          expect(near(flat, [seen.x, seen.y], 1e-9)).toBe(true);
        }
      }),
      { numRuns: 300 },
    );
  });
});

describe('the ground under a figure', () => {
  it('holds the points’ box seen from above and the origin, on lines of a round step', () => {
    fc.assert(
      fc.property(fc.array(point, { minLength: 1, maxLength: 12 }), (points) => {
        const g = groundFor(points);
        const mantissa = g.step / 10 ** Math.floor(Math.log10(g.step) + 1e-12);
        expect([1, 2, 5, 10].some((m) => Math.abs(mantissa - m) < 1e-9)).toBe(true);
        for (const p of [...points, [0, 0, 0] as Vec3]) {
          expect(p[0]).toBeGreaterThan(g.x0);
          expect(p[0]).toBeLessThan(g.x1);
          expect(p[1]).toBeGreaterThan(g.y0);
          expect(p[1]).toBeLessThan(g.y1);
          expect(p[2]).toBeLessThan(g.top);
        }
        for (const v of [g.x0, g.x1, g.y0, g.y1, g.top])
          expect(Math.abs(v / g.step - Math.round(v / g.step))).toBeLessThan(1e-9);
      }),
    );
  });

  it('draws only the parts of its lines in front of the near plane, cut where they cross it', () => {
    // An eye half a unit above the ground, inside the grid, looking level: lines pass behind it.
    const cam = orbit({ target: [0, 5, 0.5], yaw: 0.3, pitch: 0, distance: 5 });
    const frame = spaceFrame('orbit', cam, th);
    const g = groundFor([
      [-10, -10, 0],
      [10, 10, 3],
    ]);
    const pen = new RecordingPen();
    drawSpaceBackdrop(pen, frame, g);
    const lines = pen.marks.find((m) => m.kind === 'stroke' && m.style === th.gridMajor)!;
    // What the ground's lines must be: each clipped by the camera, then projected.
    const expected: [number, number][][] = [];
    for (let x = g.x0; x <= g.x1 + 1e-9; x += g.step) {
      if (Math.abs(x) < g.step / 2) continue;
      const cut = clipSegment(cam, [x, g.y0, 0], [x, g.y1, 0]);
      if (cut) expected.push(cut.map((p) => seen(cam, p, cut)));
    }
    for (let y = g.y0; y <= g.y1 + 1e-9; y += g.step) {
      if (Math.abs(y) < g.step / 2) continue;
      const cut = clipSegment(cam, [g.x0, y, 0], [g.x1, y, 0]);
      if (cut) expected.push(cut.map((p) => seen(cam, p, cut)));
    }
    const total = Math.round((g.x1 - g.x0) / g.step) + Math.round((g.y1 - g.y0) / g.step);
    // Some lines lie wholly behind the eye; those that cross the near plane were cut.
    expect(expected.length).toBeLessThan(total);
    expect(lines.paths).toHaveLength(expected.length);
    // To the hair (10⁻⁹ of the segment) a cut end is moved by to stay in front of the plane:
    // there a point projects thousands of px out, so the match is relative.
    lines.paths.forEach((seg, i) => {
      expect(seg.flat().every(Number.isFinite)).toBe(true);
      expect(near(seg.flat(), expected[i]!.flat(), 1e-5)).toBe(true);
    });
    // Every endpoint drawn is at least the near distance in front of the eye.
    const { eye, forward } = viewBasis(cam);
    const nearDepth = NEAR_FRACTION * cam.distance;
    for (let x = g.x0; x <= g.x1 + 1e-9; x += g.step) {
      const cut = clipSegment(cam, [x, g.y0, 0], [x, g.y1, 0]);
      for (const p of cut ?? []) {
        const depth = [0, 1, 2].reduce((s, i) => s + (p[i]! - eye[i]!) * forward[i]!, 0);
        expect(depth).toBeGreaterThanOrEqual(nearDepth * (1 - 1e-12));
      }
    }
  });

  it('names the axes x, y, z in the 3D view and the view’s own two in a draughtsman’s', () => {
    const g = groundFor([[3, 3, 3]]);
    const texts = (kind: 'orbit' | 'front', cam: OrbitCamera) => {
      const pen = new RecordingPen();
      drawSpaceBackdrop(pen, spaceFrame(kind, cam, th), g);
      return pen.marks.filter((m) => m.kind === 'text').map((m) => m.text);
    };
    const inSpace = texts('orbit', orbit({ distance: 30 }));
    for (const name of ['x', 'y', 'z']) expect(inSpace).toContain(name);
    const front = texts('front', draughtsmanView(orbit({ distance: 30 }), 'front'));
    expect(front).toContain('x');
    expect(front).toContain('z');
    expect(front).not.toContain('y');
  });
});

describe('depth order and drop lines', () => {
  it('draws the nearer marks over the farther, leaving out what is behind the eye', () => {
    fc.assert(
      fc.property(fc.array(point, { minLength: 2, maxLength: 8 }), (points) => {
        const cam = orbit({ distance: 40 });
        const frame = spaceFrame('orbit', cam, th);
        const order = drawInDepthOrder(
          new RecordingPen(),
          frame,
          points.map((position) => ({ position, draw: () => undefined })),
        );
        const depths = order.map((i) => project(cam, points[i]!).depth);
        for (let k = 1; k < depths.length; k++)
          expect(depths[k]!).toBeLessThanOrEqual(depths[k - 1]!);
        const visible = points.filter((p) => project(cam, p).visible).length;
        expect(order).toHaveLength(visible);
      }),
    );
  });

  it('paints a handle nearer the viewer after (over) one behind it at the same pixel', () => {
    // Seen from above, (1, 1, 1) hides behind (1, 1, 4): the higher one is drawn last.
    const cam = draughtsmanView(orbit({ distance: 30 }), 'top');
    const frame = spaceFrame('top', cam, th);
    const pen = new RecordingPen();
    const labels: SpaceLabel[] = [];
    drawInDepthOrder(
      pen,
      frame,
      [
        markItem(frame, { position: [1, 1, 4], label: 'high', color: '#ff0000' }),
        markItem(frame, { position: [1, 1, 1], label: 'low', color: '#0000ff' }),
      ],
      labels,
    );
    drawLabels(pen, frame, labels);
    const discs = pen.marks.filter((m) => m.kind === 'fill').map((m) => m.style);
    expect(discs.indexOf('#0000ff')).toBeLessThan(discs.lastIndexOf('#ff0000'));
    const names = pen.marks.filter((m) => m.kind === 'text' && m.style === '#ff0000');
    expect(names.map((m) => m.text)).toContain('high');
    // The names are written over every mark: after the last disc.
    const lastDisc = pen.marks.map((m) => m.kind).lastIndexOf('fill');
    expect(pen.marks.findIndex((m) => m.kind === 'text')).toBeGreaterThan(lastDisc);
  });

  it('drops a dashed line from each point to the ground, and none in the top view', () => {
    const cam = orbit({ distance: 30 });
    const frame = spaceFrame('orbit', cam, th);
    const points = [
      { position: [1, 2, 3] as Vec3, color: '#111111' },
      { position: [-2, 0, -1.5] as Vec3, color: '#222222' },
      { position: [4, 4, 0] as Vec3, color: '#333333' },
    ];
    const pen = new RecordingPen();
    drawDropLines(pen, frame, points);
    const lines = pen.marks.filter((m) => m.kind === 'stroke' && m.dash.length > 0);
    // The point on the ground drops nothing.
    expect(lines).toHaveLength(2);
    lines.forEach((m, i) => {
      const p = points[i]!.position;
      const a = project(cam, p);
      const b = project(cam, [p[0], p[1], 0]);
      expect(m.style).toBe(points[i]!.color);
      expect(near(m.paths[0]!.flat(), [a.x, a.y, b.x, b.y], 1e-9)).toBe(true);
    });
    const top = new RecordingPen();
    drawDropLines(top, spaceFrame('top', draughtsmanView(cam, 'top'), th), points);
    expect(top.marks).toHaveLength(0);
  });

  it('strokes the lines of one colour as one dashed path and their rings as one more', () => {
    const cam = orbit({ distance: 30 });
    const frame = spaceFrame('front', draughtsmanView(cam, 'front'), th);
    const points = [
      { position: [1, 2, 3] as Vec3, color: '#111111' },
      { position: [-2, 0, -1.5] as Vec3, color: '#222222' },
      { position: [3, 1, 2] as Vec3, color: '#111111' },
      { position: [0, 4, 1] as Vec3, color: '#222222' },
    ];
    const pen = new RecordingPen();
    drawDropLines(pen, frame, points);
    const strokes = pen.marks.filter((m) => m.kind === 'stroke');
    expect(strokes.map((m) => [m.style, m.dash.length > 0])).toEqual([
      ['#111111', true],
      ['#111111', false],
      ['#222222', true],
      ['#222222', false],
    ]);
    const [lines, rings] = [strokes[0]!, strokes[1]!];
    const feet = [points[0]!, points[2]!].map(({ position: p }) => {
      const foot = frame.project([p[0], p[1], 0]);
      return [foot.x, foot.y];
    });
    expect(lines.paths.map((path) => path[1])).toEqual(feet);
    // Each ring: a move to its start on the circle, then the arc (recorded by its centre).
    expect(rings.paths.filter((_, i) => i % 2 === 1).map((path) => path[0])).toEqual(feet);
    expect(pen.depth).toBe(0);
  });

  it('cuts a polyline that runs behind the eye at the near plane', () => {
    const cam = orbit({ target: [0, 0, 0], yaw: 0, pitch: 0, distance: 10 });
    const frame = spaceFrame('orbit', cam, th);
    // From in front of the target to behind the eye, along y (the view's depth).
    const xyz = new Float64Array([1, 5, 0, 1, -5, 0, 1, -20, 0, 1, -30, 0]);
    const pen = new RecordingPen();
    strokePolyline3(pen, frame, xyz, 4);
    const drawn = pen.marks[0]!.paths.flat();
    expect(drawn.flat().every(Number.isFinite)).toBe(true);
    const { eye, forward } = viewBasis(cam);
    const cut = clipSegment(cam, [1, -5, 0], [1, -20, 0])!;
    const end = seen(cam, cut[1], cut);
    // Three pieces enter, the last whole segment is behind: the drawing ends at the cut.
    expect(near(drawn.at(-1)!, end, 1e-5)).toBe(true);
    const depth = (p: Vec3) => [0, 1, 2].reduce((s, i) => s + (p[i]! - eye[i]!) * forward[i]!, 0);
    expect(depth(cut[1])).toBeCloseTo(NEAR_FRACTION * cam.distance, 9);
  });

  it('points a glyph’s nose along its forward direction on the screen', () => {
    const cam = orbit({ distance: 20 });
    const frame = spaceFrame('orbit', cam, th);
    const pen = new RecordingPen();
    const at: Vec3 = [0, 0, 2];
    const item = glyphItem(
      frame,
      at,
      { forward: [1, 0, 0], right: [0, -1, 0], top: [0, 0, 1] },
      '#00aa00',
      40,
    );
    item.draw(pen, project(cam, at));
    const body = pen.marks.find((m) => m.kind === 'fill' && m.style === '#00aa00')!;
    const [nose] = body.paths[0]!;
    const ahead = project(cam, [1, 0, 2]);
    const centre = project(cam, at);
    // The nose lies from the centre towards where +x goes on the screen.
    const dir = [ahead.x - centre.x, ahead.y - centre.y];
    const toNose = [nose![0] - centre.x, nose![1] - centre.y];
    expect(dir[0]! * toNose[0]! + dir[1]! * toNose[1]!).toBeGreaterThan(0);
    // 40 px long: the nose 0.6 of it ahead of the centre.
    expect(Math.hypot(toNose[0]!, toNose[1]!)).toBeGreaterThan(10);
    expect(Math.hypot(toNose[0]!, toNose[1]!)).toBeLessThan(30);
  });
});

describe('one curve in space', () => {
  const samples = new Float64Array([0, 0, 1, 1, 1, 2, 2, 0, 3]);
  it('draws the polygon dashed, the shadow on the ground in the 3D view only, and Q(t) as a mark', () => {
    const cam = orbit({ distance: 20 });
    const picture = {
      polygon: [
        [0, 0, 1],
        [1, 1, 2],
        [2, 0, 3],
      ] as Vec3[],
      samples,
      point: [1, 1, 2] as Vec3,
      pointLabel: 'Q(0.5)',
    };
    const pen = new RecordingPen();
    drawSpaceCurve(pen, spaceFrame('orbit', cam, th), picture);
    const strokes = pen.marks.filter((m) => m.kind === 'stroke');
    const shadow = strokes[0]!;
    const onGround = [0, 1, 2].map((i) => project(cam, [samples[3 * i]!, samples[3 * i + 1]!, 0]));
    expect(
      near(
        shadow.paths[0]!.flat(),
        onGround.flatMap((p) => [p.x, p.y]),
        1e-9,
      ),
    ).toBe(true);
    expect(strokes.some((m) => m.dash.length > 0 && m.style === th.polygon)).toBe(true);
    expect(strokes.some((m) => m.style === th.curve)).toBe(true);
    const side = new RecordingPen();
    drawSpaceCurve(side, spaceFrame('side', draughtsmanView(cam, 'side'), th), picture);
    expect(side.marks.filter((m) => m.kind === 'stroke')).toHaveLength(strokes.length - 1);
    const marks = spaceCurveMarks(spaceFrame('orbit', cam, th), picture);
    expect(marks).toHaveLength(1);
    expect(marks[0]!.position).toEqual([1, 1, 2]);
  });
});
