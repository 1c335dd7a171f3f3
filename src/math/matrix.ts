/**
 * Small dense number matrices.
 *
 * Conventions for the whole math core, as the lecture writes them:
 * - Matrices are row-major: `m[row][col]`, so `m[0]` is the first row of the bmatrix on the slide.
 * - `T(t) = [t^3, t^2, t, 1]` is a ROW vector; `Q(t) = T · M · G`.
 * - `G` (the geometry vector) has one row per geometry element — Hermite `P1; P4; R1; R4`,
 *   Bezier `P1; P2; P3; P4` — and one column per coordinate (x, y, later z), so every product
 *   here works for any number of columns.
 * - `C = M · G` has rows a, b, c, d: the power-basis coefficients of `Q(t) = a t^3 + b t^2 + c t + d`.
 * - Basis and constraint matrices are exact (`RationalMatrix`); geometry and `C` are floats.
 */

/** A row-major matrix of numbers, `m[row][col]`. */
export type Matrix = readonly (readonly number[])[];

/** The number of columns of m, checking that every row has it (ragged input is a bug, not data). */
export function columnCount(m: readonly (readonly unknown[])[]): number {
  const columns = m[0]?.length ?? 0;
  for (const row of m) {
    if (row.length !== columns) throw new RangeError('matrix rows have different lengths');
  }
  return columns;
}

/** m[row][col], or a RangeError when it does not exist (instead of a silent undefined). */
export function entry(m: Matrix, row: number, col: number): number {
  const value = m[row]?.[col];
  if (value === undefined) throw new RangeError(`no entry (${row}, ${col}) in the matrix`);
  return value;
}

/** a · b, for an n×k a and a k×m b. */
export function multiply(a: Matrix, b: Matrix): Matrix {
  const inner = columnCount(a);
  const columns = columnCount(b);
  if (inner !== b.length)
    throw new RangeError(`cannot multiply: ${inner} columns vs ${b.length} rows`);
  return a.map((row) => {
    const product = new Array<number>(columns).fill(0);
    row.forEach((factor, k) => {
      const bRow = b[k] ?? [];
      for (let j = 0; j < columns; j++) product[j] = (product[j] ?? 0) + factor * (bRow[j] ?? 0);
    });
    return product;
  });
}

/** mᵀ: rows become columns. */
export function transpose(m: Matrix): Matrix {
  const columns = columnCount(m);
  return Array.from({ length: columns }, (_, j) => m.map((row) => entry([row], 0, j)));
}

/** The n×n identity matrix. */
export function identity(n: number): Matrix {
  return Array.from({ length: n }, (_, i) =>
    Array.from({ length: n }, (_, j) => (i === j ? 1 : 0)),
  );
}

/** A deeply frozen copy of rows, for memoised values handed to many callers (they can't alter it). */
export function freezeMatrix<T>(m: readonly (readonly T[])[]): readonly (readonly T[])[] {
  return Object.freeze(m.map((row) => Object.freeze([...row])));
}
