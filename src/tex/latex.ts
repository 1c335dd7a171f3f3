/**
 * The TeX export: a scene's matrices as a LaTeX snippet that compiles with
 * `amsmath` (and `xcolor` for the coloured variant), each matrix once. The
 * matrices are built as KaTeX typesets them; the few KaTeX-only spellings are
 * rewritten here: KaTeX's `\textcolor{#0072B2}{…}` is xcolor's
 * `\textcolor[HTML]{0072B2}{…}`, or nothing at all in the plain variant.
 */

/** One line of the export: `symbol = relation = tex`. */
export interface TexEquation {
  /** The matrix's name as the lecture writes it: `\mathbf{M}_{hb}`, `\mathbf{Q}(0.3)`. */
  readonly symbol: string;
  /** What the page says it equals, before its value: `\mathbf{M}_h\mathbf{M}_{hb}`. */
  readonly relation?: string;
  /** Its value as typeset (a `bmatrix`, KaTeX's colours allowed). */
  readonly tex: string;
}

/** In colour (xcolor's HTML model) or plain (no colour at all). */
export type TexColors = 'color' | 'plain';

/** KaTeX's colour commands: `\textcolor{c}{body}`, `\colorbox{c}{body}`, the switch `\color{c}`. */
const COLOR_COMMAND = /\\(textcolor|colorbox|color)(?![a-zA-Z])/g;

/** The group `{…}` starting at `at` (after spaces): its content and where it ends. */
function group(tex: string, at: number): { body: string; end: number } | undefined {
  let i = at;
  while (tex[i] === ' ') i++;
  if (tex[i] !== '{') return undefined;
  let depth = 0;
  for (let j = i; j < tex.length; j++) {
    const c = tex[j];
    if (c === '\\') {
      j++; // an escaped character (\{, \}, \\) never opens or closes a group
      continue;
    }
    if (c === '{') depth++;
    else if (c === '}' && --depth === 0) return { body: tex.slice(i + 1, j), end: j + 1 };
  }
  return undefined;
}

/** A KaTeX colour as xcolor names it: `[HTML]{0072B2}` for a hex colour, else the name. */
function xcolorSpec(color: string): string {
  const c = color.trim();
  const hex = /^#([0-9a-f]{3}|[0-9a-f]{6})$/i.exec(c)?.[1];
  if (!hex) return `{${c}}`;
  const six = hex.length === 3 ? [...hex].map((d) => d + d).join('') : hex;
  return `[HTML]{${six.toUpperCase()}}`;
}

/**
 * A body set free of its colour group, plain: braces kept only where dropping them would
 * change the meaning (a sub- or superscript after it, a control word running into a letter).
 */
function bare(body: string, next: string | undefined): string {
  if (next === '^' || next === '_' || next === "'") return `{${body}}`;
  if (next && /[a-zA-Z]/.test(next) && /\\[a-zA-Z]+$/.test(body)) return `{${body}}`;
  return body;
}

/** KaTeX's TeX as LaTeX: its colours in xcolor's syntax, or taken out. */
export function toLatex(tex: string, colors: TexColors): string {
  let out = '';
  let at = 0;
  COLOR_COMMAND.lastIndex = 0;
  for (let m = COLOR_COMMAND.exec(tex); m; m = COLOR_COMMAND.exec(tex)) {
    const color = group(tex, m.index + m[0].length);
    if (!color) continue;
    out += tex.slice(at, m.index);
    if (m[1] === 'color') {
      // The switch colours what follows in its group; plain, it goes.
      if (colors === 'color') out += `\\color${xcolorSpec(color.body)}`;
      at = color.end;
    } else {
      const body = group(tex, color.end);
      if (!body) {
        at = m.index;
        continue;
      }
      const inner = toLatex(body.body, colors);
      out +=
        colors === 'color'
          ? `\\${m[1]}${xcolorSpec(color.body)}{${inner}}`
          : bare(inner, tex.slice(body.end).trimStart()[0]);
      at = body.end;
    }
    COLOR_COMMAND.lastIndex = at;
  }
  return out + tex.slice(at);
}

/**
 * Each matrix once: the same name with the same numbers is one line, whatever colours each
 * place gave it; what the places say it equals is kept, each relation once.
 */
export function uniqueEquations(equations: readonly TexEquation[]): TexEquation[][] {
  const byKey = new Map<string, TexEquation[]>();
  for (const eq of equations) {
    const key = `${eq.symbol}\u0000${toLatex(eq.tex, 'plain').replace(/\s+/g, '')}`;
    const seen = byKey.get(key);
    if (!seen) byKey.set(key, [eq]);
    else if (eq.relation && !seen.some((s) => s.relation === eq.relation)) seen.push(eq);
  }
  return [...byKey.values()];
}

export interface LatexSnippetOptions {
  readonly colors: TexColors;
  /** Comment lines above the snippet (where it came from). */
  readonly comments?: readonly string[];
}

/** The lines of one matrix in an `align*`: `symbol &= relation = value`, or a line per relation. */
function alignLines(same: readonly TexEquation[], colors: TexColors): string[] {
  const first = same[0]!;
  const value = toLatex(first.tex, colors);
  const relations = same.map((e) => e.relation).filter((r): r is string => !!r);
  const symbol = toLatex(first.symbol, colors);
  if (relations.length <= 1) {
    const rel = relations[0] ? `${toLatex(relations[0], colors)} = ` : '';
    return [`  ${symbol} &= ${rel}${value}`];
  }
  return [
    `  ${symbol} &= ${toLatex(relations[0]!, colors)}`,
    ...relations.slice(1).map((r) => `  &= ${toLatex(r, colors)}`),
    `  &= ${value}`,
  ];
}

/**
 * The matrices as a snippet for a LaTeX document's body: one `align*` with a line per matrix,
 * lined up at the equals signs. It needs `amsmath`, and `xcolor` in colour.
 */
export function latexSnippet(
  equations: readonly TexEquation[],
  options: LatexSnippetOptions,
): string {
  const needs =
    options.colors === 'color'
      ? '% Needs \\usepackage{amsmath} and \\usepackage{xcolor} in the preamble.'
      : '% Needs \\usepackage{amsmath} in the preamble.';
  const lines = uniqueEquations(equations).flatMap((same) => alignLines(same, options.colors));
  return [
    ...(options.comments ?? []).map((c) => `% ${c.replace(/\n/g, ' ')}`),
    needs,
    '\\begin{align*}',
    // A little air between rows: a matrix's brackets would touch the next one's.
    lines.join(' \\\\[3pt]\n'),
    '\\end{align*}',
    '',
  ].join('\n');
}
