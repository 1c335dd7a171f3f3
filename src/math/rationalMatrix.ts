/** Exact matrices and Gauss-Jordan inversion, recorded step by step so a scene can replay it. */

import { Rational } from './rational.js';
import type { RationalMatrix } from './rational.js';
import { columnCount } from './matrix.js';
import type { Matrix } from './matrix.js';

export type { RationalMatrix } from './rational.js';

/** An exact matrix from integers (or rationals), row-major as the lecture writes it. */
export function rationalMatrix(
  rows: readonly (readonly (number | bigint | Rational)[])[],
): RationalMatrix {
  columnCount(rows);
  return rows.map((row) => row.map((x) => (x instanceof Rational ? x : Rational.of(x))));
}

/**
 * m itself when every entry is a Rational; a TypeError naming the way to an exact matrix when
 * one is a plain number (which would otherwise fail deep inside with "x.mul is not a function").
 */
function exactly(m: RationalMatrix, what: string): RationalMatrix {
  m.forEach((row, i) =>
    row.forEach((x, j) => {
      if (!(x instanceof Rational))
        throw new TypeError(
          `${what} works exactly: entry (${i + 1}, ${j + 1}) is ${typeof x} ${String(x)}, not a Rational (rationalMatrix([[2, -2, 1, 1], …]) makes an exact matrix from integers)`,
        );
    }),
  );
  return m;
}

/** a · b, exactly. */
export function multiplyExact(a: RationalMatrix, b: RationalMatrix): RationalMatrix {
  exactly(a, 'multiplyExact');
  exactly(b, 'multiplyExact');
  const inner = columnCount(a);
  const columns = columnCount(b);
  if (inner !== b.length)
    throw new RangeError(`cannot multiply: ${inner} columns vs ${b.length} rows`);
  return a.map((row) =>
    Array.from({ length: columns }, (_, j) =>
      row.reduce(
        (sum, factor, k) => sum.add(factor.mul(b[k]?.[j] ?? Rational.ZERO)),
        Rational.ZERO,
      ),
    ),
  );
}

/** The n×n identity, exactly. */
export function identityExact(n: number): RationalMatrix {
  return Array.from({ length: n }, (_, i) =>
    Array.from({ length: n }, (_, j) => (i === j ? Rational.ONE : Rational.ZERO)),
  );
}

/** m as floats, for the hot path (C = M·G while dragging). */
export function toNumbers(m: RationalMatrix): Matrix {
  return m.map((row) => row.map((x) => x.toNumber()));
}

/** a = b entry by entry (and in shape). */
export function equalsExact(a: RationalMatrix, b: RationalMatrix): boolean {
  return (
    a.length === b.length &&
    a.every((row, i) => {
      const other = b[i] ?? [];
      return row.length === other.length && row.every((x, j) => other[j]?.equals(x) === true);
    })
  );
}

/** One elementary row operation of Gauss-Jordan elimination (rows are 0-based). */
export type RowOperation =
  | { kind: 'swap'; rows: readonly [number, number] }
  | { kind: 'scale'; row: number; factor: Rational }
  | { kind: 'eliminate'; target: number; source: number; factor: Rational }; // target -= factor · source

/** An operation and the augmented matrix [A | I] (n × 2n) right after it. */
export interface InversionStep {
  operation: RowOperation;
  augmented: RationalMatrix;
}

/** Row `row` of A is Σ coefficient·A[r] over earlier, independent rows r (zero terms omitted). */
export interface RowDependency {
  row: number;
  combination: readonly { row: number; coefficient: Rational }[];
}

/** Either M = A^-1, or why there is none: the rank and the rows that repeat earlier ones. */
export type InversionResult =
  | { kind: 'inverse'; inverse: RationalMatrix; steps: readonly InversionStep[] }
  | {
      kind: 'singular';
      rank: number;
      dependent: readonly RowDependency[];
      steps: readonly InversionStep[];
    };

function unitRow(n: number, i: number): Rational[] {
  return Array.from({ length: n }, (_, j) => (j === i ? Rational.ONE : Rational.ZERO));
}

function minusMultiple(target: readonly Rational[], factor: Rational, source: readonly Rational[]) {
  return target.map((x, j) => x.sub(factor.mul(source[j] ?? Rational.ZERO)));
}

/** For each row that is a combination of earlier rows, that combination (rows scanned in order). */
function dependentRows(a: RationalMatrix): RowDependency[] {
  const n = a.length;
  // Independent rows found so far, reduced to echelon form: `vector` has 1 at `pivot` and equals
  // Σ combination[k]·A[k]. Reducing a new row against them in order zeroes every pivot.
  const echelon: { vector: Rational[]; pivot: number; combination: Rational[] }[] = [];
  const dependent: RowDependency[] = [];
  a.forEach((row, i) => {
    let vector = [...row];
    let combination = unitRow(n, i);
    for (const reduced of echelon) {
      const factor = vector[reduced.pivot] ?? Rational.ZERO;
      if (factor.isZero()) continue;
      vector = minusMultiple(vector, factor, reduced.vector);
      combination = minusMultiple(combination, factor, reduced.combination);
    }
    const pivot = vector.findIndex((x) => !x.isZero());
    const lead = vector[pivot];
    if (lead !== undefined) {
      echelon.push({
        vector: vector.map((x) => x.div(lead)),
        pivot,
        combination: combination.map((x) => x.div(lead)),
      });
      return;
    }
    // 0 = A[i] + Σ combination[k]·A[k]  ⇒  A[i] = Σ (-combination[k])·A[k].
    const terms = combination
      .map((coefficient, r) => ({ row: r, coefficient: coefficient.neg() }))
      .filter((term) => term.row !== i && !term.coefficient.isZero());
    dependent.push({ row: i, combination: terms });
  });
  return dependent;
}

/**
 * Gauss-Jordan on [A | I] over the rationals: M = A^-1, or a 'singular' result naming the
 * dependent rows. Never throws, never produces NaN for a singular A (only for a non-square one).
 */
export function invertExact(a: RationalMatrix): InversionResult {
  exactly(a, 'invertExact');
  const n = a.length;
  if (columnCount(a) !== n) throw new RangeError('only a square matrix has an inverse');
  const augmented: Rational[][] = a.map((row, i) => [...row, ...unitRow(n, i)]);
  const steps: InversionStep[] = [];
  const record = (operation: RowOperation) =>
    steps.push({ operation, augmented: augmented.map((row) => [...row]) });

  let rank = 0;
  for (let col = 0; col < n; col++) {
    // Exact arithmetic needs no partial pivoting: the first non-zero entry keeps the steps readable.
    let found = -1;
    for (let r = rank; r < n && found < 0; r++) {
      if (!(augmented[r]?.[col] ?? Rational.ZERO).isZero()) found = r;
    }
    if (found < 0) continue; // no pivot in this column: A is singular, but finish the reduction
    if (found !== rank) {
      const [upper, lower] = [augmented[rank] ?? [], augmented[found] ?? []];
      augmented[rank] = lower;
      augmented[found] = upper;
      record({ kind: 'swap', rows: [rank, found] });
    }
    const pivotRow = augmented[rank] ?? [];
    const pivot = pivotRow[col] ?? Rational.ONE;
    if (!pivot.equals(Rational.ONE)) {
      const factor = pivot.inv();
      augmented[rank] = pivotRow.map((x) => x.mul(factor));
      record({ kind: 'scale', row: rank, factor });
    }
    const source = augmented[rank] ?? [];
    for (let r = 0; r < n; r++) {
      const target = augmented[r] ?? [];
      const factor = target[col] ?? Rational.ZERO;
      if (r === rank || factor.isZero()) continue;
      augmented[r] = minusMultiple(target, factor, source);
      record({ kind: 'eliminate', target: r, source: rank, factor });
    }
    rank++;
  }

  if (rank === n) {
    return { kind: 'inverse', inverse: augmented.map((row) => row.slice(n)), steps };
  }
  return { kind: 'singular', rank, dependent: dependentRows(a), steps };
}
