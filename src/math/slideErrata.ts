/**
 * The slip of the slides that the constraints scene lets a student try (ERRATA.md item 1), as
 * data: the scenes read the slide's row from here, so it is written once and what it claims to
 * be, and the matrix the slide collects from it, are derived. An app concern kept apart from
 * the math core's index.
 */
import { constraint, constraintMatrix } from './constraint.js';
import type { Constraint } from './constraint.js';
import { hermiteConstraints } from './hermite.js';
import { Rational } from './rational.js';
import type { RationalMatrix } from './rational.js';

/** What the slide's row claims to be: Q'(0), whose row is T'(0) = [0 0 1 0]. */
export const SLIDE_TANGENT_CLAIM: Constraint = constraint(1, 0);

/** The row the slide prints for Q'(0): [0 0 1 1], which is T(0) + T'(0). */
export const SLIDE_TANGENT_ROW: readonly Rational[] = Object.freeze(
  [0, 0, 1, 1].map((x) => Rational.of(x)),
);

/** Where the Hermite constraint matrix holds Q'(0): its third row, R1's. */
const CLAIMED_ROW = hermiteConstraints.findIndex(
  (c) => c.derivative === SLIDE_TANGENT_CLAIM.derivative && c.t.equals(SLIDE_TANGENT_CLAIM.t),
);

/**
 * The collected constraint matrix as the slide prints it: the Hermite constraint rows with the
 * slide's row for Q'(0). Its inverse is not M_h.
 */
export function slideHermiteConstraintMatrix(): RationalMatrix {
  return constraintMatrix(hermiteConstraints).map((row, i) =>
    i === CLAIMED_ROW ? SLIDE_TANGENT_ROW : row,
  );
}
