import { describe, expect, it } from 'vitest';
import { layoutPicture, ROW_GAP } from '../../src/ui/shell/pictureLayout';

describe('layoutPicture: a scene’s canvases in one picture', () => {
  it('is nothing for no canvas, and a canvas alone at its own size', () => {
    expect(layoutPicture([], 20)).toEqual({ width: 0, height: 0, placed: [] });
    expect(layoutPicture([{ left: 17, top: 253, width: 730, height: 320 }], 20)).toEqual({
      width: 730,
      height: 320,
      placed: [{ x: 0, y: 0, width: 730, height: 320 }],
    });
  });

  it('keeps canvases side by side as the page has them (the Hermite scene)', () => {
    // The curve view, and the blending plot to its right, a title's height lower.
    const layout = layoutPicture(
      [
        { left: 17, top: 253, width: 730, height: 320 },
        { left: 773, top: 290, width: 478, height: 170, caption: 'Hermite blending functions' },
      ],
      22,
    );
    expect(layout.placed).toEqual([
      { x: 0, y: 0, width: 730, height: 320 },
      // The page left 37 px above the plot: room enough for its title there.
      { x: 756, y: 37, width: 478, height: 170, captionY: 31 },
    ]);
    expect(layout).toMatchObject({ width: 1234, height: 320 });
  });

  it('stacks rows one under the other, the text between them left out (a phone)', () => {
    const layout = layoutPicture(
      [
        { left: 8, top: 300, width: 374, height: 280 },
        { left: 20, top: 700, width: 350, height: 200 },
      ],
      22,
    );
    expect(layout.placed).toEqual([
      { x: 0, y: 0, width: 374, height: 280 },
      { x: 12, y: 280 + ROW_GAP, width: 350, height: 200 },
    ]);
    expect(layout.height).toBe(280 + ROW_GAP + 200);
  });

  it('makes room above a row where a title has none on the page (representations)', () => {
    const row = [0, 420, 840].map((left, i) => ({
      left,
      top: 310,
      width: 380,
      height: 330,
      caption: ['Explicit', 'Implicit', 'Parametric'][i],
    }));
    const layout = layoutPicture(row, 22);
    expect(layout.placed.map((p) => [p.x, p.y, p.captionY])).toEqual([
      [0, 22, 16],
      [420, 22, 16],
      [840, 22, 16],
    ]);
    expect(layout).toMatchObject({ width: 1220, height: 352 });
  });

  it('puts canvases in a row when their heights overlap, in any order given', () => {
    // The blending scene: two figures and two plots, listed out of page order.
    const layout = layoutPicture(
      [
        { left: 370, top: 361, width: 251, height: 210 },
        { left: 17, top: 304, width: 331, height: 368 },
        { left: 17, top: 800, width: 600, height: 100 },
      ],
      22,
    );
    expect(layout.placed.map((p) => [p.x, p.y])).toEqual([
      [353, 57],
      [0, 0],
      [0, 368 + ROW_GAP],
    ]);
  });

  it('takes a pixel of overlap for rounding, not for a row', () => {
    const layout = layoutPicture(
      [
        { left: 0, top: 0, width: 100, height: 100.5 },
        { left: 0, top: 100, width: 100, height: 50 },
      ],
      22,
    );
    expect(layout.placed[1]!.y).toBe(Math.round(100.5 + ROW_GAP));
  });
});
