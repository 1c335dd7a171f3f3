/**
 * The packages each pure layer may import: none. src/math is the library curves-lab/math, which
 * has no dependencies and runs in Node and browsers alike (so no `node:` module either); src/tex,
 * src/render and src/practice run without KaTeX, which belongs to the page (ui/kit/katexView.ts).
 * A rule of its own rather than options of no-restricted-imports: a later config block that sets
 * that rule for the same files replaces its options (flat config never merges them), which is how
 * src/tex once came to import KaTeX unrefused. Relative imports are eslint-layers.js's.
 */
import path from 'node:path';

const SRC = path.resolve('src');

/** For each pure area of src/, the packages it may import. */
const PACKAGES = { math: [], tex: [], render: [], practice: [] };

const WHY = {
  math: 'src/math is the library curves-lab/math, which has no dependencies and runs in Node and browsers alike',
};
const KATEX = 'KaTeX belongs to the page: typeset through ui/kit/katexView.ts';

/** The package a bare specifier names ('katex/dist/x.css?raw' -> 'katex'), or undefined. */
function packageOf(spec) {
  if (spec.startsWith('.') || spec.startsWith('/')) return undefined;
  if (spec.startsWith('node:')) return spec;
  return spec
    .split('/')
    .slice(0, spec.startsWith('@') ? 2 : 1)
    .join('/');
}

export const packages = {
  meta: { type: 'problem', schema: [] },
  create(context) {
    const rel = path.relative(SRC, context.filename).split(path.sep);
    const area = rel.length > 1 && !rel[0].startsWith('..') ? rel[0] : undefined;
    const allowed = area === undefined ? undefined : PACKAGES[area];
    if (!allowed) return {};
    const check = (node) => {
      const name = typeof node?.value === 'string' ? packageOf(node.value) : undefined;
      if (name === undefined || allowed.includes(name)) return;
      const why = WHY[area] ?? `src/${area} imports no package`;
      context.report({
        node,
        message: `src/${area} may not import '${name}': ${why}.${name === 'katex' ? ` ${KATEX}.` : ''}`,
      });
    };
    return {
      ImportDeclaration: (node) => check(node.source),
      ExportNamedDeclaration: (node) => node.source && check(node.source),
      ExportAllDeclaration: (node) => check(node.source),
      ImportExpression: (node) => node.source.type === 'Literal' && check(node.source),
    };
  },
};
