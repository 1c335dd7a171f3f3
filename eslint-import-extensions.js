/**
 * src/math ships as the library curves-lab/math (README), whose compiled modules Node and
 * browsers load as they are: there a relative import must name its file, './matrix.js' for the
 * source matrix.ts (tsc, Vite and Vitest all resolve .js to it). This rule refuses one that
 * does not and fixes it (`eslint --fix`); `node scripts/add-import-extensions.mjs src/math` does
 * the same for a whole folder, e.g. after merging a branch written before the rule.
 */
import { withExtension } from './scripts/add-import-extensions.mjs';

export const importExtensions = {
  meta: { type: 'problem', fixable: 'code', schema: [] },
  create(context) {
    const check = (node) => {
      const spec = node?.value;
      if (typeof spec !== 'string' || !spec.startsWith('.') || /\.js(\?.*)?$/.test(spec)) return;
      const fixed = withExtension(context.filename, spec);
      context.report({
        node,
        message:
          "The math library's modules load in Node and browsers as they are: " +
          (fixed === undefined
            ? `'${spec}' names no .ts module beside it; import one by its .js name.`
            : `write '${fixed}' (the .js of the .ts source). \`node scripts/add-import-extensions.mjs src/math\` fixes every file.`),
        fix: fixed === undefined ? null : (fixer) => fixer.replaceText(node, `'${fixed}'`),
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
