/** The continuity scene's pictures: the joined path on the plane, and the derivative plots. */
import { describe, expect, it } from 'vitest';
import type { GeometryVector, Vec2 } from '../../src/math';
import { continuityAt } from '../../src/math';
import type { Camera } from '../../src/render/camera';
import { worldToScreen } from '../../src/render/camera';
import { DARK_THEME, LIGHT_THEME, projectorTheme } from '../../src/render/palette';
import type { ChainPicture } from '../../src/render/pictures/chain';
import {
  JOINT_COLOR,
  drawChain,
  drawZoomHint,
  segmentColor,
} from '../../src/render/pictures/chain';
import {
  derivativePlotsLayout,
  drawDerivativePlots,
  verdictOf,
} from '../../src/render/plots/derivativePlots';
import { ChainCurves } from '../../src/ui/scenes/continuity/chainCurves';
import { RecordingPen, hasArcAt, passesThrough } from './recordingPen';

const th = LIGHT_THEME;
const cam: Camera = { centerX: 3, centerY: 0, scale: 50, width: 400, height: 300 };
const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);

/** Two Bezier segments meeting at (3, 0) with C0 and C1 held; Q'' jumps from (0, −6) to (0, 6). */
const C1_CHAIN: GeometryVector[] = [
  [
    [0, 0],
    [1, 1],
    [2, 1],
    [3, 0],
  ],
  [
    [3, 0],
    [4, -1],
    [5, -1],
    [6, 0],
  ],
];

function curvesOf(segments: readonly GeometryVector[], basis: 'bezier' | 'hermite' = 'bezier') {
  const curves = new ChainCurves();
  curves.update(basis, segments);
  return curves;
}

function picture(segments: readonly GeometryVector[], over: Partial<ChainPicture> = {}) {
  return {
    basis: 'bezier' as const,
    segments,
    t: 0.5,
    at: { segment: 0, u: 0.5 },
    ring: undefined,
    ...over,
  };
}

function reportsOf(segments: readonly GeometryVector[]) {
  return segments
    .slice(1)
    .map((b, j) =>
      continuityAt({ basis: 'bezier', geometry: segments[j]! }, { basis: 'bezier', geometry: b }),
    );
}

describe('drawChain', () => {
  it('strokes each segment through its own ends, in alternating colours', () => {
    const pen = new RecordingPen();
    drawChain(pen, cam, th, picture(C1_CHAIN), curvesOf(C1_CHAIN));
    const first = pen.strokes(segmentColor(0, th)).find((m) => m.style.lineWidth === 3.25)!;
    const second = pen.strokes(segmentColor(1, th)).find((m) => m.style.lineWidth === 3.25)!;
    expect(first.subpaths).toHaveLength(1);
    expect(passesThrough(first, scr([0, 0]))).toBe(true);
    expect(passesThrough(first, scr([3, 0]))).toBe(true);
    expect(passesThrough(first, scr([6, 0]))).toBe(false);
    expect(passesThrough(second, scr([6, 0]))).toBe(true);
    expect(segmentColor(0, th)).not.toBe(segmentColor(1, th));
    expect(pen.depth).toBe(0);
  });

  it('draws the Bezier control polygons dashed, through the control points', () => {
    const pen = new RecordingPen();
    drawChain(pen, cam, th, picture(C1_CHAIN), curvesOf(C1_CHAIN));
    const polygon = pen.strokes(segmentColor(0, th)).find((m) => m.style.lineDash.length > 0)!;
    expect(polygon.style.lineDash).toEqual([6, 5]);
    expect(polygon.subpaths[0]).toEqual(C1_CHAIN[0]!.map(scr));
  });

  it('draws Hermite tangents as arrows from P1 towards P1 + R1/3', () => {
    const hermite: GeometryVector[] = [
      [
        [0, 0],
        [3, 0],
        [3, 3],
        [3, -3],
      ],
      [
        [3, 0],
        [6, 0],
        [3, -3],
        [3, 3],
      ],
    ];
    const pen = new RecordingPen();
    const curves = curvesOf(hermite, 'hermite');
    drawChain(pen, cam, th, picture(hermite, { basis: 'hermite' }), curves);
    const shafts = pen.strokes(segmentColor(0, th)).filter((m) => m.style.lineWidth === 2);
    expect(
      shafts.some((m) => passesThrough(m, scr([0, 0])) && passesThrough(m, scr([0.5, 0.5]))),
    ).toBe(true);
    // The head's tip at P1 + R1/3 = (1, 1).
    const heads = pen.fills(segmentColor(0, th));
    expect(heads.some((m) => m.subpaths[0]![0]!.join() === scr([1, 1]).join())).toBe(true);
    expect(pen.strokes(segmentColor(0, th)).some((m) => m.style.lineDash.length > 0)).toBe(false);
  });

  it('puts a bead every tenth of t, the joint once, on the curve', () => {
    const pen = new RecordingPen();
    const curves = curvesOf(C1_CHAIN);
    drawChain(pen, cam, th, picture(C1_CHAIN), curves);
    const beads = pen.arcsOf('fill', th.curve).filter((a) => Math.abs(a.r - 2.6) < 1e-9);
    expect(beads).toHaveLength(21);
    const out: [number, number] = [0, 0];
    curves.at(0, 0.3, 0, out);
    expect(hasArcAt(beads, scr(out))).toBe(true);
    expect(beads.filter((a) => hasArcAt([a], scr([3, 0])))).toHaveLength(1);
  });

  it('leaves the beads out of a long chain', () => {
    const long = Array.from(
      { length: 30 },
      (_, k) => C1_CHAIN[0]!.map(([x, y]) => [x + 3 * k, y]) as unknown as GeometryVector,
    );
    const pen = new RecordingPen();
    drawChain(pen, cam, th, picture(long), curvesOf(long));
    expect(pen.arcsOf('fill', th.curve).filter((a) => Math.abs(a.r - 2.6) < 1e-9)).toHaveLength(0);
  });

  it('rings the joint it is given, dashed in the joint colour', () => {
    const pen = new RecordingPen();
    drawChain(pen, cam, th, picture(C1_CHAIN, { ring: [3, 0] }), curvesOf(C1_CHAIN));
    const ring = pen.strokes(JOINT_COLOR);
    expect(ring).toHaveLength(1);
    expect(ring[0]!.arcs[0]).toMatchObject({ r: 15 });
    expect(hasArcAt(ring[0]!.arcs, scr([3, 0]))).toBe(true);
    expect(ring[0]!.style.lineDash).toEqual([3, 3]);
    const none = new RecordingPen();
    drawChain(none, cam, th, picture(C1_CHAIN), curvesOf(C1_CHAIN));
    expect(none.strokes(JOINT_COLOR)).toHaveLength(0);
  });

  it('marks Q(t) with its name at the point, and its velocity at a third', () => {
    const pen = new RecordingPen();
    const curves = curvesOf(C1_CHAIN);
    const chain = picture(C1_CHAIN, { t: 1.25, at: { segment: 1, u: 0.25 } });
    drawChain(pen, cam, th, chain, curves);
    const q: [number, number] = [0, 0];
    const v: [number, number] = [0, 0];
    curves.at(1, 0.25, 0, q);
    curves.at(1, 0.25, 1, v);
    const at = scr(q);
    const label = pen.label('Q(1.25)')!;
    expect(label.x).toBeCloseTo(at[0] + 10);
    expect(label.y).toBeCloseTo(at[1] + 22);
    expect(label.style.fillStyle).toBe(th.point);
    const velocity = pen.strokes(th.velocity)[0]!;
    expect(velocity.style.lineDash).toEqual([7, 4]);
    expect(passesThrough(velocity, at)).toBe(true);
    expect(passesThrough(velocity, scr([q[0] + v[0] / 6, q[1] + v[1] / 6]))).toBe(true);
  });

  it('takes the dark pair of colours on a dark page, projected or not', () => {
    expect(segmentColor(0, DARK_THEME)).toBe('#56B4E9');
    expect(segmentColor(1, projectorTheme(DARK_THEME))).toBe('#E69F00');
    expect(segmentColor(2, th)).toBe(segmentColor(0, th));
  });

  it('says where the handles went over a dense chain', () => {
    const pen = new RecordingPen();
    drawZoomHint(pen, th, 24);
    const hint = pen.label(
      'Zoom in to move points: they show when at most 24 segments are in view.',
    )!;
    expect(hint.style.fillStyle).toBe(th.label);
    expect(hint.y).toBe(th.fontSize * 2 + 16);
  });
});

describe('drawDerivativePlots', () => {
  const W = 600;
  const H = 360;
  const values = (segments: GeometryVector[], t = 0.5) => ({
    curves: curvesOf(segments),
    reports: reportsOf(segments),
    t,
    at: { segment: Math.min(segments.length - 1, Math.floor(t)), u: t % 1 },
  });
  /** A measurer as the page's would be, for a monospaced 0.6 em. */
  const measure = (text: string, font: string): number =>
    text.length * 0.6 * Number(/(\d+)px/.exec(font)![1]);

  it('says which derivative jumps, in words on each panel', () => {
    const pen = new RecordingPen();
    const placed = drawDerivativePlots(pen, W, H, th, values(C1_CHAIN), measure);
    expect(placed.map((p) => p.said)).toEqual([
      'Q(t): ✓ continuous',
      'Q′(t), |Q′|: ✓ continuous',
      'Q″(t): ✗ jumps at t = 1',
    ]);
    const ok = pen.labels().filter((t) => t.text === '✓ continuous');
    expect(ok).toHaveLength(2);
    expect(ok[0]!.style.fillStyle).toBe(th.label);
    const jump = pen.label('✗ jumps at t = 1')!;
    expect(jump.style.fillStyle).toBe(th.curve);
    // On its backing box, inside the third panel, as wide as the words and 3 px of room.
    const layout = derivativePlotsLayout(H, th);
    const box = placed[2]!.box;
    expect(jump.style.textAlign).toBe('left');
    expect([jump.x, jump.y]).toEqual([box.x + 3, box.y + 3]);
    expect(box.w).toBe(measure('✗ jumps at t = 1', jump.style.font) + 6);
    const y0 = layout.top + 2 * (layout.panelHeight + layout.gap);
    expect(box.y).toBeGreaterThanOrEqual(y0);
    expect(box.y + box.h).toBeLessThanOrEqual(y0 + layout.panelHeight);
    expect(box.x + box.w).toBeLessThanOrEqual(W - layout.right);
    // The backing box is painted where the words go.
    const backing = pen
      .fills(th.background)
      .find((m) => m.kind === 'fillRect' && m.rects[0]!.y === box.y);
    expect(backing?.rects[0]).toEqual(box);
    expect(pen.depth).toBe(0);
  });

  it('counts the joints where a derivative jumps', () => {
    const kinked: GeometryVector = [
      [6, 0],
      [8, 3],
      [8, -1],
      [9, 0],
    ];
    const v = values([...C1_CHAIN, kinked]);
    expect(verdictOf(v.reports, 1, 3)).toBe('✗ jumps at t = 2');
    expect(verdictOf(v.reports, 2, 3)).toBe('✗ jumps at 2 joints');
    expect(verdictOf(v.reports, 0, 3)).toBe('✓ continuous');
  });

  it('marks both sides of a joint, and bridges a jump with a dotted line', () => {
    const pen = new RecordingPen();
    drawDerivativePlots(pen, W, H, th, values(C1_CHAIN), measure);
    const layout = derivativePlotsLayout(H, th);
    const jointX = layout.left + (1 / 2) * (W - layout.left - layout.right);
    const rings = pen.arcsOf('stroke', segmentColor(1, th)).filter((a) => a.r === 4.5);
    const discs = pen.arcsOf('fill', segmentColor(0, th)).filter((a) => a.r === 3);
    // x and y in each of the three panels.
    expect(rings).toHaveLength(6);
    expect(discs).toHaveLength(6);
    expect(rings.every((a) => a.x === jointX)).toBe(true);
    const bridges = pen.strokes(th.curve).filter((m) => m.style.lineDash.join() === '2,3');
    // Only Q'' jumps, and only its y (x'' is 0 on both sides).
    expect(bridges).toHaveLength(1);
    const [[a, b]] = bridges[0]!.subpaths as [[number, number][]];
    expect(a![0]).toBe(jointX);
    expect(b![0]).toBe(jointX);
    expect(Math.abs(a![1] - b![1])).toBeGreaterThan(1);
  });

  it('labels the shared t axis and draws the cursor at t through every panel', () => {
    const pen = new RecordingPen();
    drawDerivativePlots(pen, W, H, th, values(C1_CHAIN, 1.5), measure);
    const layout = derivativePlotsLayout(H, th);
    const X = (t: number): number => layout.left + (t / 2) * (W - layout.left - layout.right);
    expect(['0', '0.5', '1', '1.5', '2'].map((t) => pen.label(t)?.x)).toEqual(
      [0, 0.5, 1, 1.5, 2].map(X),
    );
    const cursor = pen
      .strokes(th.curve)
      .find((m) => m.style.lineWidth === 1.5 && m.style.lineDash.length === 0)!;
    expect(cursor.subpaths[0]).toEqual([
      [Math.round(X(1.5)) + 0.5, layout.top],
      [Math.round(X(1.5)) + 0.5, layout.axisY],
    ]);
    expect(pen.label('t')!.style.font).toContain('italic');
  });

  it('keeps the short titles on a narrow canvas', () => {
    const wide = new RecordingPen();
    drawDerivativePlots(wide, 900, H, th, values(C1_CHAIN), measure);
    expect(wide.label('Q″(t) = (x″, y″)')).toBeDefined();
    const narrow = new RecordingPen();
    drawDerivativePlots(narrow, 300, H, th, values(C1_CHAIN), measure);
    expect(narrow.label('Q″(t)')).toBeDefined();
    expect(narrow.label('Q″(t) = (x″, y″)')).toBeUndefined();
  });

  it('draws nothing for an empty chain', () => {
    const pen = new RecordingPen();
    expect(drawDerivativePlots(pen, W, H, th, values([]), measure)).toEqual([]);
    expect(pen.marks).toHaveLength(0);
  });
});
