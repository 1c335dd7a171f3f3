/** The movement-paths scene's pure core: its path kept C1, its URL, and the two rides. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Vec3 } from '../../src/math';
import { pathJet, spacePath } from '../../src/math';
import { defaultFlightPath } from '../../src/math/spacePath';
import type { PathJoint } from '../../src/ui/scenes/paths/pathState';
import {
  defaultJoints,
  defaultPathsState,
  handleLabel,
  handlePosition,
  handleRole,
  moveHandle,
  parsePathsParams,
  pathOf,
  pathsParams,
  segmentsOf,
} from '../../src/ui/scenes/paths/pathState';
import { quote } from '../../src/ui/kit/urlState';
import { DARK_THEME, LIGHT_THEME } from '../../src/render/palette';
import { pathHandles } from '../../src/ui/scenes/paths/pathFigure';
import {
  RIDE_SECONDS,
  equalSteps,
  glyphAt,
  measuredSpeed,
  rideDistance,
  speedProfile,
} from '../../src/ui/scenes/paths/ride';

const q = (s: string) => new URLSearchParams(s);
const small = fc.integer({ min: -40, max: 40 }).map((k) => k / 4);
const vec: fc.Arbitrary<Vec3> = fc.tuple(small, small, small);
const joint: fc.Arbitrary<PathJoint> = fc.record({ point: vec, handle: vec });
const joints = fc
  .array(joint, { minLength: 2, maxLength: 8 })
  .filter((js) => spacePath(segmentsOf(js)).length > 1e-6);

describe('the path', () => {
  it('opens as the math core’s default flight', () => {
    const segments = segmentsOf(defaultJoints());
    expect(segments).toEqual(defaultFlightPath());
  });

  it('numbers its handles P1 … P(3n) along the loop, joints at P1, P4, P7, …', () => {
    const js = defaultJoints();
    expect(handleRole(0, 4)).toEqual({ joint: 0, role: 'joint' });
    expect(handleRole(3, 4)).toEqual({ joint: 1, role: 'joint' });
    expect(handleRole(4, 4)).toEqual({ joint: 1, role: 'out' });
    expect(handleRole(2, 4)).toEqual({ joint: 1, role: 'in' });
    expect(handleRole(11, 4)).toEqual({ joint: 0, role: 'in' });
    expect(handleLabel(3)).toBe('P4');
    // The handles are the segments' control points: P(3k+1) … P(3k+4) is segment k.
    const segments = segmentsOf(js);
    segments.forEach((s, k) => {
      for (let r = 0; r < 4; r++)
        expect(handlePosition(js, (3 * k + r) % (3 * js.length))).toEqual(s.geometry[r]);
    });
  });

  it('stays C1 at every joint whatever is dragged where (P5 = 2·P4 − P3)', () => {
    fc.assert(
      fc.property(joints, fc.nat(), vec, (js, pick, to) => {
        const i = pick % (3 * js.length);
        const next = moveHandle(js, i, to);
        expect(handlePosition(next, i)).toEqual(to);
        const segments = segmentsOf(next);
        segments.forEach((s, k) => {
          const after = segments[(k + 1) % segments.length]!;
          // In all three coordinates: the point and the velocity 3(P4 − P3) = 3(P5 − P4) agree.
          const [, , p3, p4] = s.geometry;
          const [p4b, p5] = after.geometry;
          for (let c = 0; c < 3; c++) {
            expect(p4b[c]).toBe(p4[c]);
            expect(p5[c]! - p4b[c]!).toBeCloseTo(p4[c]! - p3[c]!, 9);
          }
        });
      }),
    );
  });

  it('moves a joint with its handles, and a handle’s mirror through the joint', () => {
    const js = defaultJoints();
    const moved = moveHandle(js, 3, [0, 0, 0]);
    expect(moved[1]!.handle).toEqual(js[1]!.handle);
    const turned = moveHandle(js, 4, [10, 0, 5]);
    expect(handlePosition(turned, 4)).toEqual([10, 0, 5]);
    const j = turned[1]!.point;
    expect(handlePosition(turned, 2)).toEqual([2 * j[0] - 10, 2 * j[1], 2 * j[2] - 5]);
  });
});

describe('the URL', () => {
  it('round-trips the path, the time and the toggles', () => {
    fc.assert(
      fc.property(
        joints,
        fc.integer({ min: 0, max: 1000 }),
        fc.boolean(),
        fc.boolean(),
        fc.boolean(),
        (js, k, frame, steps, views) => {
          const s = {
            ...defaultPathsState(),
            joints: js,
            at: k / 1000,
            showFrame: frame,
            showSteps: steps,
            threeViews: views,
          };
          const r = parsePathsParams(q(new URLSearchParams(pathsParams(s)).toString()));
          expect(r.messages).toEqual([]);
          expect(r.value).toEqual(s);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('refuses each bad part politely, names and quotes it, and keeps the defaults', () => {
    const base = defaultPathsState();
    const cases: [string, string][] = [
      [
        'path=1,2,3;4,5,6,7,8,9',
        'path=“1,2,3;4,5,6,7,8,9” was ignored: joint 1 is not six numbers x,y,z,dx,dy,dz.',
      ],
      ['path=0,0,0,1,0,0', 'path=“0,0,0,1,0,0” was ignored: the path needs 2 to 8 joints'],
      ['path=0,0,0,0,0,0;0,0,0,0,0,0', 'the path has no length to ride.'],
      ['path=0,0,0,1,0,0;2e6,0,0,1,0,0', 'joint 2 lies beyond ±1,000,000.'],
      ['path=0,0,0,1,0,0;999999,0,0,2,0,0', 'a handle of joint 2 reaches beyond'],
      ['path=0,0,0,NaN,0,0;1,1,1,1,1,1', 'joint 1 is not six numbers'],
      ['at=1.5', 'at=“1.5” was ignored'],
      ['at=0x1', 'at=“0x1” was ignored'],
      ['frame=yes', 'frame=“yes” was ignored: it is 1 (show the Frenet frame) or 0.'],
      ['steps=2', 'steps=“2” was ignored'],
      ['views=true', 'views=“true” was ignored'],
    ];
    for (const [query, said] of cases) {
      const r = parsePathsParams(q(query));
      expect(r.messages, query).toHaveLength(1);
      expect(r.messages[0], query).toContain(said);
      expect(r.value, query).toEqual(base);
    }
    const long = parsePathsParams(q(`path=${'1,'.repeat(2000)}`));
    expect(long.messages[0]).toContain('far too long');
  });

  it('refuses any bad value of one key alone, naming and quoting it, and applies the rest', () => {
    const valid = {
      path: '0,0,1,1,1,0;4,0,2,0,2,1;2,4,3,-2,0,0',
      at: '0.5',
      frame: '1',
      steps: '0',
      views: '1',
    };
    const good = parsePathsParams(q(new URLSearchParams(valid).toString()));
    expect(good.messages).toEqual([]);
    const bad = fc.oneof(
      fc.string({ unit: 'binary', maxLength: 40 }),
      fc.constantFrom(
        'NaN',
        'Infinity',
        '1e999',
        '',
        ' ',
        '0x1',
        '<script>',
        '1,2;3,4',
        '2',
        '-0.1',
      ),
    );
    fc.assert(
      fc.property(fc.constantFrom(...Object.keys(valid)), bad, (key, value) => {
        const params = new URLSearchParams(valid);
        params.set(key, value);
        const parsed = parsePathsParams(params);
        if (parsed.messages.length === 0) return; // a value that happens to be valid ("0")
        expect(parsed.messages).toHaveLength(1);
        expect(parsed.messages[0]).toContain(`${key}=`);
        expect(parsed.messages[0]).toContain(quote(value));
        // The refused key falls back to its default; every other key keeps its value.
        const base = defaultPathsState();
        const field = {
          path: 'joints',
          at: 'at',
          frame: 'showFrame',
          steps: 'showSteps',
          views: 'threeViews',
        }[key] as keyof typeof base;
        expect(parsed.value).toEqual({ ...good.value, [field]: base[field] });
      }),
      { numRuns: 500 },
    );
  });

  it('builds each joints array’s path once, as the math core’s spacePath does', () => {
    const js = defaultJoints();
    expect(pathOf(js)).toBe(pathOf(js));
    const core = spacePath(segmentsOf(js));
    const ours = pathOf(js);
    expect(ours.length).toBe(core.length);
    expect([...ours.offsets]).toEqual([...core.offsets]);
    expect(ours.segments).toEqual(core.segments);
    // A joint moved: the two segments away from it keep their tables.
    const moved = moveHandle(js, 3, [4, -2, 2.5]);
    expect(pathOf(moved).tables[2]).toBe(ours.tables[2]);
    expect(pathOf(moved).tables[0]).not.toBe(ours.tables[0]);
  });
});

describe('the two rides', () => {
  const path = pathOf(defaultJoints());
  const n = path.segments.length;

  it('constant speed: the measured speed is the loop’s length over its time, everywhere', () => {
    for (let i = 0; i <= 200; i++) {
      const v = measuredSpeed(path, 'constant-speed', i / 200);
      expect(Math.abs(v / (path.length / RIDE_SECONDS) - 1)).toBeLessThan(1e-6);
    }
  });

  it('constant dt: the measured speed is n·|Q′(u)| / T, and it varies', () => {
    const speeds: number[] = [];
    for (let i = 1; i < 200; i++) {
      const phi = i / 200;
      const v = pathJet(path, n * phi).velocity;
      const expected = (n * Math.hypot(...v)) / RIDE_SECONDS;
      const measured = measuredSpeed(path, 'constant-dt', phi);
      // A difference quotient over ±10⁻⁴ of the loop: second order off a joint (at one, where
      // only C1 holds, it averages two sides).
      if (Math.abs(phi * n - Math.round(phi * n)) > 1e-3)
        expect(Math.abs(measured / expected - 1)).toBeLessThan(1e-5);
      speeds.push(measured);
    }
    expect(Math.max(...speeds) / Math.min(...speeds)).toBeGreaterThan(2);
    const profile = speedProfile(path, 201);
    expect(profile[100]).toBeCloseTo(
      (n * Math.hypot(...pathJet(path, n / 2).velocity)) / RIDE_SECONDS,
      12,
    );
  });

  it('both cover the loop in the same time, and equal time steps are equal distances at constant speed only', () => {
    for (const mode of ['constant-dt', 'constant-speed'] as const) {
      expect(rideDistance(path, mode, 0)).toBe(0);
      expect(rideDistance(path, mode, 1)).toBeCloseTo(path.length, 9);
    }
    const gaps = (mode: 'constant-dt' | 'constant-speed') => {
      const d = Array.from({ length: 25 }, (_, i) => rideDistance(path, mode, i / 24));
      return d.slice(1).map((x, i) => x - d[i]!);
    };
    const even = gaps('constant-speed');
    for (const g of even) expect(g).toBeCloseTo(path.length / 24, 6);
    const uneven = gaps('constant-dt');
    expect(Math.max(...uneven) / Math.min(...uneven)).toBeGreaterThan(1.5);
    // The beads: where the rides are at equal steps of time, to a thousandth of the loop.
    for (const mode of ['constant-dt', 'constant-speed'] as const) {
      const beads = equalSteps(path, mode, 24);
      expect(beads).toHaveLength(24);
      beads.forEach((b, i) => {
        const exact = glyphAt(path, mode, i / 24).sample.point;
        expect(Math.hypot(b[0] - exact[0], b[1] - exact[1], b[2] - exact[2])).toBeLessThan(
          path.length / 1000,
        );
      });
    }
  });

  it('turns the dart upright along the tangent (not by the Frenet normal)', () => {
    for (let i = 0; i < 50; i++) {
      const g = glyphAt(path, 'constant-speed', i / 50);
      const t = g.sample.frame.tangent;
      expect(t.defined).toBe(true);
      if (!t.defined || !g.pose) continue;
      for (let c = 0; c < 3; c++) expect(g.pose.forward[c]).toBeCloseTo(t.value[c]!, 9);
      // Its right is level with the ground.
      expect(g.pose.right[2]).toBeCloseTo(0, 9);
    }
  });
});

describe('the path’s handles in the 3D view', () => {
  it('keep the handle objects of every joint a move left alone', () => {
    const theme = { current: () => LIGHT_THEME, projector: () => false, onChange: () => () => {} };
    const joints = defaultPathsState().joints;
    const first = pathHandles(joints, theme);
    const before = { joints, theme: LIGHT_THEME, handles: first };
    // P4 is joint 1 (the lecture's numbering): it and its two handles, P5 and P3, move.
    const moved = moveHandle(joints, 3, [1, 2, 3]);
    const next = pathHandles(moved, theme, before);
    const kept = next.map((h, i) => (h === first[i] ? h.label : '')).filter(Boolean);
    expect(next.filter((h, i) => h !== first[i]).map((h) => h.label)).toEqual(['P3', 'P4', 'P5']);
    expect(kept).toHaveLength(first.length - 3);
    expect(next[3]!.position).toEqual([1, 2, 3]);
    expect(next[3]!.description).toBe('P4, a joint, at (1, 2, 3)');
    // Another theme: every handle is new (its colours).
    const dark = { ...theme, current: () => DARK_THEME };
    expect(pathHandles(moved, dark, before).some((h, i) => h === next[i])).toBe(false);
  });
});
