/**
 * The lecture's general procedure: each constraint on Q is a row (T(t), T'(t) or T''(t)) times
 * M·G; four of them stacked give the constraint matrix A with G = A·M·G, hence M = A^-1.
 */

import { Rational } from './rational.js';
import type { RationalMatrix } from './rational.js';
import { invertExact } from './rationalMatrix.js';
import type { InversionResult } from './rationalMatrix.js';

/** 0 for Q(t), 1 for Q'(t), 2 for Q''(t). */
export type DerivativeOrder = 0 | 1 | 2;

/** "the derivative-th derivative of Q at t is a geometry element", e.g. Q'(0) = R1. */
export interface Constraint {
  readonly derivative: DerivativeOrder;
  readonly t: Rational;
}

/** A constraint Q^(derivative)(t); a number t must be an integer — use a Rational for 1/3. */
export function constraint(derivative: DerivativeOrder, t: number | Rational): Constraint {
  if (derivative !== 0 && derivative !== 1 && derivative !== 2) {
    throw new RangeError(`derivative order must be 0, 1 or 2, got ${String(derivative)}`);
  }
  return Object.freeze({ derivative, t: t instanceof Rational ? t : Rational.of(t) });
}

/** The k-th derivative of t^p: p!/(p-k)! · t^(p-k), or 0 when k > p. */
function derivativeOfPower(p: number, k: number, t: Rational): Rational {
  if (k > p) return Rational.ZERO;
  let fallingFactorial = 1;
  for (let i = 0; i < k; i++) fallingFactorial *= p - i;
  return Rational.of(fallingFactorial).mul(t.pow(p - k));
}

/** T(t) = [t^3 t^2 t 1], T'(t) = [3t^2 2t 1 0] or T''(t) = [6t 2 0 0], exactly. */
export function constraintRow(c: Constraint): readonly Rational[] {
  return [3, 2, 1, 0].map((p) => derivativeOfPower(p, c.derivative, c.t));
}

/** A: one row per constraint, in the order of the geometry vector. */
export function constraintMatrix(cs: readonly Constraint[]): RationalMatrix {
  return cs.map(constraintRow);
}

/** M = A^-1 for four constraints (RangeError for any other count); 'singular' when they clash. */
export function basisFromConstraints(cs: readonly Constraint[]): InversionResult {
  if (cs.length !== 4)
    throw new RangeError(`a cubic needs exactly 4 constraints, got ${cs.length}`);
  return invertExact(constraintMatrix(cs));
}

/** "Q(0)", "Q'(1)", "Q''(1/3)". */
export function constraintName(c: Constraint): string {
  return `Q${"'".repeat(c.derivative)}(${c.t.toString()})`;
}
