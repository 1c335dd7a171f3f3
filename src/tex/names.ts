/** The lecture's names for matrices and their rows, as TeX: `\mathbf{M}_{hb}`, `\mathbf{P}_{1}`. */
import { colorTex } from './matrixTex';

/** A matrix's name as the lecture sets it: `bold('M', 'hb')` is `\mathbf{M}_{hb}`, `bold('G', 'h')` `\mathbf{G}_h`. */
export function bold(letter: string, subscript = ''): string {
  const sub = subscript.length > 1 ? `_{${subscript}}` : subscript ? `_${subscript}` : '';
  return `\\mathbf{${letter}}${sub}`;
}

/** A row of G by its label: "P1" is `\mathbf{P}_{1}`, "R4" `\mathbf{R}_{4}`, "G3" `\mathbf{G}_{3}`. */
export function labelTex(label: string): string {
  return `\\mathbf{${label[0]}}_{${label.slice(1)}}`;
}

/** A column of names, each in its row's colour, as set beside G: `\begin{matrix}…\end{matrix}`. */
export function nameColumnTex(
  names: readonly string[],
  colors: readonly (string | undefined)[] = [],
): string {
  return `\\begin{matrix}${names.map((n, i) => colorTex(n, colors[i])).join('\\\\')}\\end{matrix}`;
}

/** G's rows named by their labels ("P1" …), each in its colour, for beside G. */
export function labelColumnTex(
  labels: readonly string[],
  colors: readonly (string | undefined)[] = [],
): string {
  return nameColumnTex(labels.map(labelTex), colors);
}
