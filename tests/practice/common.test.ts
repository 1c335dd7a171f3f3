/**
 * What every kind promises: numbers within the hand-friendly bound, a checker that accepts
 * every way of writing the answer and rejects every single-cell slip, the same exercise for
 * the same seed, TeX that KaTeX typesets, and a "See it live" link that the scene's own URL
 * reader takes without a complaint and shows in the exercise's state.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import katex from 'katex';
import type { Exercise, KindId } from '../../src/practice';
import { KIND_IDS, MAX_SEED, generateExercise, givensKey, initiallyOpen } from '../../src/practice';
import { drawDiagnostics } from '../../src/practice/draw';
import { parseCubicParams } from '../../src/ui/scenes/cubic/state';
import { parseConstraintsParams } from '../../src/ui/scenes/constraints/urlParams';
import { slotsParam } from '../../src/ui/scenes/constraints/constraintSet';
import { parseCurveParams } from '../../src/ui/kit/urlState';
import { parseBezierDisplay } from '../../src/ui/scenes/bezier/options';
import { parseBernsteinParams } from '../../src/ui/scenes/bernstein/state';
import { parseChainParams } from '../../src/ui/scenes/continuity/chainUrl';
import { sceneEntry } from '../../src/ui/scenes/catalog';
import { RUNS } from '../math/support';
import { expectAllFriendly, expectCheckerExact } from './support';

const seeds = fc.integer({ min: 0, max: MAX_SEED });

/** Every TeX string of an exercise: display TeX, and the `$…$` spans of its sentences. */
function texOf(e: Exercise): string[] {
  const inline = (text: string) => (text.match(/\$[^$]+\$/g) ?? []).map((s) => s.slice(1, -1));
  const parts = e.parts.flatMap((p) => [
    p.answerTex,
    ...inline(p.prompt),
    ...(p.kind === 'grid' ? [p.lhsTex] : []),
    ...(p.kind === 'choice' ? p.options.flatMap((o) => inline(o.label)) : []),
    ...(p.kind === 'match' ? inline(p.hint) : []),
  ]);
  return [
    ...inline(e.prompt),
    ...e.givens.map((g) => g.tex),
    ...parts,
    ...e.solution.steps.flatMap((s) => [...inline(s.text), ...(s.tex ? [s.tex] : [])]),
    e.solution.answerTex,
  ];
}

/** The live link read back by the scene's own URL parser: no messages, the exercise's state. */
function expectLiveState(e: Exercise): void {
  const { scene, params } = e.live;
  expect(params.scene).toBe(scene);
  expect(sceneEntry(scene)).toBeDefined();
  const url = new URLSearchParams(params);
  const d = e.data;
  const numbers = (m: readonly (readonly { toNumber(): number }[])[]) =>
    m.map((row) => row.map((x) => x.toNumber()));
  switch (scene) {
    case 'cubic': {
      const parsed = parseCubicParams(url);
      expect(parsed.messages).toEqual([]);
      if (d.kind !== 'power-basis') throw new Error(d.kind);
      expect(parsed.value.c).toEqual(numbers(d.c));
      expect(parsed.value.t).toBe(d.t.toNumber());
      return;
    }
    case 'constraints': {
      const parsed = parseConstraintsParams(url);
      expect(parsed.messages).toEqual([]);
      expect(slotsParam(parsed.value.slots)).toBe(params.c);
      return;
    }
    case 'bernstein': {
      const parsed = parseBernsteinParams(url);
      expect(parsed.messages).toEqual([]);
      if (d.kind !== 'bernstein') throw new Error(d.kind);
      expect([parsed.value.n, parsed.value.focus, parsed.value.t]).toEqual([
        d.n,
        d.i,
        d.t.toNumber(),
      ]);
      return;
    }
    case 'continuity': {
      const parsed = parseChainParams(url);
      expect(parsed.messages).toEqual([]);
      if (d.kind !== 'continuity') throw new Error(d.kind);
      expect(parsed.value.level).toBe(params.level);
      // The scene holds its level by moving points; here nothing needs to move.
      expect(parsed.value.segments.map((g) => g.map((p) => [...p]))).toEqual([
        numbers(d.first),
        numbers(d.second),
      ]);
      return;
    }
    default: {
      // hermite, blending, bezier, lab: the curve contract of PRODUCT.md.
      const parsed = parseCurveParams(url);
      expect(parsed.messages).toEqual([]);
      if (scene === 'bezier') expect(parseBezierDisplay(url).messages).toEqual([]);
      if ('t' in d && d.t !== undefined && typeof d.t === 'object')
        expect(parsed.value.t).toBe(d.t.toNumber());
      const g = 'g' in d ? d.g : 'target' in d ? d.target : undefined;
      if (g !== undefined) expect(parsed.value.geometry?.map((p) => [...p])).toEqual(numbers(g));
    }
  }
}

describe.each(KIND_IDS as KindId[])('%s', (kind) => {
  it('is hand-friendly, checked exactly, and the same exercise for the same seed (1000 seeds)', () => {
    const before = drawDiagnostics.fallbacks;
    fc.assert(
      fc.property(seeds, (seed) => {
        const e = generateExercise(kind, seed);
        expect(e.kind).toBe(kind);
        expect(e.seed).toBe(seed);
        expectAllFriendly(e);
        expectCheckerExact(e);
        expect(givensKey(generateExercise(kind, seed))).toBe(givensKey(e));
      }),
      RUNS,
    );
    // No seed ran out of proposals and fell back to the fixed exercise.
    expect(drawDiagnostics.fallbacks).toBe(before);
  });

  it('links "See it live" to a scene that reads the exercise’s state without a complaint (1000 seeds)', () => {
    fc.assert(
      fc.property(seeds, (seed) => expectLiveState(generateExercise(kind, seed))),
      RUNS,
    );
  });

  it('has TeX that KaTeX typesets, labelled cells, parts with distinct ids (60 seeds)', () => {
    for (let seed = 0; seed < 60; seed++) {
      const e = generateExercise(kind, seed);
      for (const tex of texOf(e)) {
        expect(
          () => katex.renderToString(tex, { throwOnError: true, strict: 'error' }),
          tex,
        ).not.toThrow();
      }
      const ids = e.parts.map((p) => p.id);
      expect(new Set(ids).size).toBe(ids.length);
      expect(initiallyOpen(e).length).toBeGreaterThan(0);
      const labels = e.parts.flatMap((p) =>
        p.kind === 'grid' ? p.cells.flat().map((c) => c.label) : [],
      );
      expect(new Set(labels).size).toBe(labels.length);
      labels.forEach((label) => expect(label).toMatch(/\S/));
      expect(e.title).toMatch(/\S/);
      expect(e.solution.steps.length).toBeGreaterThan(0);
      // Every given is in a data-matrix element: names are plain identifiers.
      e.givens.forEach((g) => expect(g.name).toMatch(/^[A-Za-z][A-Za-z0-9]*$/));
    }
  });
});
