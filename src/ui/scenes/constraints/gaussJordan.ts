/**
 * The words for each Gauss-Jordan step that invertExact records: the row operation
 * as a student writes it ("R2 ← R2 − 3·R1") and what it is for. Rows are 1-based here,
 * as on paper; the math core's are 0-based. Pure: runs in Node.
 */
import type { InversionStep, RationalMatrix, RowOperation } from '../../../math';
import { Rational } from '../../../math';
import { factorText } from './constraintSet';

const R = (row: number): string => `R${row + 1}`;

/** "R1 ↔ R2", "R2 ← (1/3)·R2", "R4 ← R4 − 3·R1", "R1 ← R1 + 2·R3". */
export function operationText(op: RowOperation): string {
  switch (op.kind) {
    case 'swap':
      return `${R(op.rows[0])} ↔ ${R(op.rows[1])}`;
    case 'scale':
      return `${R(op.row)} ← ${op.factor.equals(Rational.of(-1)) ? '−' : `${factorText(op.factor)}·`}${R(op.row)}`;
    case 'eliminate': {
      const negative = op.factor.sign() < 0;
      const magnitude = negative ? op.factor.neg() : op.factor;
      const term = magnitude.equals(Rational.ONE)
        ? R(op.source)
        : `${factorText(magnitude)}·${R(op.source)}`;
      return `${R(op.target)} ← ${R(op.target)} ${negative ? '+' : '−'} ${term}`;
    }
  }
}

/** The column a reduced row's leading 1 sits in (its pivot), or -1. */
function pivotColumn(row: readonly Rational[] | undefined, n: number): number {
  if (!row) return -1;
  for (let j = 0; j < n; j++) if (!(row[j] ?? Rational.ZERO).isZero()) return j;
  return -1;
}

/** Why the step is taken, in words: "Swap, so column 1 has a non-zero pivot." */
export function operationPurpose(op: RowOperation, after: RationalMatrix): string {
  const n = after.length;
  switch (op.kind) {
    case 'swap': {
      const col = pivotColumn(after[op.rows[0]], n);
      return `Swap the rows, so that column ${col + 1} has a non-zero pivot in ${R(op.rows[0])}.`;
    }
    case 'scale': {
      const col = pivotColumn(after[op.row], n);
      return `Scale ${R(op.row)} so its pivot in column ${col + 1} becomes 1.`;
    }
    case 'eliminate': {
      const col = pivotColumn(after[op.source], n);
      return `Clear column ${col + 1} in ${R(op.target)}, using the pivot of ${R(op.source)}.`;
    }
  }
}

/** The rows a step changed (0-based), to highlight them. */
export function changedRows(op: RowOperation): readonly number[] {
  switch (op.kind) {
    case 'swap':
      return op.rows;
    case 'scale':
      return [op.row];
    case 'eliminate':
      return [op.target];
  }
}

/** The pivot cell a step works with: [row, column] of the leading 1 (or the new pivot). */
export function pivotCell(step: InversionStep): readonly [number, number] | undefined {
  const op = step.operation;
  const row = op.kind === 'swap' ? op.rows[0] : op.kind === 'scale' ? op.row : op.source;
  const col = pivotColumn(step.augmented[row], step.augmented.length);
  return col < 0 ? undefined : [row, col];
}
