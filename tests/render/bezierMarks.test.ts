/** The Bezier scene's marks: the end tangents with their values, and de Casteljau's levels. */
import { describe, expect, it } from 'vitest';
import type { Vec2 } from '../../src/math';
import { deCasteljau } from '../../src/math';
import type { Camera } from '../../src/render/camera';
import { worldToScreen } from '../../src/render/camera';
import { LIGHT_THEME } from '../../src/render/palette';
import type { TangentMark } from '../../src/render/pictures/bezierMarks';
import {
  LEVEL_1_COLOR,
  drawDeCasteljau,
  drawTangentMarkLabels,
  drawTangentMarks,
} from '../../src/render/pictures/bezierMarks';
import { RecordingPen } from './recordingPen';

const th = LIGHT_THEME;
const cam: Camera = { centerX: 2, centerY: 1, scale: 50, width: 600, height: 300 };
const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);
const G: Vec2[] = [
  [0, 0],
  [1, 2],
  [3, 2],
  [4, 0],
];
/** R1 = 3(P2 − P1) = (3, 6), R4 = 3(P4 − P3) = (3, −6), at full length. */
const FULL: TangentMark[] = [
  { from: [0, 0], to: [3, 6], label: 'R1 = (3, 6)' },
  { from: [1, 6], to: [4, 0], label: 'R4 = (3, -6)' },
];
/** Monospaced for the test: 7 px a character. */
const width = (text: string): number => text.length * 7;

describe('the tangent marks', () => {
  it('draws R1 in the colour of P2 and R4 in that of P3, each to its head', () => {
    const pen = new RecordingPen();
    drawTangentMarks(pen, cam, th, FULL, false);
    expect(pen.fills(th.geometry[1])[0]!.subpaths[0]![0]).toEqual(scr([3, 6]));
    expect(pen.fills(th.geometry[2])[0]!.subpaths[0]![0]).toEqual(scr([4, 0]));
    // No ticks at a third.
    expect(pen.strokes(th.geometry[1])).toHaveLength(1);
  });

  it('ticks the thirds at full length, where P2 and P3 sit', () => {
    const pen = new RecordingPen();
    drawTangentMarks(pen, cam, th, FULL, true);
    const ticks = pen.strokes(th.geometry[1])[1]!;
    const centre = (s: readonly (readonly [number, number])[]): Vec2 => [
      (s[0]![0] + s[1]![0]) / 2,
      (s[0]![1] + s[1]![1]) / 2,
    ];
    expect(centre(ticks.subpaths[0]!)[0]).toBeCloseTo(scr(G[1]!)[0]);
    expect(centre(ticks.subpaths[0]!)[1]).toBeCloseTo(scr(G[1]!)[1]);
    expect(centre(ticks.subpaths[1]!)[0]).toBeCloseTo(scr([2, 4])[0]);
  });

  it('names each tangent outside the polygon, with the reminder where there is room', () => {
    const pen = new RecordingPen();
    drawTangentMarkLabels(pen, cam, th, FULL, G, true, width);
    const r1 = pen.label('R1 = (3, 6) · drawn at ⅓')!;
    const r4 = pen.label('R4 = (3, -6) · drawn at ⅓')!;
    expect(r1.style.fillStyle).toBe(th.geometry[1]);
    expect(r4.style.fillStyle).toBe(th.geometry[2]);
    // R1 leans left of its arrow (away from the centre), R4 right.
    expect(r1.x + width(r1.text)).toBeLessThan(scr([1.5, 3])[0]);
    expect(r4.x).toBeGreaterThan(scr([2.5, 3])[0]);
    const phone = new RecordingPen();
    drawTangentMarkLabels(phone, { ...cam, width: 400 }, th, FULL, G, true, width);
    expect(phone.label('R1 = (3, 6)')).toBeDefined();
  });

  it('keeps a label inside the view', () => {
    const pen = new RecordingPen();
    const edge: TangentMark[] = [{ from: [-4, 0], to: [-4, 2], label: 'R1 = (0, 6)' }];
    drawTangentMarkLabels(pen, cam, th, edge, G, false, width);
    expect(pen.label('R1 = (0, 6)')!.x).toBe(6);
  });
});

describe('de Casteljau’s levels', () => {
  it('draws the levels between the polygon and Q(t), squares then triangles', () => {
    const pen = new RecordingPen();
    const levels = deCasteljau(G, 0.5);
    drawDeCasteljau(pen, cam, th, levels);
    const first = pen.strokes(LEVEL_1_COLOR)[0]!;
    expect(first.subpaths[0]).toEqual(levels[1]!.map(scr));
    const squares = pen.fills(LEVEL_1_COLOR).flatMap((m) => m.rects);
    expect(squares).toHaveLength(3);
    expect(squares[0]!.x + squares[0]!.w / 2).toBeCloseTo(scr(levels[1]![0]!)[0]);
    const triangles = pen.fills(th.velocity);
    expect(triangles).toHaveLength(2);
    expect(triangles[0]!.subpaths[0]).toHaveLength(4);
    expect(pen.strokes(th.velocity)[0]!.style.lineWidth).toBe(2.25);
    expect(pen.depth).toBe(0);
  });
});
