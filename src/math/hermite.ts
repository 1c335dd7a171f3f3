/** The Hermite basis, derived by the lecture's general procedure rather than typed in. */

import type { RationalMatrix } from './rational.js';
import { basisFromConstraints, constraint } from './constraint.js';
import type { Constraint } from './constraint.js';
import { freezeMatrix } from './matrix.js';

/** Q(0) = P1, Q(1) = P4, Q'(0) = R1, Q'(1) = R4: the geometry order P1; P4; R1; R4. */
export const hermiteConstraints: readonly Constraint[] = Object.freeze([
  constraint(0, 0),
  constraint(0, 1),
  constraint(1, 0),
  constraint(1, 1),
]);

let memo: RationalMatrix | undefined;

/** M_h = A^-1 for the Hermite constraints: [[2,-2,1,1],[-3,3,-2,-1],[0,0,1,0],[1,0,0,0]]. */
export function hermiteBasis(): RationalMatrix {
  if (memo === undefined) {
    const result = basisFromConstraints(hermiteConstraints);
    if (result.kind !== 'inverse') throw new Error('the Hermite constraints must be independent');
    memo = freezeMatrix(result.inverse);
  }
  return memo;
}
