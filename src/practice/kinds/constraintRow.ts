/**
 * constraint-row: one constraint Q^(k)(t0) of the general procedure as its row of the
 * constraint matrix A: T(t0), T'(t0) or T''(t0).
 */

import type { Constraint, DerivativeOrder, Rational } from '../../math';
import { constraint, invertExact } from '../../math';
import type { Random } from '../random';
import type { Exercise, LiveLink } from '../types';
import { T_VALUES, powerRow } from '../exact';
import { liveLabel } from '../draw';
import { answerTexOf, gridPart, row } from '../parts';
import { curveName, numTex, powerRowName, rowTex, smallTex } from '../tex';
import { bmatrix } from '../../tex/matrixTex';

/** Typographic primes: a screen reader says "prime", not "apostrophe"; they match the TeX. */
const PRIMES = ['', '′', '″'] as const;

/** "Q″(1/3)" as plain text (labels). */
export function constraintText(c: Constraint): string {
  return `Q${PRIMES[c.derivative]}(${c.t.toString()})`;
}

/** `\mathbf{Q}''(\tfrac{1}{3})`. */
export const constraintTex = (c: Constraint): string => curveName(c.derivative, c.t);

const LETTER: Readonly<Record<DerivativeOrder, string>> = { 0: 'v', 1: 'd', 2: 'dd' };

/** The constraints scene's URL token: v0, d1/3, dd1 (ui/constraints/constraintSet.ts). */
export const constraintToken = (c: Constraint): string =>
  `${LETTER[c.derivative]}${c.t.toString()}`;

/** "See it live": the constraints scene holding exactly `set`. */
export function constraintsLive(set: readonly Constraint[]): LiveLink {
  return {
    scene: 'constraints',
    params: { scene: 'constraints', c: set.map(constraintToken).join(',') },
    label: liveLabel('constraints'),
  };
}

/** The Hermite set Q(0), Q(1), Q'(0), Q'(1), the constraints scene's default. */
const HERMITE_SET: readonly Constraint[] = [
  constraint(0, 0),
  constraint(0, 1),
  constraint(1, 0),
  constraint(1, 1),
];

/**
 * A set that holds `c` and determines a cubic, for the constraints scene: the Hermite set
 * with the first slot that `c` can replace (or the Hermite set itself when c is in it).
 */
export function setHolding(c: Constraint): readonly Constraint[] {
  const same = (a: Constraint): boolean => a.derivative === c.derivative && a.t.equals(c.t);
  if (HERMITE_SET.some(same)) return HERMITE_SET;
  for (let i = 0; i < HERMITE_SET.length; i++) {
    const set = HERMITE_SET.map((h, j) => (j === i ? c : h));
    if (invertExact(set.map((s) => powerRow(s.derivative, s.t))).kind === 'inverse') return set;
  }
  return HERMITE_SET;
}

/** The row written out before it is worked out: [3·(1/3)^2  2·(1/3)  1  0]. */
function symbolicRow(derivative: DerivativeOrder, t: Rational): string {
  const base = t.isInteger() ? smallTex(t) : `(${smallTex(t)})`;
  const entries: Record<DerivativeOrder, string[]> = {
    0: [`${base}^3`, `${base}^2`, smallTex(t), '1'],
    1: [`3\\cdot ${base}^2`, `2\\cdot ${smallTex(t)}`, '1', '0'],
    2: [`6\\cdot ${smallTex(t)}`, '2', '0', '0'],
  };
  return bmatrix([entries[derivative]]);
}

const RULE: Readonly<Record<DerivativeOrder, string>> = {
  0: 'A value constraint $\\mathbf{Q}(t_0) = \\mathbf{T}(t_0)\\cdot\\mathbf{M}\\cdot\\mathbf{G}$ uses the power row itself, $\\mathbf{T}(t) = [t^3\\;\\; t^2\\;\\; t\\;\\; 1]$.',
  1: "A tangent constraint uses the derivative of the power row: $\\mathbf{Q}'(t) = \\mathbf{T}'(t)\\cdot\\mathbf{M}\\cdot\\mathbf{G}$ with $\\mathbf{T}'(t) = [3t^2\\;\\; 2t\\;\\; 1\\;\\; 0]$.",
  2: "A second-derivative constraint uses $\\mathbf{T}''(t) = [6t\\;\\; 2\\;\\; 0\\;\\; 0]$, the power row differentiated twice.",
};

export function constraintRowExercise(random: Random, seed: number): Exercise {
  const derivative = random.pick([0, 1, 2] as const);
  const t = random.pick(T_VALUES);
  const c = constraint(derivative, t);
  const answer = powerRow(derivative, t);
  const name = `T${PRIMES[derivative]}(${t.toString()})`;
  const parts = [
    gridPart({
      id: 'row',
      prompt: 'Its row of $\\mathbf{A}$:',
      lhsTex: `${powerRowName(derivative, t)} =`,
      answers: row(answer),
      label: (_r, j) => `${name} column ${j + 1}`,
    }),
  ];
  const steps = [
    { text: RULE[derivative] },
    {
      text: `At $t_0 = ${smallTex(t)}$:`,
      tex: `${powerRowName(derivative, t)} = ${symbolicRow(derivative, t)} = ${rowTex(answer)}`,
    },
  ];
  if (derivative === 1 && t.isZero()) {
    steps.push({
      text: "The slide prints $[0\\;\\; 0\\;\\; 1\\;\\; 1]$ for this row. Differentiating $\\mathbf{T}$ gives $\\mathbf{T}'(0) = [0\\;\\; 0\\;\\; 1\\;\\; 0]$, and only that row leads to the Hermite matrix $\\mathbf{M}_h$ the slide states.",
    });
  }
  const set = setHolding(c);
  return {
    kind: 'constraint-row',
    seed,
    title: 'A constraint as a row of A',
    prompt: `In the general procedure every constraint on the cubic becomes one row of the constraint matrix $\\mathbf{A}$. Write the row of the constraint $${constraintTex(c)} = ${powerRowName(derivative, t)}\\cdot\\mathbf{M}\\cdot\\mathbf{G}$.`,
    givens: [
      {
        name: 'constraint',
        tex: `${constraintTex(c)} = ${powerRowName(derivative, t)}\\cdot\\mathbf{M}\\cdot\\mathbf{G}`,
      },
      { name: 't', tex: `t_0 = ${numTex(t)}` },
    ],
    parts,
    solution: { steps, answerTex: answerTexOf(parts) },
    live: constraintsLive(set),
    data: { kind: 'constraint-row', derivative, t },
  };
}
