import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  MAX_PITCH,
  clipSegment,
  defaultOrbitCamera,
  dollyBy,
  draughtsmanView,
  fitOrbitCamera,
  manyProjector,
  orbitBy,
  paintersOrder,
  panBy3d,
  pickNearest,
  pixelsPerUnit,
  project,
  projector,
  screenRay,
  unprojectToAxis,
  unprojectToViewPlane,
  viewBasis,
} from '../../src/render/camera3d';
import type { OrbitCamera, Projection, ScreenPoint } from '../../src/render/camera3d';
import type { Vec3 } from '../../src/math';

const RUNS = { numRuns: 1000 } as const;
const coordinate = fc.double({ min: -100, max: 100, noNaN: true });
const point: fc.Arbitrary<Vec3> = fc.tuple(coordinate, coordinate, coordinate);

const camera: fc.Arbitrary<OrbitCamera> = fc.record({
  target: point,
  yaw: fc.double({ min: -10, max: 10, noNaN: true }),
  pitch: fc.double({ min: -MAX_PITCH, max: MAX_PITCH, noNaN: true }),
  distance: fc.double({ min: 1, max: 500, noNaN: true }),
  fov: fc.double({ min: 0.2, max: 2, noNaN: true }),
  projection: fc.constantFrom<Projection>('perspective', 'orthographic'),
  width: fc.integer({ min: 100, max: 2000 }),
  height: fc.integer({ min: 100, max: 2000 }),
});

const front: OrbitCamera = { ...defaultOrbitCamera(400, 300), yaw: 0, pitch: 0, distance: 10 };

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const norm = (a: Vec3) => Math.hypot(...a);
const size = (...ps: Vec3[]) => Math.max(1, ...ps.flatMap((p) => p.map(Math.abs)));

/** A point the camera sees comfortably: well in front of the eye (perspective). */
function inFront(cam: OrbitCamera, p: Vec3): boolean {
  return project(cam, p).depth > 0.1 * cam.distance;
}

describe('the orbit camera: z up, the lecture’s x, y, z', () => {
  it('at yaw 0, pitch 0 looks along +y with x to the right and z up the screen', () => {
    const { right, up, forward } = viewBasis(front);
    expect(right).toEqual([1, 0, 0]);
    expect(up).toEqual([0, 0, 1]);
    expect(forward).toEqual([0, 1, 0]);
    const centre = project(front, [0, 0, 0]);
    expect([centre.x, centre.y]).toEqual([200, 150]);
    expect(project(front, [1, 0, 0]).x).toBeGreaterThan(200);
    expect(project(front, [0, 0, 1]).y).toBeLessThan(150);
    // Farther along +y is deeper.
    expect(project(front, [0, 5, 0]).depth).toBeGreaterThan(centre.depth);
  });

  it('has a right-handed orthonormal basis for any angles, the eye distance away', () => {
    fc.assert(
      fc.property(camera, (cam) => {
        const { right, up, forward, eye } = viewBasis(cam);
        for (const v of [right, up, forward]) expect(norm(v)).toBeCloseTo(1, 12);
        expect(
          Math.abs(dot(right, up)) + Math.abs(dot(right, forward)) + Math.abs(dot(up, forward)),
        ).toBeLessThan(1e-12);
        // right × forward = up, and right stays level with the ground.
        const cross: Vec3 = [
          right[1] * forward[2] - right[2] * forward[1],
          right[2] * forward[0] - right[0] * forward[2],
          right[0] * forward[1] - right[1] * forward[0],
        ];
        cross.forEach((x, i) => expect(x).toBeCloseTo(up[i]!, 12));
        expect(right[2]).toBe(0);
        expect(norm(sub(cam.target, eye))).toBeCloseTo(cam.distance, 8);
      }),
      RUNS,
    );
  });

  it('projects many points into numbers exactly as one by one, behind the eye too', () => {
    fc.assert(
      fc.property(
        camera,
        fc.array(point, { minLength: 1, maxLength: 12 }),
        fc.boolean(),
        (cam, ps, ground) => {
          const xyz = ps.flat();
          const out = manyProjector(cam)(xyz, ps.length, new Float64Array(4 * ps.length), ground);
          const one = projector(cam);
          ps.forEach((p, i) => {
            const q = one(ground ? [p[0], p[1], 0] : p);
            expect([...out.subarray(4 * i, 4 * i + 4)]).toEqual([
              q.x,
              q.y,
              q.depth,
              q.visible ? 1 : 0,
            ]);
          });
        },
      ),
      RUNS,
    );
  });
  it('keeps the target at the centre of the screen however it orbits or zooms', () => {
    fc.assert(
      fc.property(
        camera,
        fc.double({ min: -7, max: 7, noNaN: true }),
        fc.double({ min: -4, max: 4, noNaN: true }),
        fc.double({ min: 0.1, max: 10, noNaN: true }),
        (cam, dy, dp, f) => {
          for (const c of [cam, orbitBy(cam, dy, dp), dollyBy(orbitBy(cam, dy, dp), f)]) {
            const p = project(c, c.target);
            expect(p.x).toBeCloseTo(c.width / 2, 9);
            expect(p.y).toBeCloseTo(c.height / 2, 9);
            expect(p.depth).toBeCloseTo(c.distance, 9);
            expect(c.target).toEqual(cam.target);
            expect(Math.abs(c.pitch)).toBeLessThanOrEqual(MAX_PITCH);
          }
        },
      ),
      RUNS,
    );
  });

  it('draws the target’s neighbourhood at the same size in perspective and orthographic', () => {
    fc.assert(
      fc.property(camera, coordinate, coordinate, (cam, a, b) => {
        const { right, up } = viewBasis(cam);
        // A point on the view plane through the target lands on the same pixel in both.
        const p: Vec3 = [0, 1, 2].map(
          (i) => cam.target[i as 0] + a * right[i as 0] + b * up[i as 0],
        ) as unknown as Vec3;
        const [q1, q2] = [
          project({ ...cam, projection: 'perspective' }, p),
          project({ ...cam, projection: 'orthographic' }, p),
        ];
        expect(q1.x).toBeCloseTo(q2.x, 6);
        expect(q1.y).toBeCloseTo(q2.y, 6);
        expect(pixelsPerUnit({ ...cam, projection: 'perspective' })).toBeCloseTo(
          pixelsPerUnit({ ...cam, projection: 'orthographic' }),
          9,
        );
      }),
      RUNS,
    );
  });
});

describe('projection and back', () => {
  it('puts every point on the ray through its pixel', () => {
    fc.assert(
      fc.property(camera, point, (cam, p) => {
        fc.pre(inFront(cam, p));
        const s = project(cam, p);
        expect(s.visible).toBe(true);
        const ray = screenRay(cam, s.x, s.y);
        const w = sub(p, ray.origin);
        const l = dot(w, ray.direction);
        const miss = norm(sub(w, ray.direction.map((x) => x * l) as unknown as Vec3));
        expect(miss).toBeLessThanOrEqual(1e-9 * size(p, cam.target) * (1 + cam.distance));
        expect(norm(ray.direction)).toBeCloseTo(1, 12);
      }),
      RUNS,
    );
  });

  it('round-trips: un-projecting a point’s pixel onto its view plane gives the point back', () => {
    fc.assert(
      fc.property(camera, point, (cam, p) => {
        fc.pre(inFront(cam, p));
        const s = project(cam, p);
        const back = unprojectToViewPlane(cam, s.x, s.y, p);
        back.forEach((x, i) =>
          expect(Math.abs(x - p[i]!)).toBeLessThanOrEqual(
            1e-9 * size(p, cam.target) * (1 + cam.distance),
          ),
        );
      }),
      RUNS,
    );
  });

  it('keeps a point dragged on its view plane under the cursor, at the same depth', () => {
    fc.assert(
      fc.property(
        camera,
        point,
        fc.double({ min: -300, max: 300, noNaN: true }),
        fc.double({ min: -300, max: 300, noNaN: true }),
        (cam, p, dx, dy) => {
          fc.pre(inFront(cam, p));
          const s = project(cam, p);
          const moved = unprojectToViewPlane(cam, s.x + dx, s.y + dy, p);
          const q = project(cam, moved);
          expect(q.x).toBeCloseTo(s.x + dx, 6);
          expect(q.y).toBeCloseTo(s.y + dy, 6);
          expect(q.depth).toBeCloseTo(s.depth, 6);
        },
      ),
      RUNS,
    );
  });

  it('drags along an axis: the point moved along it is found from its pixel', () => {
    const axis = fc.constantFrom<Vec3>([0, 0, 1], [1, 0, 0], [0, 1, 0], [1, 2, -2]);
    fc.assert(
      fc.property(
        camera,
        point,
        axis,
        fc.double({ min: -20, max: 20, noNaN: true }),
        (cam, p, a, delta) => {
          const n = norm(a);
          const target: Vec3 = [
            p[0] + (delta * a[0]) / n,
            p[1] + (delta * a[1]) / n,
            p[2] + (delta * a[2]) / n,
          ];
          fc.pre(inFront(cam, p) && inFront(cam, target));
          // Only where the axis shows on screen as a line, not a dot (at least 5° off the view ray).
          const ray = screenRay(cam, project(cam, target).x, project(cam, target).y);
          fc.pre(Math.abs(dot(ray.direction, a)) / n < Math.cos((5 * Math.PI) / 180));
          const s = project(cam, target);
          const found = unprojectToAxis(cam, s.x, s.y, p, a);
          expect(found).toBeDefined();
          found!.forEach((x, i) =>
            expect(Math.abs(x - target[i]!)).toBeLessThanOrEqual(
              1e-7 * size(p, target, cam.target) * (1 + cam.distance),
            ),
          );
        },
      ),
      RUNS,
    );
  });

  it('has no point to offer on an axis that runs along the view (it shows as a dot)', () => {
    const top = draughtsmanView(front, 'top');
    expect(unprojectToAxis(top, 200, 150, [0, 0, 0], [0, 0, 1])).toBeUndefined();
    expect(unprojectToAxis(front, 200, 150, [0, 0, 0], [0, 0, 0])).toBeUndefined();
    expect(unprojectToAxis(front, 210, 100, [0, 0, 0], [0, 0, 1])).toEqual([
      0,
      0,
      expect.any(Number),
    ]);
  });

  it('pans: a point on the target’s view plane follows the drag', () => {
    fc.assert(
      fc.property(
        camera,
        fc.double({ min: -300, max: 300, noNaN: true }),
        fc.double({ min: -300, max: 300, noNaN: true }),
        (cam, dx, dy) => {
          const before = project(cam, cam.target);
          const after = project(panBy3d(cam, dx, dy), cam.target);
          expect(after.x - before.x).toBeCloseTo(dx, 6);
          expect(after.y - before.y).toBeCloseTo(dy, 6);
        },
      ),
      RUNS,
    );
  });
});

describe("the draughtsman's views", () => {
  const views = [
    ['top', 2, [0, 1]],
    ['front', 1, [0, 2]],
    ['side', 0, [1, 2]],
  ] as const;

  it('drop exactly the coordinate they look along, and show the other two as across and up', () => {
    fc.assert(
      fc.property(camera, point, coordinate, (cam, p, other) => {
        for (const [view, dropped, [across, upward]] of views) {
          const v = draughtsmanView(cam, view);
          expect(v.projection).toBe('orthographic');
          const q = [...p] as [number, number, number];
          q[dropped] = other;
          const [a, b] = [project(v, p), project(v, q)];
          expect(b.x).toBe(a.x);
          expect(b.y).toBe(a.y);
          // Across grows to the right, up grows up the screen (y down).
          const r = [...p] as [number, number, number];
          r[across] += 1;
          expect(project(v, r).x).toBeGreaterThan(a.x);
          const u = [...p] as [number, number, number];
          u[upward] += 1;
          expect(project(v, u).y).toBeLessThan(a.y);
        }
      }),
      RUNS,
    );
  });
});

describe('fitting points into the view', () => {
  const cloud = fc.array(point, { minLength: 1, maxLength: 30 });
  const padding = fc.integer({ min: 0, max: 45 });

  it('puts every point inside the view with the padding to spare, in either projection', () => {
    fc.assert(
      fc.property(camera, cloud, padding, (cam, points, pad) => {
        const fitted = fitOrbitCamera(cam, points, pad);
        expect([fitted.yaw, fitted.pitch, fitted.projection]).toEqual([
          cam.yaw,
          cam.pitch,
          cam.projection,
        ]);
        const to = projector(fitted);
        for (const p of points) {
          const s = to(p);
          expect(s.visible).toBe(true);
          expect(s.x).toBeGreaterThanOrEqual(pad - 1e-6);
          expect(s.x).toBeLessThanOrEqual(fitted.width - pad + 1e-6);
          expect(s.y).toBeGreaterThanOrEqual(pad - 1e-6);
          expect(s.y).toBeLessThanOrEqual(fitted.height - pad + 1e-6);
        }
      }),
      RUNS,
    );
  });

  it('fills the view orthographically: the extent touches the padding on one side at least', () => {
    fc.assert(
      fc.property(camera, cloud, padding, (cam, points, pad) => {
        const ortho = { ...cam, projection: 'orthographic' as const };
        const fitted = fitOrbitCamera(ortho, points, pad);
        const s = points.map(projector(fitted));
        const xs = s.map((p) => p.x);
        const ys = s.map((p) => p.y);
        const [w, h] = [Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys)];
        // Only sets that show at least a quarter of their box's half diagonal across, both
        // ways (narrower ones are shown as that wide, see fitOrbitCamera).
        const k = pixelsPerUnit(fitted);
        const lo = [0, 1, 2].map((i) => Math.min(...points.map((p) => p[i]!)));
        const hi = [0, 1, 2].map((i) => Math.max(...points.map((p) => p[i]!)));
        const radius = Math.hypot(...lo.map((x, i) => (hi[i]! - x) / 2));
        fc.pre(radius > 0 && w / 2 / k >= radius / 4 && h / 2 / k >= radius / 4);
        fc.pre(fitted.distance > 1e-3 && fitted.distance < 1e6);
        const touches =
          Math.abs(w - (fitted.width - 2 * pad)) < 1e-6 ||
          Math.abs(h - (fitted.height - 2 * pad)) < 1e-6;
        expect(touches).toBe(true);
      }),
      RUNS,
    );
  });

  it('stands back no farther than it must in perspective: some point reaches the padding', () => {
    fc.assert(
      fc.property(camera, cloud, padding, (cam, points, pad) => {
        const fitted = fitOrbitCamera({ ...cam, projection: 'perspective' }, points, pad);
        fc.pre(fitted.distance > 1e-3 && fitted.distance < 1e6);
        const s = points.map(projector(fitted));
        const [halfW, halfH] = [fitted.width / 2 - pad, fitted.height / 2 - pad];
        const reach = Math.max(
          ...s.map((p) =>
            Math.max(
              Math.abs(p.x - fitted.width / 2) / halfW,
              Math.abs(p.y - fitted.height / 2) / halfH,
            ),
          ),
        );
        // Unless what binds is not the width: the unit-ish sphere every view keeps around the
        // points (a quarter of their box's half diagonal), or the near plane (see fitOrbitCamera).
        const lo = [0, 1, 2].map((i) => Math.min(...points.map((p) => p[i]!)));
        const hi = [0, 1, 2].map((i) => Math.max(...points.map((p) => p[i]!)));
        const floor = Math.hypot(...lo.map((x, i) => (hi[i]! - x) / 2)) / 4;
        const focal = fitted.height / 2 / Math.tan(fitted.fov / 2);
        const sphere = (focal * floor) / Math.min(halfW, halfH);
        const nearest = Math.max(...s.map((p) => (floor - (p.depth - fitted.distance)) / 0.99));
        fc.pre(floor > 0 && fitted.distance > 1.001 * Math.max(sphere, nearest));
        expect(reach).toBeCloseTo(1, 6);
      }),
      RUNS,
    );
  });

  it('gives no points, one point or coincident points a finite view around them', () => {
    for (const points of [
      [],
      [[3, 4, 5]],
      [
        [1, 1, 1],
        [1, 1, 1],
      ],
      [[Number.NaN, 0, 0]],
    ] as Vec3[][]) {
      for (const projection of ['perspective', 'orthographic'] as const) {
        const fitted = fitOrbitCamera({ ...front, projection }, points);
        expect(Number.isFinite(fitted.distance) && fitted.distance > 0).toBe(true);
        expect(fitted.target.every(Number.isFinite)).toBe(true);
        const finite = points.find((p) => p.every(Number.isFinite));
        if (finite) {
          const s = project(fitted, finite);
          expect(s.x).toBeCloseTo(200, 9);
          expect(s.y).toBeCloseTo(150, 9);
        }
      }
    }
  });
});

describe('depth: nearer drawn over farther, and picking what is on top', () => {
  it('orders items farthest first, ties as given, non-finite depths first', () => {
    expect(paintersOrder([3, 10, 1, 10])).toEqual([1, 3, 0, 2]);
    expect(paintersOrder([1, Number.NaN, 2])).toEqual([1, 2, 0]);
    fc.assert(
      fc.property(camera, fc.array(point, { maxLength: 20 }), (cam, points) => {
        const to = projector(cam);
        const depths = points.map((p) => to(p).depth);
        const order = paintersOrder(depths);
        expect([...order].sort((a, b) => a - b)).toEqual(points.map((_, i) => i));
        for (let i = 1; i < order.length; i++)
          expect(depths[order[i]!]!).toBeLessThanOrEqual(depths[order[i - 1]!]!);
      }),
      RUNS,
    );
  });

  it('picks the nearer of two overlapping handles under the pointer, else the nearest in reach', () => {
    const at = (x: number, y: number, depth: number, visible = true): ScreenPoint => ({
      x,
      y,
      depth,
      visible,
    });
    const far = at(100, 100, 50);
    const near = at(104, 100, 10);
    // Both discs (radius 8) cover the pointer at 101: the nearer, drawn on top, wins.
    expect(pickNearest([far, near], 101, 100, 20, 8)).toBe(1);
    // Only the far one covers the pointer at 93 (near is 11 px away): it wins.
    expect(pickNearest([far, near], 93, 100, 20, 8)).toBe(0);
    // Neither covers it: the nearest on screen within reach.
    expect(pickNearest([far, near], 100, 115, 20, 8)).toBe(0);
    expect(pickNearest([far, near], 300, 300, 20, 8)).toBe(-1);
    expect(pickNearest([at(100, 100, 1, false)], 100, 100, 20, 8)).toBe(-1);
  });
});

describe('perspective near the eye', () => {
  it('hides points behind the near plane and clips segments to what is in front', () => {
    expect(project(front, [0, -20, 0]).visible).toBe(false);
    expect(project(draughtsmanView(front, 'front'), [0, -20, 0]).visible).toBe(true);
    // A line along y from behind the eye (y = -20) to beyond the target (y = 5).
    const clipped = clipSegment(front, [1, -20, 0], [1, 5, 0]);
    expect(clipped).toBeDefined();
    const [a, b] = clipped!;
    expect(b).toEqual([1, 5, 0]);
    expect(project(front, a).depth).toBeCloseTo(0.01 * front.distance, 9);
    expect(clipSegment(front, [0, -30, 0], [0, -20, 0])).toBeUndefined();
    expect(clipSegment(front, [0, 0, 0], [0, 5, 0])).toEqual([
      [0, 0, 0],
      [0, 5, 0],
    ]);
  });
});
