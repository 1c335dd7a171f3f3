// Writes the file extension into every relative import of the TypeScript files under the given
// folders, as Node and browsers need it for ES modules: './matrix' -> './matrix.js' (the .ts
// source beside it; tsc, Vite and Vitest all resolve .js to it), './scenes' -> './scenes/index.js',
// './matrix.ts' -> './matrix.js'. src/math ships as the library curves-lab/math, and ESLint
// (curves-lab/import-extensions) refuses an import there without its extension.
//
//   node scripts/add-import-extensions.mjs src/math [more folders or files …]
//
// Prints each file it changed; a specifier it cannot resolve to a file is left alone and named.
import { existsSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

/**
 * `from './x'`, `import './x'`, `import('./x')` and `export … from './x'`: the keyword before a
 * quoted relative specifier (a statement may span lines, its `from '…'` never does).
 */
const SPECIFIER = /(\bfrom\s*|\bimport\s*\(\s*|\bimport\s+)(['"])(\.{1,2}\/[^'"\n]*|\.{1,2})\2/g;

/** The specifier with its extension, or undefined when it has one or names no file. */
export function withExtension(fromFile, spec) {
  const [bare, query] = spec.split(/(?=\?)/);
  if (/\.(js|mjs|cjs|json|css|svg|png|woff2?)$/.test(bare)) return undefined;
  const target = path.resolve(path.dirname(fromFile), bare);
  let fixed;
  if (bare.endsWith('.ts') && existsSync(target)) fixed = `${bare.slice(0, -3)}.js`;
  else if (existsSync(`${target}.ts`)) fixed = `${bare}.js`;
  else if (existsSync(path.join(target, 'index.ts'))) fixed = `${bare.replace(/\/$/, '')}/index.js`;
  return fixed === undefined ? undefined : fixed + (query ?? '');
}

/** The source with every relative specifier extended, and the ones that name no file. */
export function addImportExtensions(fromFile, source) {
  const unresolved = [];
  const text = source.replace(SPECIFIER, (match, keyword, quote, spec) => {
    const fixed = withExtension(fromFile, spec);
    if (fixed !== undefined) return `${keyword}${quote}${fixed}${quote}`;
    if (!/\.[a-z0-9]+(\?.*)?$/.test(spec)) unresolved.push(spec);
    return match;
  });
  return { text, unresolved };
}

function* typeScriptFiles(entry) {
  if (statSync(entry).isFile()) {
    if (/\.m?ts$/.test(entry) && !entry.endsWith('.d.ts')) yield entry;
    return;
  }
  for (const name of readdirSync(entry)) {
    if (name === 'node_modules') continue;
    yield* typeScriptFiles(path.join(entry, name));
  }
}

function main(args) {
  if (args.length === 0) {
    console.error('usage: node scripts/add-import-extensions.mjs <folder or file> …');
    return 2;
  }
  let changed = 0;
  let problems = 0;
  for (const arg of args) {
    for (const file of typeScriptFiles(path.resolve(arg))) {
      const source = readFileSync(file, 'utf8');
      const { text, unresolved } = addImportExtensions(file, source);
      for (const spec of unresolved) {
        console.error(`${path.relative('.', file)}: '${spec}' names no file; left as it is`);
        problems++;
      }
      if (text !== source) {
        writeFileSync(file, text);
        console.log(`extended the imports of ${path.relative('.', file)}`);
        changed++;
      }
    }
  }
  console.log(`${changed} file${changed === 1 ? '' : 's'} changed.`);
  return problems > 0 ? 1 : 0;
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  process.exitCode = main(process.argv.slice(2));
}
