/**
 * basis-matrix: the lecture's general procedure. Given four constraints, fill in the
 * constraint matrix A; say whether they determine a cubic (A invertible) or not (A
 * singular); and when they do, give one column of M = A^-1, or all of it.
 */

import type {
  Constraint,
  InversionResult,
  InversionStep,
  RationalMatrix,
  RowOperation,
} from '../../math';
import { Rational, constraint, identityExact, invertExact } from '../../math';
import type { Random } from '../random';
import type { Exercise, Part, Step } from '../types';
import { T_VALUES, allFriendly, powerRow } from '../exact';
import { drawUntil } from '../draw';
import { answerTexOf, choicePart, gridPart, matrixLabel } from '../parts';
import { matrixTex, rowTex, smallTex, weightedSumTex } from '../tex';
import { polynomialTex } from '../../tex/polynomialTex';
import { constraintTex, constraintText, constraintsLive } from './constraintRow';

const sameConstraint = (a: Constraint, b: Constraint): boolean =>
  a.derivative === b.derivative && a.t.equals(b.t);

/** Values first, then tangents, then second derivatives, each by t (the Hermite set's order). */
function lectureOrder(cs: readonly Constraint[]): Constraint[] {
  return [...cs].sort((a, b) => a.derivative - b.derivative || a.t.compare(b.t));
}

const drawConstraint = (random: Random): Constraint =>
  constraint(random.pick([0, 1, 2] as const), random.pick(T_VALUES));

export const constraintMatrixOf = (cs: readonly Constraint[]): RationalMatrix =>
  cs.map((c) => powerRow(c.derivative, c.t));

/** Four different constraints, at least one a value, whose M is hand-friendly. */
function proposeRegular(random: Random): Constraint[] | undefined {
  const cs: Constraint[] = [];
  while (cs.length < 4) {
    const c = drawConstraint(random);
    if (!cs.some((d) => sameConstraint(c, d))) cs.push(c);
  }
  if (!cs.some((c) => c.derivative === 0)) return undefined;
  const result = invertExact(constraintMatrixOf(cs));
  return result.kind === 'inverse' && allFriendly(result.inverse) ? lectureOrder(cs) : undefined;
}

/**
 * Four constraints that determine no cubic, for one of the reasons a student should learn to
 * see: a constraint twice, no value constraint (nothing fixes d), three second derivatives
 * (T'' only reaches a and b), or whatever else a random set runs into.
 */
function proposeSingular(random: Random): Constraint[] | undefined {
  const recipe = random.below(4);
  const cs: Constraint[] = [];
  if (recipe === 0) {
    while (cs.length < 3) {
      const c = drawConstraint(random);
      if (!cs.some((d) => sameConstraint(c, d))) cs.push(c);
    }
    cs.push(random.pick(cs));
  } else if (recipe === 1) {
    while (cs.length < 4) {
      const c = constraint(random.pick([1, 2] as const), random.pick(T_VALUES));
      if (!cs.some((d) => sameConstraint(c, d))) cs.push(c);
    }
  } else if (recipe === 2) {
    while (cs.length < 3) {
      const c = constraint(2, random.pick(T_VALUES));
      if (!cs.some((d) => sameConstraint(c, d))) cs.push(c);
    }
    cs.push(constraint(random.pick([0, 1] as const), random.pick(T_VALUES)));
  } else {
    for (let i = 0; i < 4; i++) cs.push(drawConstraint(random));
  }
  return invertExact(constraintMatrixOf(cs)).kind === 'singular' ? lectureOrder(cs) : undefined;
}

const rowName = (r: number): string => `row ${r + 1}`;

/** "swap rows 1 and 3", "multiply row 2 by $\tfrac{1}{3}$", "subtract $2\times$ row 1 from row 4". */
export function operationText(op: RowOperation): string {
  if (op.kind === 'swap') return `swap rows ${op.rows[0] + 1} and ${op.rows[1] + 1}`;
  if (op.kind === 'scale') return `multiply ${rowName(op.row)} by $${smallTex(op.factor)}$`;
  const negative = op.factor.sign() < 0;
  const magnitude = negative ? op.factor.neg() : op.factor;
  const times = magnitude.equals(Rational.ONE) ? '' : `$${smallTex(magnitude)}\\times$ `;
  return negative
    ? `add ${times}${rowName(op.source)} to ${rowName(op.target)}`
    : `subtract ${times}${rowName(op.source)} from ${rowName(op.target)}`;
}

/** [A | I] as `\left[\begin{array}{cccc|cccc} … \end{array}\right]`. */
export function augmentedTex(m: RationalMatrix): string {
  const n = m.length;
  const cells = m.map((r) => r.map((x) => smallTex(x)).join(' & ')).join(' \\\\ ');
  return `\\left[\\begin{array}{${'c'.repeat(n)}|${'c'.repeat(n)}}${cells}\\end{array}\\right]`;
}

/** The pivot row an operation works with: the row it swaps into, scales, or subtracts. */
const pivotOf = (op: RowOperation): number =>
  op.kind === 'swap' ? op.rows[0] : op.kind === 'scale' ? op.row : op.source;

/** Gauss-Jordan one pivot column at a time (for an invertible A, pivot k is column k). */
function eliminationSteps(a: RationalMatrix, steps: readonly InversionStep[]): Step[] {
  const identity = identityExact(a.length);
  const start = a.map((r, i) => [...r, ...(identity[i] ?? [])]);
  const out: Step[] = [
    {
      text: 'Invert $\\mathbf{A}$ exactly by Gauss-Jordan elimination: reduce $[\\mathbf{A} \\mid \\mathbf{I}]$ until the left half is $\\mathbf{I}$; the right half is then $\\mathbf{A}^{-1}$.',
      tex: augmentedTex(start),
    },
  ];
  let i = 0;
  while (i < steps.length) {
    const pivot = pivotOf(steps[i]!.operation);
    const group: InversionStep[] = [];
    while (i < steps.length && pivotOf(steps[i]!.operation) === pivot) group.push(steps[i++]!);
    const texts = group.map((s) => operationText(s.operation));
    const sentence = texts.join(', ');
    out.push({
      text: `Column ${pivot + 1}: ${sentence}.`,
      tex: augmentedTex(group[group.length - 1]!.augmented),
    });
  }
  return out;
}

function singularSteps(
  result: Extract<InversionResult, { kind: 'singular' }>,
  a: RationalMatrix,
  constraints: readonly Constraint[],
): Step[] {
  const steps: Step[] = [];
  const first = result.dependent[0];
  const term = first?.combination[0];
  const repeated =
    first !== undefined &&
    term !== undefined &&
    first.combination.length === 1 &&
    term.coefficient.equals(Rational.ONE) &&
    sameConstraint(constraints[first.row]!, constraints[term.row]!);
  if (first && repeated) {
    steps.push({
      text: `Constraint ${first.row + 1} is constraint ${term.row + 1} again: $${constraintTex(constraints[first.row]!)}$ twice says nothing new.`,
      tex: `\\mathbf{A}_${first.row + 1} = \\mathbf{A}_${term.row + 1} = ${rowTex(a[first.row] ?? [])}`,
    });
  } else if (first) {
    const combination = weightedSumTex(
      first.combination.map((term) => ({
        coefficient: term.coefficient,
        body: `\\mathbf{A}_${term.row + 1}`,
      })),
    );
    const numbers = weightedSumTex(
      first.combination.map((term) => ({
        coefficient: term.coefficient,
        body: rowTex(a[term.row] ?? []),
      })),
    );
    steps.push({
      text: `Row ${first.row + 1} repeats what earlier rows say: it is a combination of them.`,
      tex: `\\mathbf{A}_${first.row + 1} = ${combination}: \\quad ${rowTex(a[first.row] ?? [])} = ${numbers}`,
    });
  }
  steps.push({
    text: `So only ${result.rank} of the 4 rows are independent ($\\mathbf{A}$ has rank ${result.rank}): $\\mathbf{A}$ is singular and has no inverse, there is no basis matrix $\\mathbf{M}$, and these constraints determine no cubic — some geometry fits none, the rest fits infinitely many.`,
  });
  if (constraints.filter((c) => c.derivative === 2).length >= 3) {
    steps.push({
      text: "$\\mathbf{T}''(t) = [6t\\;\\; 2\\;\\; 0\\;\\; 0]$ only reaches $a$ and $b$: at most two second-derivative constraints can be independent.",
    });
  }
  const column = (j: number): boolean => a.every((r) => r[j]?.isZero() ?? true);
  if (column(3)) {
    steps.push({
      text: 'Every row ends in 0: with no value constraint $\\mathbf{Q}(t)$, nothing fixes $d$ — the curve could be shifted anywhere.',
    });
  }
  return steps;
}

function regularSteps(
  result: Extract<InversionResult, { kind: 'inverse' }>,
  a: RationalMatrix,
  column: number | undefined,
): Step[] {
  const m = result.inverse;
  const steps = eliminationSteps(a, result.steps);
  steps.push({
    text: 'The right half is $\\mathbf{M} = \\mathbf{A}^{-1}$ (check: $\\mathbf{A}\\cdot\\mathbf{M} = \\mathbf{I}$).',
    tex: `\\mathbf{M} = \\mathbf{A}^{-1} = ${matrixTex(m)}`,
  });
  if (column !== undefined) {
    const j = column + 1;
    steps.push({
      text: `Column ${j} of $\\mathbf{M}$ is the blending function of $G_${j}$, $B_${j}(t) = \\mathbf{T}(t)\\cdot$ (column ${j}):`,
      tex: `B_${j}(t) = ${polynomialTex(m.map((r) => r[column]!))}`,
    });
  }
  return steps;
}

/** A; "a cubic?"; and, for a set that determines one, M or its asked column, opened by the choice. */
function basisMatrixParts(
  constraints: readonly Constraint[],
  a: RationalMatrix,
  result: InversionResult,
  column: number | undefined,
): Part[] {
  const parts: Part[] = [
    gridPart({
      id: 'A',
      prompt: 'The constraint matrix, one row per constraint in the order of $\\mathbf{G}$:',
      lhsTex: '\\mathbf{A} =',
      rowLabels: constraints.map(constraintText),
      answers: a,
      label: matrixLabel('A'),
    }),
    choicePart({
      id: 'cubic',
      prompt: 'Do these four constraints determine a cubic?',
      multiple: false,
      options: [
        {
          id: 'cubic',
          label: 'Yes: $\\mathbf{A}$ has an inverse, and $\\mathbf{M} = \\mathbf{A}^{-1}$.',
        },
        { id: 'none', label: 'No cubic: $\\mathbf{A}$ is singular.' },
      ],
      answer: [result.kind === 'inverse' ? 'cubic' : 'none'],
      answerTex:
        result.kind === 'inverse'
          ? '\\text{a cubic: } \\mathbf{M} = \\mathbf{A}^{-1}'
          : '\\text{no cubic: } \\mathbf{A} \\text{ is singular}',
    }),
  ];
  if (result.kind === 'inverse') {
    const m = result.inverse;
    parts.push(
      column === undefined
        ? gridPart({
            id: 'M',
            prompt: 'The basis matrix:',
            lhsTex: '\\mathbf{M} = \\mathbf{A}^{-1} =',
            answers: m,
            label: matrixLabel('M'),
            after: { part: 'cubic', option: 'cubic' },
          })
        : gridPart({
            id: 'M',
            prompt: `Column ${column + 1} of the basis matrix $\\mathbf{M} = \\mathbf{A}^{-1}$:`,
            lhsTex: `\\text{column ${column + 1} of } \\mathbf{M} =`,
            answers: m.map((r) => [r[column]!]),
            label: matrixLabel('M', column),
            after: { part: 'cubic', option: 'cubic' },
          }),
    );
  }
  return parts;
}

export function basisMatrixExercise(random: Random, seed: number): Exercise {
  const singular = random.chance(1, 3);
  const constraints = singular
    ? drawUntil(random, proposeSingular, () =>
        lectureOrder([constraint(0, 0), constraint(0, 1), constraint(1, 0), constraint(1, 0)]),
      )
    : drawUntil(random, proposeRegular, () =>
        lectureOrder([constraint(0, 0), constraint(0, 1), constraint(1, 0), constraint(1, 1)]),
      );
  const column = singular || random.chance(1, 4) ? undefined : random.below(4);
  const a = constraintMatrixOf(constraints);
  const result = invertExact(a);
  const parts = basisMatrixParts(constraints, a, result, column);
  const list = constraints.map((c, i) => `${constraintTex(c)} = G_${i + 1}`).join(',\\quad ');
  const rows = constraints.map(
    (c) => [`${constraintTex(c)}:`, `\\;${rowTex(powerRow(c.derivative, c.t))}`] as const,
  );
  const steps: Step[] = [
    {
      text: "Each constraint $\\mathbf{Q}^{(k)}(t_i) = G_i$ contributes its row $\\mathbf{T}^{(k)}(t_i)$ ($\\mathbf{T}$, $\\mathbf{T}'$ or $\\mathbf{T}''$ at $t_i$), in the order of $\\mathbf{G}$:",
      tex: `\\begin{aligned}${rows.map(([l, r]) => `${l} &${r}`).join(' \\\\ ')}\\end{aligned} \\qquad \\mathbf{A} = ${matrixTex(a)}`,
    },
    ...(result.kind === 'inverse'
      ? regularSteps(result, a, column)
      : singularSteps(result, a, constraints)),
  ];
  return {
    kind: 'basis-matrix',
    seed,
    title: 'From constraints to a basis matrix',
    prompt: `A cubic $\\mathbf{Q}(t) = \\mathbf{T}\\cdot\\mathbf{M}\\cdot\\mathbf{G}$ is to satisfy four constraints, $\\mathbf{G} = [G_1;\\, G_2;\\, G_3;\\, G_4]$ in this order. Follow the general procedure: $\\mathbf{G} = \\mathbf{A}\\cdot\\mathbf{M}\\cdot\\mathbf{G}$, so $\\mathbf{M} = \\mathbf{A}^{-1}$ — when $\\mathbf{A}$ has an inverse.`,
    givens: [{ name: 'constraints', tex: list }],
    parts,
    solution: { steps, answerTex: answerTexOf(parts) },
    live: constraintsLive(constraints),
    data: { kind: 'basis-matrix', constraints, singular: result.kind === 'singular', column },
  };
}
