/** What a gesture in a 3D view does (src/ui/parts/spaceMoves.ts): drags, keys, orbit, fit, words. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../../src/math';
import type { OrbitCamera } from '../../src/render/camera3d';
import { MAX_PITCH, defaultOrbitCamera, draughtsmanView, project } from '../../src/render/camera3d';
import {
  describeOrbit,
  dragAnchor,
  dragTo,
  fitBalanced,
  hiddenAxis,
  keyAxes,
  keyMove,
  orbitDrag,
  orbitKey,
  roundTo,
} from '../../src/ui/parts/spaceMoves';

const coordinate = fc.double({ min: -20, max: 20, noNaN: true });
const point: fc.Arbitrary<Vec3> = fc.tuple(coordinate, coordinate, coordinate);
const camera: fc.Arbitrary<OrbitCamera> = fc.record({
  target: point,
  yaw: fc.double({ min: -6, max: 6, noNaN: true }),
  pitch: fc.double({ min: -1.4, max: 1.4, noNaN: true }),
  distance: fc.double({ min: 30, max: 200, noNaN: true }),
  fov: fc.constant(0.7),
  projection: fc.constantFrom('perspective' as const, 'orthographic' as const),
  width: fc.constant(800),
  height: fc.constant(600),
});
const key = (k: string, shiftKey = false, altKey = false) => ({ key: k, shiftKey, altKey });

describe('a drag', () => {
  it('in the 3D view keeps the point under the pointer and at its depth (unrounded)', () => {
    fc.assert(
      fc.property(
        camera,
        point,
        fc.integer({ min: -80, max: 80 }),
        fc.integer({ min: -80, max: 80 }),
        (cam, p, dx, dy) => {
          const at = project(cam, p);
          if (!at.visible) return;
          const anchor = dragAnchor(cam, p, [300, 200]);
          const to = dragTo(cam, 'main', 'plane', anchor, [300 + dx, 200 + dy], 0);
          const seen = project(cam, to);
          expect(seen.x).toBeCloseTo(at.x + dx, 6);
          expect(seen.y).toBeCloseTo(at.y + dy, 6);
          expect(seen.depth).toBeCloseTo(at.depth, 6);
        },
      ),
    );
  });

  it('in height mode moves z only: up the screen is up', () => {
    const cam = defaultOrbitCamera(800, 600);
    const p: Vec3 = [1, 2, 1];
    const anchor = dragAnchor(cam, p, [100, 100]);
    const up = dragTo(cam, 'main', 'height', anchor, [100, 60], 0.001);
    expect(up[0]).toBe(1);
    expect(up[1]).toBe(2);
    expect(up[2]).toBeGreaterThan(1);
    // Straight from above the vertical is the ray itself: the pointer's rise is used instead.
    const above = { ...cam, pitch: MAX_PITCH };
    const fromAbove = dragTo(
      above,
      'main',
      'height',
      dragAnchor(above, p, [100, 100]),
      [100, 60],
      0,
    );
    expect(Number.isFinite(fromAbove[2])).toBe(true);
    expect(fromAbove[2]).toBeGreaterThan(1);
  });

  it('in a draughtsman’s view moves its two coordinates by the pointer’s move and keeps the third', () => {
    fc.assert(
      fc.property(
        camera,
        point,
        fc.integer({ min: -80, max: 80 }),
        fc.integer({ min: -80, max: 80 }),
        (base, p, dx, dy) => {
          for (const view of ['top', 'front', 'side'] as const) {
            const cam = draughtsmanView(base, view);
            const anchor = dragAnchor(cam, p, [10, 10]);
            const to = dragTo(cam, view, 'plane', anchor, [10 + dx, 10 + dy], 0);
            const k = 300 / Math.tan(0.35) / cam.distance;
            const axes = { top: [0, 1], front: [0, 2], side: [1, 2] }[view] as [number, number];
            expect(to[hiddenAxis(view)]).toBe(p[hiddenAxis(view)]);
            expect(to[axes[0]]! - p[axes[0]]!).toBeCloseTo(dx / k, 6);
            expect(to[axes[1]]! - p[axes[1]]!).toBeCloseTo(-dy / k, 6);
          }
        },
      ),
    );
  });

  it('rounds what moves to the quantum, without binary noise', () => {
    expect(roundTo(0.1 + 0.2, 0.01)).toBe(0.3);
    expect(roundTo(-0.004, 0.01)).toBe(0);
    expect(Object.is(roundTo(-0.004, 0.01), -0)).toBe(false);
    expect(roundTo(1.234, 0)).toBe(1.234);
  });
});

describe('the keys', () => {
  it('move along the axes nearest the screen’s right and up, Page Up along the third', () => {
    const cam = defaultOrbitCamera(800, 600);
    // From the front left, 30° up: right is +x, up is +z, the third is y.
    expect(keyAxes(cam)).toEqual({
      across: { axis: 0, sign: 1 },
      up: { axis: 2, sign: 1 },
      depth: { axis: 1, sign: 1 },
    });
    // Seen from above: up the screen is +y, the third z.
    const above = { ...cam, yaw: 0, pitch: 1.2 };
    expect(keyAxes(above).up).toEqual({ axis: 1, sign: 1 });
    expect(keyAxes(above).depth.axis).toBe(2);
    // From behind (yaw π): right is −x.
    expect(keyAxes({ ...cam, yaw: Math.PI, pitch: 0.3 }).across).toEqual({ axis: 0, sign: -1 });
    for (const view of ['top', 'front', 'side'] as const)
      expect(keyAxes(draughtsmanView(cam, view)).depth.axis).toBe(hiddenAxis(view));
  });

  it('move one coordinate by the step, rounding only it', () => {
    const cam = draughtsmanView(defaultOrbitCamera(800, 600), 'front');
    const p: Vec3 = [1.2345, 2.5, 3];
    expect(keyMove(cam, key('ArrowRight'), p, 0.5)).toEqual([1.75, 2.5, 3]);
    expect(keyMove(cam, key('ArrowUp'), p, 0.5)).toEqual([1.2345, 2.5, 3.5]);
    expect(keyMove(cam, key('PageUp'), p, 0.5)).toEqual([1.2345, 3, 3]);
    expect(keyMove(cam, key('PageDown'), p, 0.5)).toEqual([1.2345, 2, 3]);
    expect(keyMove(cam, key('x'), p, 0.5)).toBeUndefined();
  });

  it('turn, zoom and reset the focused 3D view', () => {
    const cam = defaultOrbitCamera(800, 600);
    const left = orbitKey(cam, key('ArrowLeft'));
    expect(left && 'camera' in left && left.camera.yaw).toBeCloseTo(cam.yaw + Math.PI / 12, 12);
    const fast = orbitKey(cam, key('ArrowLeft', true));
    expect(fast && 'camera' in fast && fast.camera.yaw).toBeCloseTo(cam.yaw + Math.PI / 4, 12);
    const closer = orbitKey(cam, key('+'));
    expect(closer && 'camera' in closer && closer.camera.distance).toBeCloseTo(
      cam.distance / 1.25,
      12,
    );
    expect(orbitKey(cam, key('0'))).toEqual({ reset: true });
    expect(orbitKey(cam, key('a'))).toBeUndefined();
    // A drag of the background: 100 px to the right turns the view the other way about z.
    expect(orbitDrag(cam, 100, 0).yaw).toBeCloseTo(cam.yaw - 0.8, 12);
    expect(orbitDrag(cam, 0, 1e6).pitch).toBe(MAX_PITCH);
  });
});

describe('the view in words', () => {
  it('says the projection, the side the eye is on and how high', () => {
    const cam = defaultOrbitCamera(800, 600);
    expect(describeOrbit(cam)).toBe('perspective, from the front left, 30° above the ground');
    expect(describeOrbit({ ...cam, yaw: 0, pitch: 0, projection: 'orthographic' })).toBe(
      'orthographic, from the front, level with the ground',
    );
    expect(describeOrbit({ ...cam, yaw: Math.PI / 2, pitch: -0.2 })).toBe(
      'perspective, from the right, 11° below the ground',
    );
    expect(describeOrbit({ ...cam, yaw: Math.PI })).toContain('from the back,');
    expect(describeOrbit({ ...cam, pitch: MAX_PITCH })).toBe(
      'perspective, straight down from above',
    );
  });
});

describe('a balanced fit', () => {
  it('keeps every point inside the padding, in either projection', () => {
    fc.assert(
      fc.property(camera, fc.array(point, { minLength: 2, maxLength: 20 }), (cam, points) => {
        const fitted = fitBalanced(cam, points, 36);
        for (const p of points) {
          const at = project(fitted, p);
          expect(at.visible).toBe(true);
          expect(at.x).toBeGreaterThanOrEqual(36 - 0.6);
          expect(at.x).toBeLessThanOrEqual(cam.width - 36 + 0.6);
          expect(at.y).toBeGreaterThanOrEqual(36 - 0.6);
          expect(at.y).toBeLessThanOrEqual(cam.height - 36 + 0.6);
        }
      }),
      { numRuns: 300 },
    );
  });
});
