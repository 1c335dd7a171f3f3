/** One circle in the slide's three forms: explicit halves, implicit level set, parametric point. */
import { describe, expect, it } from 'vitest';
import type { Vec2 } from '../../src/math';
import type { Camera } from '../../src/render/camera';
import { screenToWorld, worldToScreen } from '../../src/render/camera';
import { DARK_THEME, LIGHT_THEME } from '../../src/render/palette';
import {
  drawExplicitView,
  drawImplicitView,
  drawParametricView,
  formColors,
} from '../../src/render/pictures/curveForms';
import { RecordingPen, hasArcAt, passesThrough } from './recordingPen';

const th = LIGHT_THEME;
const colors = formColors(th);
const cam: Camera = { centerX: 0, centerY: 0, scale: 60, width: 360, height: 360 };
const scr = (p: Vec2): Vec2 => worldToScreen(cam, p[0], p[1]);

const upper = Array.from({ length: 121 }, (_, i): Vec2 => {
  const x = 2 * Math.cos((Math.PI * i) / 120);
  return [x, Math.sqrt(Math.max(0, 4 - x * x))];
});
const halves = [upper, upper.map(([x, y]): Vec2 => [x, -y])] as const;
const f = (x: number, y: number): number => x * x + y * y - 4;
const point = (u: number): Vec2 => [2 * Math.cos(u), 2 * Math.sin(u)];

function explicit(c: number, ys: number[]): RecordingPen {
  const pen = new RecordingPen();
  drawExplicitView(pen, cam, th, { halves, c, ys, handleY: -2.35 });
  return pen;
}

describe('the explicit view', () => {
  it('draws the halves apart, the lower one dashed', () => {
    const pen = explicit(1, [Math.sqrt(3), -Math.sqrt(3)]);
    const top = pen.strokes(colors.upper).find((m) => m.subpaths[0]?.length === 121)!;
    const bottom = pen.strokes(colors.lower).find((m) => m.subpaths[0]?.length === 121)!;
    expect(passesThrough(top, scr([0, 2]))).toBe(true);
    expect(passesThrough(top, scr([0, -2]))).toBe(false);
    expect(passesThrough(bottom, scr([0, -2]))).toBe(true);
    expect(top.style.lineDash).toEqual([]);
    expect(bottom.style.lineDash).toEqual([9, 5]);
    expect(pen.depth).toBe(0);
  });

  it('runs the line x = c across the view and names each y it meets', () => {
    const pen = explicit(1, [Math.sqrt(3), -Math.sqrt(3)]);
    const line = pen.strokes(colors.line)[0]!;
    expect(line.subpaths[0]).toEqual([
      [scr([1, 0])[0], 0],
      [scr([1, 0])[0], 360],
    ]);
    const up = pen.label('y = 1.732')!;
    const down = pen.label('y = -1.732')!;
    expect(up.style.fillStyle).toBe(colors.upper);
    expect(down.style.fillStyle).toBe(colors.lower);
    expect(up.x).toBe(scr([1, 0])[0] + 10);
    expect(up.y).toBeCloseTo(scr([1, Math.sqrt(3)])[1] - 6);
    expect(pen.label('2 values of y')!.style.fillStyle).toBe(colors.line);
  });

  it('counts one value where the line touches, none beyond', () => {
    expect(explicit(2, [0]).label('1 value of y')).toBeDefined();
    expect(explicit(3, []).label('0 values of y')).toBeDefined();
  });

  it('puts the labels left of the line near the right edge', () => {
    // x = 2 is 45 px from the right edge: "y = 0" would run past it.
    const narrow: Camera = { ...cam, width: 330 };
    const pen = new RecordingPen();
    drawExplicitView(pen, narrow, th, { halves, c: 2, ys: [0], handleY: -2.35 });
    expect(pen.label('y = 0')!.x).toBeLessThan(worldToScreen(narrow, 2, 0)[0]);
    expect(explicit(-2, [0]).label('y = 0')!.x).toBe(scr([-2, 0])[0] + 10);
  });
});

describe('the implicit view', () => {
  const pen = new RecordingPen();
  drawImplicitView(pen, cam, th, { f, probe: [1.5, 1] });

  it('tints each cell by the sign of f at its centre', () => {
    const inside = pen.fills(colors.insideFill)[0]!;
    const outside = pen.fills(colors.outsideFill)[0]!;
    expect(inside.rects.length).toBeGreaterThan(10);
    const centre = (r: { x: number; y: number; w: number; h: number }): Vec2 =>
      screenToWorld(cam, r.x + r.w / 2, r.y + r.h / 2);
    for (const r of inside.rects) expect(f(...centre(r))).toBeLessThan(0);
    for (const r of outside.rects) expect(f(...centre(r))).toBeGreaterThan(0);
  });

  it('writes − and + on alternate cells', () => {
    const minus = pen.labels().filter((t) => t.text === '−');
    const plus = pen.labels().filter((t) => t.text === '+');
    expect(minus.length).toBeGreaterThan(0);
    for (const t of minus) expect(f(...screenToWorld(cam, t.x, t.y))).toBeLessThan(0);
    for (const t of plus) expect(f(...screenToWorld(cam, t.x, t.y))).toBeGreaterThan(0);
  });

  it('traces f = 0 on the circle', () => {
    const contour = pen.strokes(th.curve)[0]!;
    expect(contour.subpaths.length).toBeGreaterThan(40);
    for (const s of contour.subpaths)
      for (const p of s) expect(Math.hypot(...screenToWorld(cam, p[0], p[1]))).toBeCloseTo(2, 1);
  });

  it('writes f at the probe in the ink of its side', () => {
    const label = pen.label('f = -0.75')!;
    expect(label.style.fillStyle).toBe(colors.insideInk);
    expect(label.x).toBeCloseTo(scr([1.5, 1])[0] + 10);
    const out = new RecordingPen();
    drawImplicitView(out, cam, th, { f, probe: [2, 1] });
    expect(out.label('f = 1')!.style.fillStyle).toBe(colors.outsideInk);
    const on = new RecordingPen();
    drawImplicitView(on, cam, th, { f, probe: [2, 0] });
    expect(on.label('f = 0')!.style.fillStyle).toBe(th.curve);
  });
});

describe('the parametric view', () => {
  const u = 1;
  const pen = new RecordingPen();
  drawParametricView(pen, cam, th, { point, period: 2 * Math.PI, u });

  it('traces the curve from u = 0 to the point, the rest dotted', () => {
    const traced = pen.strokes(th.curve)[0]!;
    const path = traced.subpaths[0]!;
    expect(path[0]).toEqual(scr(point(0)));
    expect(path[path.length - 1]).toEqual(scr(point(u)));
    const rest = pen.strokes(th.polygon).find((m) => m.style.lineDash.length > 0)!;
    expect(rest.subpaths[0]).toHaveLength(181);
  });

  it('marks the angle u at the origin and the point’s coordinates on the axes', () => {
    const arc = pen.strokes(colors.point).find((m) => m.arcs.length > 0)!.arcs[0]!;
    expect(arc).toMatchObject({ x: 180, y: 180, r: 0.55 * 60, start: 0, end: -u });
    const q = scr(point(u));
    const projections = pen.strokes(colors.point).find((m) => m.subpaths.length === 2)!;
    expect(projections.subpaths).toEqual([
      [q, [q[0], 180]],
      [q, [180, q[1]]],
    ]);
    expect(pen.label('f(u)')!.x).toBeCloseTo(q[0] - 14);
    expect(pen.label('g(u)')!.y).toBeCloseTo(q[1] + 6);
    expect(pen.label('u')!.style.font).toContain('italic');
  });
});

describe('the forms’ colours', () => {
  it('take the lighter Okabe–Ito set on a dark page', () => {
    expect(formColors(DARK_THEME).upper).toBe('#56B4E9');
    expect(formColors(th).upper).toBe('#0072B2');
    const pen = new RecordingPen();
    drawParametricView(pen, cam, DARK_THEME, { point, period: 2 * Math.PI, u: 2 });
    expect(hasArcAt(pen.arcsOf('stroke', formColors(DARK_THEME).point), [180, 180])).toBe(true);
  });
});
