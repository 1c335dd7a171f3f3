/** The loftsman's bench: the strip through the ducks, their lead bodies, the comb, the chosen duck. */
import { describe, expect, it } from 'vitest';
import type { Vec2 } from '../../src/math';
import { naturalSpline } from '../../src/math';
import type { Camera } from '../../src/render/camera';
import { worldToScreen } from '../../src/render/camera';
import { DARK_THEME, LIGHT_THEME, projectorTheme } from '../../src/render/palette';
import {
  COMB_COLOR,
  createStripPainter,
  drawChosenDuck,
  duckColors,
} from '../../src/render/pictures/splineStrip';
import { RecordingPen, passesThrough } from './recordingPen';

const th = LIGHT_THEME;
const cam: Camera = { centerX: 3, centerY: 0, scale: 60, width: 480, height: 320 };
const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
const WOOD_BODY = '#a8713a';
const LEAD_BODY = '#4b525c';

const DUCKS: Vec2[] = [
  [0, 0],
  [1.5, 1],
  [3, -0.5],
  [4.5, 0.8],
  [6, 0],
];

function drawBench(ducks: Vec2[], comb = false, pen = new RecordingPen()): RecordingPen {
  createStripPainter().draw(pen, cam, th, naturalSpline(ducks), ducks, comb);
  return pen;
}

describe('the strip painter', () => {
  it('bends the wood through every duck', () => {
    const pen = drawBench(DUCKS);
    const body = pen.strokes(WOOD_BODY);
    expect(body).toHaveLength(1);
    expect(body[0]!.style.lineWidth).toBe(9);
    for (const d of DUCKS) expect(passesThrough(body[0]!, scr(d), 0.01)).toBe(true);
    expect(passesThrough(body[0]!, scr([3, 1]), 5)).toBe(false);
    expect(pen.depth).toBe(0);
  });

  it('hangs a lead body on the lower side of the strip at each duck', () => {
    const pen = drawBench(DUCKS);
    const bodies = pen.fills(LEAD_BODY);
    expect(bodies).toHaveLength(DUCKS.length);
    bodies.forEach((b, i) => {
      // 24 points round the ellipse (then its start twice more: the loop's end and closePath).
      const pts = b.subpaths[0]!.slice(0, 24);
      const cx = pts.reduce((s, p) => s + p[0], 0) / 24;
      const cy = pts.reduce((s, p) => s + p[1], 0) / 24;
      const at = scr(DUCKS[i]!);
      expect(Math.hypot(cx - at[0], cy - at[1])).toBeCloseTo(24, 6);
      expect(cy).toBeGreaterThan(at[1]);
    });
  });

  it('draws no lead for more than 60 ducks, and still the strip', () => {
    const many = Array.from({ length: 61 }, (_, i): Vec2 => [i / 10, Math.sin(i / 5)]);
    const pen = drawBench(many);
    expect(pen.fills(LEAD_BODY)).toHaveLength(0);
    expect(pen.strokes(WOOD_BODY)).toHaveLength(1);
  });

  it('combs the curvature only when asked, and a straight strip has no hairs', () => {
    expect(drawBench(DUCKS).strokes(COMB_COLOR)).toHaveLength(0);
    const bent = drawBench(DUCKS, true).strokes(COMB_COLOR);
    expect(bent).toHaveLength(2);
    const hairs = bent[0]!.subpaths.map(([a, b]) => Math.hypot(b![0] - a![0], b![1] - a![1]));
    expect(Math.max(...hairs)).toBeGreaterThan(5);
    expect(Math.max(...hairs)).toBeLessThanOrEqual(130 + 1e-9);
    const straight: Vec2[] = [
      [0, 0],
      [2, 0],
      [4, 0],
    ];
    const flat = drawBench(straight, true).strokes(COMB_COLOR)[0]!;
    for (const [a, b] of flat.subpaths) expect(Math.hypot(b![0] - a![0], b![1] - a![1])).toBe(0);
  });

  it('draws nothing of the strip without pieces, but the duck', () => {
    const pen = new RecordingPen();
    createStripPainter().draw(pen, cam, th, [], [[1, 1]], false);
    expect(pen.strokes(WOOD_BODY)).toHaveLength(0);
    expect(pen.fills(LEAD_BODY)).toHaveLength(1);
  });
});

describe('the chosen duck', () => {
  it('is ringed, with the strip’s velocity at a third of its length', () => {
    const pen = new RecordingPen();
    drawChosenDuck(pen, cam, th, [1, 1], [3, -1.5]);
    const ring = pen.strokes(duckColors(th).chosen)[0]!;
    expect(ring.arcs[0]).toMatchObject({ x: scr([1, 1])[0], y: scr([1, 1])[1], r: 16 });
    // A halo in the background colour, then the arrow, both ending at duck + v/3 = (2, 0.5).
    const heads = pen.fills(th.velocity);
    expect(heads).toHaveLength(1);
    expect(heads[0]!.subpaths[0]![0]).toEqual(scr([2, 0.5]));
    expect(pen.fills(th.background)[0]!.subpaths[0]![0]).toEqual(scr([2, 0.5]));
  });

  it('has no arrow where there is no strip', () => {
    const pen = new RecordingPen();
    drawChosenDuck(pen, cam, th, [1, 1], undefined);
    expect(pen.strokes(th.velocity)).toHaveLength(0);
    expect(pen.strokes(duckColors(th).chosen)).toHaveLength(1);
  });

  it('takes the lighter colours on a dark page', () => {
    expect(duckColors(th)).toEqual({ duck: '#0072B2', chosen: '#D55E00' });
    expect(duckColors(DARK_THEME)).toEqual({ duck: '#56B4E9', chosen: '#E69F00' });
    expect(duckColors(projectorTheme(DARK_THEME))).toEqual(duckColors(DARK_THEME));
  });
});
