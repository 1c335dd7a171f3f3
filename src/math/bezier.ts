/** The Bezier basis, as the lecture derives it: through the Hermite geometry, M_b = M_h · M_hb. */

import type { RationalMatrix } from './rational.js';
import { multiplyExact } from './rationalMatrix.js';
import { geometryRows, minus, relationMatrix, times } from './geometryRelation.js';
import { hermiteBasis } from './hermite.js';
import { freezeMatrix } from './matrix.js';

let conversionMemo: RationalMatrix | undefined;
let basisMemo: RationalMatrix | undefined;

/**
 * M_hb with G_h = M_hb · G_b (the slide also calls it M_bh, ERRATA item 3), from
 * P1 = P1, P4 = P4, R1 = 3(P2 - P1), R4 = 3(P4 - P3) (the slide's "R2", ERRATA item 2).
 */
export function hermiteFromBezier(): RationalMatrix {
  if (conversionMemo === undefined) {
    const [p1, p2, p3, p4] = geometryRows();
    conversionMemo = freezeMatrix(
      relationMatrix([p1, p4, times(3, minus(p2, p1)), times(3, minus(p4, p3))]),
    );
  }
  return conversionMemo;
}

/** M_b = M_h · M_hb: [[-1,3,-3,1],[3,-6,3,0],[-3,3,0,0],[1,0,0,0]]. */
export function bezierBasis(): RationalMatrix {
  basisMemo ??= freezeMatrix(multiplyExact(hermiteBasis(), hermiteFromBezier()));
  return basisMemo;
}
