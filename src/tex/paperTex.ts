/**
 * TeX for paper: the empty grid a practice sheet leaves to write an answer in, laid out as the
 * matrix the answer fills (the screen's grid of fields, in brackets, with the same names
 * beside it). Each box is tall enough for a handwritten fraction.
 */
import { bmatrix } from './matrixTex';

/** One empty box, about two fraction-heights tall and wide enough for "−37/27". */
export const ANSWER_BOX_TEX = '\\boxed{\\rule{0pt}{1.9em}\\hspace{3.4em}}';

export interface AnswerGridShape {
  /** TeX left of the grid: `\mathbf{Q}(\tfrac{1}{3}) =`, or a column of row names and `=`. */
  readonly lhsTex: string;
  readonly rows: number;
  readonly columns: number;
  /** Plain-text names of the rows ("P12") and columns ("x"); either may be empty. */
  readonly rowLabels?: readonly string[];
  readonly columnLabels?: readonly string[];
}

/** Plain text as TeX text (the names are short words: letters, digits, primes, brackets). */
function textTex(label: string): string {
  return `\\text{${label.replace(/[\\{}$&#^_%~]/g, '')}}`;
}

/** The row names, each as tall as its row of boxes (so they line up with them). */
function labelColumn(labels: readonly string[], cells: readonly (readonly string[])[]): string {
  const rows = labels.map((l, i) => `${textTex(l)}\\vphantom{${cells[i]?.[0] ?? ''}}`);
  return `\\begin{array}{l}${rows.join(' \\\\ ')}\\end{array}`;
}

/**
 * `lhs [box box; box box]`, column names over the first row's boxes and, where the left side
 * does not already list them, row names after each row (as the app writes them beside G).
 */
export function answerGridTex(shape: AnswerGridShape): string {
  const columnLabels = shape.columnLabels ?? [];
  const rowNames = (shape.rowLabels ?? []).length > 0 && !/^\\begin\{bmatrix\}/.test(shape.lhsTex);
  const cells = Array.from({ length: shape.rows }, (_, i) =>
    Array.from({ length: shape.columns }, (_, j) => {
      const label = columnLabels[j];
      return i === 0 && label ? `\\overset{${textTex(label)}}{${ANSWER_BOX_TEX}}` : ANSWER_BOX_TEX;
    }),
  );
  const grid = rowNames
    ? `${bmatrix(cells)}\\;${labelColumn(shape.rowLabels ?? [], cells)}`
    : bmatrix(cells);
  return `${shape.lhsTex} ${grid}`.trim();
}
