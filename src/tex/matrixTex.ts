/**
 * TeX for matrices as the lecture writes them (`bmatrix`, row-major), with
 * optional colours per row or per column so a matrix links to its picture.
 */

export interface MatrixTexOptions {
  /** Colour (CSS hex) for each row, e.g. the rows of G. */
  readonly rowColors?: readonly (string | undefined)[];
  /** Colour (CSS hex) for each column, e.g. the columns of M. */
  readonly columnColors?: readonly (string | undefined)[];
}

/** Wraps TeX in a KaTeX colour, or leaves it as it is. */
export function colorTex(tex: string, color: string | undefined): string {
  return color ? `\\textcolor{${color}}{${tex}}` : tex;
}

/** `\begin{bmatrix} … \end{bmatrix}` from cells already written as TeX. */
export function bmatrix(
  cells: readonly (readonly string[])[],
  options: MatrixTexOptions = {},
): string {
  const rows = cells.map((row, i) =>
    row
      .map((cell, j) => colorTex(cell, options.rowColors?.[i] ?? options.columnColors?.[j]))
      .join(' & '),
  );
  return `\\begin{bmatrix}${rows.join(' \\\\ ')}\\end{bmatrix}`;
}
