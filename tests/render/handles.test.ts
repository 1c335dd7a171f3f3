import { describe, expect, it } from 'vitest';
import type { Camera } from '../../src/render/camera';
import type { HandleMark } from '../../src/render/handles';
import { drawHandleLabel, drawPlaneHandles, LABEL_LIMIT } from '../../src/render/handles';
import { LIGHT_THEME, projectorTheme } from '../../src/render/palette';
import type { PenCall } from './recordingPen';
import { recordingPen } from './recordingPen';

const th = LIGHT_THEME;
/** One world unit is 10 px; the world origin sits at the canvas's (200, 150). */
const cam: Camera = { centerX: 0, centerY: 0, scale: 10, width: 400, height: 300 };
const mark = (label: string, x: number, y: number, color = '#0072B2'): HandleMark => ({
  label,
  position: [x, y],
  color,
});
const on = { active: -1, hovered: -1, width: 400, height: 300 };

/** The label's own text (drawn last, over its eight halo copies). */
const labels = (calls: PenCall[]): PenCall[] =>
  calls.filter((c, i) => c.op === 'fillText' && calls[i + 1]?.op !== 'fillText');

describe('drawHandleLabel: where a handle’s name goes', () => {
  it('up and to the right of the point, in the handle’s colour, bold, over a halo', () => {
    const pen = recordingPen();
    drawHandleLabel(pen, th, mark('P1', 0, 0), [100, 100], { ...on, width: 400 });
    const texts = pen.calls('fillText');
    expect(texts).toHaveLength(9);
    const label = texts[8]!;
    expect(label.args).toEqual(['P1', 110, 94]);
    expect(label.style.fillStyle).toBe('#0072B2');
    expect(label.style.font).toBe(`700 14px ${th.fontFamily}`);
    expect(label.style.textBaseline).toBe('bottom');
    expect(texts.slice(0, 8).every((t) => t.style.fillStyle === th.background)).toBe(true);
  });

  it('to the left where it would run off the right edge, below where it would leave the top', () => {
    const pen = recordingPen();
    // 'P4' at 14 px is about 17.4 px wide: from x 380 it would end past 398.
    drawHandleLabel(pen, th, mark('P4', 0, 0), [380, 10], { ...on, width: 400 });
    const [label] = labels(pen.calls());
    const w = 2 * 14 * 0.62;
    expect(label!.args[1]).toBeCloseTo(380 - 10 - w, 9);
    expect(label!.args[2]).toBe(10 + 6 + 14);
  });

  it('keeps its gaps in proportion to the projector’s stroke scale', () => {
    const pen = recordingPen();
    const big = projectorTheme(th);
    drawHandleLabel(pen, big, mark('R1', 0, 0), [100, 100], { ...on, width: 1920, height: 1080 });
    const [label] = labels(pen.calls());
    const k = big.strokeScale;
    expect(label!.args).toEqual(['R1', 100 + 10 * k, 100 - 6 * k]);
    expect(label!.style.font).toBe(`700 ${big.fontSize + 2}px ${big.fontFamily}`);
  });
});

describe('drawPlaneHandles', () => {
  it('draws each handle at its screen point and names it, in order', () => {
    const pen = recordingPen();
    drawPlaneHandles(pen, cam, th, [mark('P1', 0, 0), mark('P2', 5, 5, '#B84F00')], on);
    const discs = pen.calls('arc');
    expect(discs.map((c) => c.args.slice(0, 3))).toEqual([
      [200, 150, 7],
      [250, 100, 7],
    ]);
    expect(labels(pen.calls()).map((c) => c.args[0])).toEqual(['P1', 'P2']);
    // P2's disc lies over P1's name: drawn after it.
    const log = pen.calls();
    const p1Label = log.indexOf(labels(log)[0]!);
    expect(log.indexOf(discs[1]!)).toBeGreaterThan(p1Label);
    const fills = pen.calls('fill');
    expect(fills.map((c) => c.style.fillStyle)).toEqual(['#0072B2', '#B84F00']);
  });

  it('emphasises the handle in hand and the hovered one with a halo and a larger disc', () => {
    const pen = recordingPen();
    const hs = [mark('P1', 0, 0), mark('P2', 5, 5), mark('P3', -5, 5)];
    drawPlaneHandles(pen, cam, th, hs, { ...on, active: 1, hovered: 2 });
    const radii = pen.calls('arc').map((c) => c.args[2]);
    expect(radii).toEqual([7, 7 * 1.25 * 2.1, 7 * 1.25, 7 * 1.12 * 2.1, 7 * 1.12]);
    const halos = pen.calls('fill').filter((c) => c.style.globalAlpha === 0.18);
    expect(halos).toHaveLength(2);
  });

  it('draws a tangent tip as a smaller diamond', () => {
    const pen = recordingPen();
    drawPlaneHandles(pen, cam, th, [{ ...mark('R1', 0, 0), shape: 'tangent' }], on);
    expect(pen.calls('arc')).toHaveLength(0);
    const d = 6 * 1.25;
    expect(pen.calls('moveTo')[0]!.args).toEqual([200, 150 - d]);
    expect(pen.calls('lineTo').map((c) => c.args)).toEqual([
      [200 + d, 150],
      [200, 150 + d],
      [200 - d, 150],
    ]);
  });

  it('past LABEL_LIMIT handles: one path per style for those on the canvas, the one in hand named on top', () => {
    const n = LABEL_LIMIT + 10;
    const hs = Array.from({ length: n }, (_, i) =>
      mark(`duck ${i + 1}`, (i - 25) / 2, 0, i % 2 ? '#B84F00' : '#0072B2'),
    );
    // Two far off the canvas: not drawn at all.
    hs.push(mark('far', 1000, 0), mark('far', 0, -1000));
    const pen = recordingPen();
    drawPlaneHandles(pen, cam, th, hs, { ...on, active: 7, hovered: 3 });
    const fills = pen.calls('fill');
    // Two batches (one per colour), then the hovered and the active one, each with its halo.
    expect(fills).toHaveLength(2 + 2 * 2);
    expect(pen.calls('arc')).toHaveLength(n - 2 + 2 * 2);
    expect(labels(pen.calls()).map((c) => c.args[0])).toEqual(['duck 4', 'duck 8']);
    const last = pen.calls('arc').at(-1)!;
    expect(last.args.slice(0, 3)).toEqual([200 + (7 - 25) * 5, 150, 7 * 1.25]);
  });

  it('at exactly LABEL_LIMIT handles names every one', () => {
    const hs = Array.from({ length: LABEL_LIMIT }, (_, i) => mark(`d${i}`, i, 0));
    const pen = recordingPen();
    drawPlaneHandles(pen, cam, th, hs, on);
    expect(labels(pen.calls())).toHaveLength(LABEL_LIMIT);
  });
});
