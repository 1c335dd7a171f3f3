/** The contents page's previews: every scene's is drawn from the math, inside its box. */
import { describe, expect, it } from 'vitest';
import { SCENE_ORDER } from '../../e2e/sceneOrder';
import { drawPreview, hasPreview } from '../../src/render/previews';
import { RecordingPen } from './recordingPen';

describe('the contents previews', () => {
  it.each(SCENE_ORDER)('draws %s inside its 240 × 120 box', (id) => {
    expect(hasPreview(id)).toBe(true);
    const pen = new RecordingPen();
    drawPreview(pen, id, 240, 120);
    expect(pen.marks.length).toBeGreaterThan(0);
    const points = pen.marks.flatMap((m) => m.subpaths.flat());
    for (const [x, y] of points) {
      expect(x).toBeGreaterThanOrEqual(0);
      expect(x).toBeLessThanOrEqual(240);
      expect(y).toBeGreaterThanOrEqual(0);
      expect(y).toBeLessThanOrEqual(120);
    }
    expect(pen.depth).toBe(0);
  });

  it('has none for an unknown id, nor for a name every object has', () => {
    for (const id of ['nope', 'toString', 'constructor']) {
      expect(hasPreview(id)).toBe(false);
      const pen = new RecordingPen();
      drawPreview(pen, id, 240, 120);
      expect(pen.marks).toHaveLength(0);
    }
  });

  it('draws the Bezier scene’s with de Casteljau’s levels, the lab’s without', () => {
    const bezier = new RecordingPen();
    drawPreview(bezier, 'bezier', 240, 120);
    const lab = new RecordingPen();
    drawPreview(lab, 'lab', 240, 120);
    expect(bezier.strokes().length - lab.strokes().length).toBe(2);
  });
});
