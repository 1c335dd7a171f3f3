/** The uniform cubic B-spline basis (beyond the lecture), defined through the Hermite geometry. */

import { Rational } from './rational.js';
import type { RationalMatrix } from './rational.js';
import { multiplyExact } from './rationalMatrix.js';
import { geometryRows, minus, plus, relationMatrix, times } from './geometryRelation.js';
import { hermiteBasis } from './hermite.js';
import { freezeMatrix } from './matrix.js';

const HALF = Rational.of(1, 2);
const SIXTH = Rational.of(1, 6);

let conversionMemo: RationalMatrix | undefined;
let basisMemo: RationalMatrix | undefined;

/**
 * M_hbs with G_h = M_hbs · G_bs: the segment only approximates its points,
 * Q(0) = (P1 + 4P2 + P3)/6, Q(1) = (P2 + 4P3 + P4)/6, Q'(0) = (P3 - P1)/2, Q'(1) = (P4 - P2)/2.
 */
export function hermiteFromBSpline(): RationalMatrix {
  if (conversionMemo === undefined) {
    const [p1, p2, p3, p4] = geometryRows();
    conversionMemo = freezeMatrix(
      relationMatrix([
        times(SIXTH, plus(p1, times(4, p2), p3)),
        times(SIXTH, plus(p2, times(4, p3), p4)),
        times(HALF, minus(p3, p1)),
        times(HALF, minus(p4, p2)),
      ]),
    );
  }
  return conversionMemo;
}

/** M_bs = M_h · M_hbs = 1/6·[[-1,3,-3,1],[3,-6,3,0],[-3,0,3,0],[1,4,1,0]]. */
export function bsplineBasis(): RationalMatrix {
  basisMemo ??= freezeMatrix(multiplyExact(hermiteBasis(), hermiteFromBSpline()));
  return basisMemo;
}
