import { renderTex } from '../../kit/katexView';

/**
 * A list of formulas typeset as one (`Q(3/4) = G_1,\quad Q'(0) = G_2,\quad …`, the answers
 * side by side with `\qquad`) is wider than a phone. Typeset in display style but as inline
 * math, each item grouped in braces (so no line breaks inside it) with a break allowed after
 * each separator, it wraps between items like words, and stays one formula with one TeX source.
 */

/** The separators between items, at the top level of the TeX only. */
const SEPARATORS = [',\\quad ', ' \\qquad '] as const;

/** Splits `tex` at top-level separators: [item, separator, item, …]. */
function splitTopLevel(tex: string, separators: readonly string[] = SEPARATORS): string[] {
  const out: string[] = [];
  let depth = 0;
  let start = 0;
  for (let i = 0; i < tex.length; i++) {
    const ch = tex[i];
    if (ch === '\\') {
      // Environments and \left…\right pairs nest like braces (\rightarrow is no \right).
      const word = /^\\([a-zA-Z]+)/.exec(tex.slice(i, i + 12))?.[1];
      if (word === 'begin' || word === 'left') depth++;
      else if (word === 'end' || word === 'right') depth--;
    }
    if (ch === '{') depth++;
    else if (ch === '}') depth--;
    if (depth !== 0) continue;
    const sep = separators.find((s) => tex.startsWith(s, i));
    if (sep) {
      out.push(tex.slice(start, i), sep);
      start = i + sep.length;
      i = start - 1;
    }
  }
  out.push(tex.slice(start));
  return out;
}

/** The TeX to typeset inline so that a list wraps between its items; undefined if no list. */
export function wrappableTex(tex: string): string | undefined {
  const pieces = splitTopLevel(tex);
  if (pieces.length === 1) return undefined;
  return `\\displaystyle ${pieces
    .map((p, i) => (i % 2 === 0 ? `{${p}}` : `${p.trimEnd()}\\allowbreak `))
    .join('')}`;
}

/** Typesets `tex` into `el`: a list as wrapping inline math, anything else as display math. */
export function typesetWrapping(el: HTMLElement, tex: string): void {
  const list = wrappableTex(tex);
  if (list === undefined) renderTex(el, tex, true);
  else renderTex(el, list);
}

/** The rows of an `aligned` block that is the whole of `tex`, without their `&`; else undefined. */
function alignedRows(tex: string): string[] | undefined {
  const body = /^\s*\\begin\{aligned\}([\s\S]*)\\end\{aligned\}\s*$/.exec(tex)?.[1];
  if (body === undefined) return undefined;
  const rows = splitTopLevel(body, ['\\\\']).filter((_, i) => i % 2 === 0);
  // Only the top level's `&` align; a matrix's inside its environment stay.
  return rows.map((row) =>
    splitTopLevel(row, ['&'])
      .filter((_, i) => i % 2 === 0)
      .join('')
      .trim(),
  );
}

/**
 * A display formula as lines that wrap: each row of an `aligned` block a line of its own, each
 * line inline math in display style, which breaks after a top-level `=` or `+` like words (a
 * list also between its items). For a step wider than its column: one that scrolls hides its
 * result.
 */
export function wrappingLines(tex: string): string[] {
  return (alignedRows(tex) ?? [tex]).map((row) => wrappableTex(row) ?? `\\displaystyle ${row}`);
}
