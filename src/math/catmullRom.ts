/** The Catmull-Rom basis (beyond the lecture), defined like Bezier through the Hermite geometry. */

import { Rational } from './rational.js';
import type { RationalMatrix } from './rational.js';
import { multiplyExact } from './rationalMatrix.js';
import { geometryRows, minus, relationMatrix, times } from './geometryRelation.js';
import { hermiteBasis } from './hermite.js';
import { freezeMatrix } from './matrix.js';

const HALF = Rational.of(1, 2);

let conversionMemo: RationalMatrix | undefined;
let basisMemo: RationalMatrix | undefined;

/**
 * M_hcr with G_h = M_hcr · G_cr: the segment runs from P2 to P3 with the neighbours' chords as
 * tangents, Q(0) = P2, Q(1) = P3, Q'(0) = (P3 - P1)/2, Q'(1) = (P4 - P2)/2.
 */
export function hermiteFromCatmullRom(): RationalMatrix {
  if (conversionMemo === undefined) {
    const [p1, p2, p3, p4] = geometryRows();
    conversionMemo = freezeMatrix(
      relationMatrix([p2, p3, times(HALF, minus(p3, p1)), times(HALF, minus(p4, p2))]),
    );
  }
  return conversionMemo;
}

/** M_cr = M_h · M_hcr = 1/2·[[-1,3,-3,1],[2,-5,4,-1],[-1,0,1,0],[0,2,0,0]]. */
export function catmullRomBasis(): RationalMatrix {
  basisMemo ??= freezeMatrix(multiplyExact(hermiteBasis(), hermiteFromCatmullRom()));
  return basisMemo;
}
