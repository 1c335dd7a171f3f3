/**
 * A second reader of the worked solutions: what a student reads, the TeX of each step, is read
 * back into exact numbers and checked against the givens by the lecture's rules, worked out
 * here in Rational arithmetic (not by the generators' code). The answers' own checks (every
 * cell against an independent recomputation) are in the kinds' tests; this one checks the
 * steps between: T(t), the weights, each de Casteljau point, A and M = A⁻¹, and that the
 * result a solution arrives at, and its answer box, are the cells the student fills in.
 * Seeds 0…199 of every kind, and by hand for power-basis, hermite and de Casteljau in the
 * e2e spec and the kinds' tests.
 */
import { describe, expect, it } from 'vitest';
import { Rational } from '../../src/math';
import type { Exercise, KindId } from '../../src/practice';
import { KIND_IDS, generateExercise } from '../../src/practice';

const SEEDS = 200;
const r = (n: number, d = 1): Rational => Rational.of(n, d);
type Row = readonly Rational[];

// ---- reading TeX back into numbers --------------------------------------------------------

/** One number as the solutions write it: 3, -3, \frac{a}{b}, -\tfrac{a}{b}. */
function texValue(tex: string): Rational {
  const s = tex.replace(/\\[,;!: ]|\\quad/g, '').trim();
  const frac = /^(-?)\\[td]?frac\{(-?\d+)\}\{(\d+)\}$/.exec(s);
  if (frac) return Rational.of(BigInt(frac[2]!), BigInt(frac[3]!)).mul(r(frac[1] ? -1 : 1));
  if (/^-?\d+$/.test(s)) return Rational.of(BigInt(s));
  throw new Error(`not a number: ${tex}`);
}

/** Splits at `sep` outside braces and environments. */
function splitTop(tex: string, sep: string): string[] {
  const out: string[] = [];
  let depth = 0;
  let start = 0;
  for (let i = 0; i < tex.length; i++) {
    if (tex.startsWith('\\begin', i) || tex.startsWith('\\left', i)) depth++;
    else if (tex.startsWith('\\end', i) || tex.startsWith('\\right', i)) depth--;
    else if (tex[i] === '{') depth++;
    else if (tex[i] === '}') depth--;
    if (depth === 0 && tex.startsWith(sep, i)) {
      out.push(tex.slice(start, i));
      start = i + sep.length;
      i = start - 1;
    }
  }
  out.push(tex.slice(start));
  return out;
}

/** The rows of the last bmatrix in `tex`. */
function lastMatrix(tex: string): Row[] {
  const at = tex.lastIndexOf('\\begin{bmatrix}');
  const body = tex.slice(at + '\\begin{bmatrix}'.length, tex.indexOf('\\end{bmatrix}', at));
  return splitTop(body, '\\\\').map((row) => splitTop(row, '&').map(texValue));
}

/** What follows the last top-level `=`: a point (x, y) or one number. */
function result(tex: string): Row {
  const rhs = splitTop(tex, '=').at(-1)!.trim();
  if (rhs.includes('\\begin{bmatrix}')) return lastMatrix(rhs).flat();
  const point = /^\((.*)\)$/.exec(rhs);
  return point ? splitTop(point[1]!, ',').map(texValue) : [texValue(rhs)];
}

/** The rows of a step's aligned block (or the step as one row). */
function rows(tex: string): string[] {
  const body = /^\\begin\{aligned\}([\s\S]*)\\end\{aligned\}$/.exec(tex.trim())?.[1];
  return body === undefined ? [tex] : splitTop(body, '\\\\');
}

const stepTex = (e: Exercise, i: number): string => e.solution.steps[i]!.tex ?? '';
const stepResults = (e: Exercise, i: number): Row[] => rows(stepTex(e, i)).map(result);

// ---- the lecture's rules, worked out here ------------------------------------------------

const powerRow = (t: Rational, k: 0 | 1 | 2): Row =>
  [
    [t.pow(3), t.pow(2), t, r(1)],
    [r(3).mul(t.pow(2)), r(2).mul(t), r(1), r(0)],
    [r(6).mul(t), r(2), r(0), r(0)],
  ][k]!;
const dot = (a: Row, b: Row): Rational => a.reduce((s, x, i) => s.add(x.mul(b[i]!)), r(0));
const column = (m: readonly Row[], j: number): Row => m.map((row) => row[j]!);
const times = (row: Row, m: readonly Row[]): Row => m[0]!.map((_, j) => dot(row, column(m, j)));
const lerp = (a: Row, b: Row, t: Rational): Row =>
  a.map((x, i) => r(1).sub(t).mul(x).add(t.mul(b[i]!)));
const combine = (terms: readonly [number, Row][]): Row =>
  terms[0]![1].map((_, j) => terms.reduce((s, [c, p]) => s.add(r(c).mul(p[j]!)), r(0)));
const M_H = [
  [2, -2, 1, 1],
  [-3, 3, -2, -1],
  [0, 0, 1, 0],
  [1, 0, 0, 0],
].map((row) => row.map((x) => r(x)));

function binomial(n: number, k: number): number {
  let c = 1;
  for (let i = 1; i <= k; i++) c = (c * (n - k + i)) / i;
  return c;
}

const same = (a: readonly Row[], b: readonly Row[]): void =>
  expect(a.map((row) => row.map(String))).toEqual(b.map((row) => row.map(String)));

/** Each kind's steps against the rules; `e.data` holds the givens as the prompt shows them. */
const READERS: Readonly<Record<KindId, (e: Exercise) => void>> = {
  'power-basis'(e) {
    if (e.data.kind !== 'power-basis') throw new Error(e.kind);
    const { c, t } = e.data;
    same([result(stepTex(e, 0))], [powerRow(t, 0)]);
    same(
      stepResults(e, 1),
      [0, 1].map((j) => [dot(powerRow(t, 0), column(c, j))]),
    );
    same([result(stepTex(e, 2))], [powerRow(t, 1)]);
    same(
      stepResults(e, 3),
      [0, 1].map((j) => [dot(powerRow(t, 1), column(c, j))]),
    );
  },
  'constraint-row'(e) {
    if (e.data.kind !== 'constraint-row') throw new Error(e.kind);
    same([result(stepTex(e, 1))], [powerRow(e.data.t, e.data.derivative)]);
  },
  'basis-matrix'(e) {
    if (e.data.kind !== 'basis-matrix') throw new Error(e.kind);
    const a = e.data.constraints.map((c) => powerRow(c.t, c.derivative));
    same(lastMatrix(stepTex(e, 0)), a);
    if (e.data.singular) return;
    // M as the solution states it: A·M = I, exactly.
    const mStep = e.solution.steps.findIndex((s) => s.tex?.startsWith('\\mathbf{M} = '));
    const m = lastMatrix(stepTex(e, mStep));
    same(
      a.map((row) => times(row, m)),
      a.map((_, i) => a.map((__, j) => r(i === j ? 1 : 0))),
    );
  },
  'hermite-point'(e) {
    if (e.data.kind !== 'hermite-point') throw new Error(e.kind);
    const { g, t } = e.data;
    const w = times(powerRow(t, 0), M_H);
    same([result(stepTex(e, 1))], [w]);
    same([result(rows(stepTex(e, 2)).at(-1)!)], [times(w, g)]);
  },
  'hermite-weights'(e) {
    if (e.data.kind !== 'hermite-weights') throw new Error(e.kind);
    const w = times(powerRow(e.data.t, e.data.derivative), M_H);
    same(
      stepResults(e, 2),
      w.map((x) => [x]),
    );
  },
  'bezier-hermite'(e) {
    if (e.data.kind !== 'bezier-hermite') throw new Error(e.kind);
    const [p1, p2, p3, p4] = e.data.g as [Row, Row, Row, Row];
    if (e.data.direction === 'to-hermite') {
      const r1 = combine([
        [3, p2],
        [-3, p1],
      ]);
      const r4 = combine([
        [3, p4],
        [-3, p3],
      ]);
      same(stepResults(e, 0), [r1, r4]);
      same(lastMatrix(stepTex(e, 1)), [p1, p4, r1, r4]);
    } else {
      // G_h = [P1; P4; R1; R4]: P2 = P1 + R1/3, P3 = P4 - R4/3.
      const third = (p: Row, q: Row, s: 1 | -1): Row => p.map((x, i) => x.add(q[i]!.mul(r(s, 3))));
      same(stepResults(e, 0), [third(p1, p3, 1), third(p2, p4, -1)]);
    }
  },
  'de-casteljau'(e) {
    if (e.data.kind !== 'de-casteljau') throw new Error(e.kind);
    const { g, t } = e.data;
    const level1 = [0, 1, 2].map((i) => lerp(g[i]!, g[i + 1]!, t));
    const level2 = [0, 1].map((i) => lerp(level1[i]!, level1[i + 1]!, t));
    const q = lerp(level2[0]!, level2[1]!, t);
    same(stepResults(e, 0), level1);
    same(stepResults(e, 1), level2);
    same(stepResults(e, 2), [q]);
    // The check by the Bernstein weights arrives at the same point.
    same(stepResults(e, 3), [q]);
  },
  bernstein(e) {
    if (e.data.kind !== 'bernstein') throw new Error(e.kind);
    const { n, i, t } = e.data;
    const value = r(binomial(n, i))
      .mul(t.pow(i))
      .mul(
        r(1)
          .sub(t)
          .pow(n - i),
      );
    same(stepResults(e, 1), [[value]]);
    same(stepResults(e, 2), [[r(i, n)]]);
  },
  continuity(e) {
    if (e.data.kind !== 'continuity') throw new Error(e.kind);
    const [, p2, p3, p4] = e.data.first as [Row, Row, Row, Row];
    if (e.data.question === 'place') {
      const p6 = combine([
        [2, p4],
        [-1, p3],
      ]); // P5 + (P4 - P3) with P5 = P4
      same(stepResults(e, 0), [p6]);
      if (e.data.level === 'C2')
        same(stepResults(e, 1), [
          combine([
            [1, p2],
            [-2, p3],
            [1, p4],
            [2, p6],
            [-1, p4],
          ]),
        ]);
      return;
    }
    const [p5, p6, p7] = e.data.second as [Row, Row, Row];
    let read = 0;
    const told = e.solution.steps.flatMap((s) => splitTop(s.tex ?? '', ',\\quad'));
    // Whatever the steps state of the joint's velocities and accelerations is right.
    const v1 = combine([
      [3, p4],
      [-3, p3],
    ]);
    const v2 = combine([
      [3, p6],
      [-3, p5],
    ]);
    const a1 = combine([
      [6, p4],
      [-12, p3],
      [6, p2],
    ]);
    const a2 = combine([
      [6, p7],
      [-12, p6],
      [6, p5],
    ]);
    for (const [name, value] of [
      ["\\mathbf{Q}_1'(1)", v1],
      ["\\mathbf{Q}_2'(0)", v2],
      ["\\mathbf{Q}_1''(1)", a1],
      ["\\mathbf{Q}_2''(0)", a2],
    ] as const) {
      for (const item of told.filter((s) => s.trim().startsWith(name))) {
        same([result(item)], [value]);
        read++;
      }
    }
    // A joint that fails C0 still shows its velocities (the step says so).
    expect(read).toBeGreaterThanOrEqual(2);
  },
  matching(e) {
    if (e.data.kind !== 'matching') throw new Error(e.kind);
    same(lastMatrix(stepTex(e, e.solution.steps.length - 1)), e.data.target);
  },
};

describe('the worked solutions, read by a second reader', () => {
  for (const kind of KIND_IDS) {
    it(`${kind}: every step's numbers follow from the givens, exactly (${SEEDS} seeds)`, () => {
      for (let seed = 0; seed < SEEDS; seed++) READERS[kind](generateExercise(kind, seed));
    });
  }

  it('arrives at the cells the student fills in: the answer box holds each grid as laid out', () => {
    for (const kind of KIND_IDS)
      for (let seed = 0; seed < SEEDS; seed++) {
        const e = generateExercise(kind, seed);
        const boxes = splitTop(e.solution.answerTex, '\\qquad')
          .filter((s) => s.includes('\\begin{bmatrix}'))
          .map(lastMatrix);
        const grids = e.parts.flatMap((p) =>
          p.kind === 'grid' ? [p.cells.map((row) => row.map((c) => c.answer))] : [],
        );
        if (kind === 'matching') continue; // its box is the target's G, no grid
        expect(boxes.length, `${kind} ${seed}`).toBe(grids.length);
        boxes.forEach((box, i) => same(box, grids[i]!));
      }
  });
});
