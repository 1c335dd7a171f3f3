/**
 * The scene kit's pure pieces: one URL shape for every scene's parser, the curve scenes' one
 * reading of a URL, t read alike everywhere, the one Play loop's arithmetic, and the blending
 * scene's two figures as stores of one state.
 */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { convertGeometry } from '../../src/math';
import { createStore } from '../../src/ui/kit/store';
import { readParameter } from '../../src/ui/kit/urlState';
import { parseCurveScene } from '../../src/ui/parts/curveScene';
import { advance } from '../../src/ui/parts/player';
import { parseBernsteinParams } from '../../src/ui/scenes/bernstein/state';
import { parseBezierParams } from '../../src/ui/scenes/bezier/options';
import { SCENE_PARSERS } from '../../e2e/urlFuzzCases';
import { figureStore } from '../../src/ui/scenes/blending/linkedStores';
import type { BlendingState } from '../../src/ui/scenes/blending/state';
import { parseBlendingParams } from '../../src/ui/scenes/blending/state';
import { parseChainParams } from '../../src/ui/scenes/continuity/chainUrl';
import { parseCubicParams } from '../../src/ui/scenes/cubic/state';

const q = (s: string): URLSearchParams => new URLSearchParams(s);

describe("every scene's URL", () => {
  it('reads into one shape, { value, messages }, silent for an empty URL', () => {
    for (const [scene, parse] of Object.entries(SCENE_PARSERS)) {
      const parsed = parse(q(''));
      expect(Object.keys(parsed).sort(), scene).toEqual(['messages', 'value']);
      expect(parsed.messages, scene).toEqual([]);
    }
  });

  it('reads t from 0 to its end alike in every scene, naming what it refused', () => {
    const messages: string[] = [];
    expect(readParameter(q('t=0.25'), 't', 1, messages)).toBe(0.25);
    expect(readParameter(q('t=-0'), 't', 1, messages)).toBe(0);
    expect(readParameter(q('t=2.5'), 't', 3, messages)).toBe(2.5);
    expect(readParameter(q(''), 't', 1, messages)).toBeUndefined();
    expect(messages).toEqual([]);
    for (const bad of ['2', 'NaN', '0x1', '', '1e999']) {
      const said: string[] = [];
      expect(readParameter(q(`t=${bad}`), 't', 1, said), bad).toBeUndefined();
      expect(said, bad).toEqual([`t=“${bad}” was ignored: t is a number from 0 to 1.`]);
    }
    expect(parseCubicParams(q('t=2')).messages).toEqual(parseBernsteinParams(q('t=2')).messages);
    // Along the default chain of two segments, t runs to 2.
    expect(parseChainParams(q('t=4')).messages).toEqual([
      't=“4” was ignored: t is a number from 0 to 2.',
    ]);
  });
});

describe('the single-curve scenes read a URL one way (app and embed)', () => {
  const G = '0,0;5,0;3,9;3,-9';
  it('hermite reads no basis: G is Hermite by definition', () => {
    const parsed = parseCurveScene('hermite', q(`basis=bezier&g=${G}`));
    expect(parsed.messages).toEqual([]);
    expect(parsed.value.basis).toBe('hermite');
    expect(parsed.value.geometry).toEqual([
      [0, 0],
      [5, 0],
      [3, 9],
      [3, -9],
    ]);
  });
  it('bezier shows a Hermite G as the same curve’s Bezier points, and says so', () => {
    const parsed = parseCurveScene('bezier', q(`basis=hermite&g=${G}`));
    expect(parsed.value.basis).toBe('bezier');
    expect(parsed.value.geometry).toEqual([
      [0, 0],
      [1, 3],
      [4, 3],
      [5, 0],
    ]);
    expect(parsed.messages).toEqual([
      'The geometry was given in Hermite terms; it is shown as the same curve’s Bezier points.',
    ]);
    // No G given: nothing was converted, nothing to say.
    expect(parseCurveScene('bezier', q('basis=hermite')).messages).toEqual([]);
  });
  it('the lab keeps the basis it is given', () => {
    const parsed = parseCurveScene('lab', q(`basis=hermite&g=${G}&t=0.5`));
    expect(parsed.value).toMatchObject({ basis: 'hermite', t: 0.5 });
    expect(parsed.messages).toEqual([]);
  });
  it('the Bezier scene adds its own display to the curve', () => {
    const parsed = parseBezierParams(q('hull=0&casteljau=0&tangents=full&velocity=1'));
    expect(parsed.value).toMatchObject({
      basis: 'bezier',
      showHull: false,
      casteljau: false,
      tangents: 'full',
      showVelocity: true,
    });
    expect(parseBezierParams(q('hull=maybe')).messages).toHaveLength(1);
  });
});

describe('the one Play loop', () => {
  it('advances by dt/seconds of a unit, to 4 decimals, and starts again past the end', () => {
    // The curve's t: 4 s from 0 to 1.
    expect(advance(0.3, 0.05, 4, 1, 1)).toBe(0.3125);
    expect(advance(0.99, 0.1, 4, 1, 1)).toBeCloseTo(0.015, 12);
    // t along a chain of 3: one segment every 2.5 s.
    expect(advance(2.9, 0.5, 2.5, 1, 3)).toBeCloseTo(0.1, 12);
    expect(advance(1.5, 0.5, 2.5, 1, 3)).toBe(1.7);
    // u round the circle: 6 s a turn.
    const TAU = 2 * Math.PI;
    expect(advance(1, 0.06, 6, TAU, TAU)).toBe(Math.round((1 + (0.06 / 6) * TAU) * 1e4) / 1e4);
    expect(advance(TAU - 0.001, 0.06, 6, TAU, TAU)).toBeCloseTo(0.06 * (TAU / 6) - 0.001, 12);
    // The first frame of a play (dt 0) stays put.
    expect(advance(0.5, 0, 4, 1, 1)).toBe(0.5);
  });
});

describe("the blending scene's two figures", () => {
  // The store asks for an animation frame; Node has none: frames run when the test says.
  let frames: (() => void)[] = [];
  beforeEach(() => {
    frames = [];
    vi.stubGlobal('requestAnimationFrame', (fn: () => void) => frames.push(fn));
    vi.stubGlobal('cancelAnimationFrame', () => undefined);
  });
  afterEach(() => vi.unstubAllGlobals());
  const frame = (): void => frames.splice(0).forEach((fn) => fn());

  it('follow each other in one state: G converted, t copied, the edited basis recorded', () => {
    const root = createStore<BlendingState>(parseBlendingParams(q('')).value);
    const [hermite, bezier] = [figureStore(root, 0), figureStore(root, 1)];
    const heard: string[] = [];
    hermite.subscribe(() => heard.push('hermite'));
    bezier.subscribe(() => heard.push('bezier'));
    const g = bezier.get().geometry;
    const moved = g.map((p, i) => (i === 1 ? ([p[0] + 1, p[1]] as const) : p));
    bezier.set((s) => ({ ...s, geometry: moved as unknown as typeof g }));
    expect(root.get().edited).toBe('bezier');
    expect(hermite.get().geometry).toEqual(convertGeometry('bezier', 'hermite', moved as never));
    hermite.set((s) => ({ ...s, t: 0.75 }));
    expect(bezier.get().t).toBe(0.75);
    // t alone leaves G and the edited basis be.
    expect(root.get().edited).toBe('bezier');
    frame();
    expect(heard.sort()).toEqual(['bezier', 'hermite']);
    // A store's listeners hear only the frames that changed its figure.
    heard.length = 0;
    root.set({ ...root.get(), edited: 'hermite' });
    frame();
    expect(heard).toEqual([]);
  });
});
