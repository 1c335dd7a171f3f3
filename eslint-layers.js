/**
 * The layout's import rules (ARCHITECTURE.md, "The tree and its rules"), as an ESLint rule: each
 * folder of src/ may import only from the folders listed for it. Relative imports only; packages
 * are checked by no-restricted-imports (katex).
 */
import { existsSync, statSync } from 'node:fs';
import path from 'node:path';

const SRC = path.resolve('src');

/** Which area a file under src/ belongs to, and the scene it is part of, if any. */
function areaOf(file) {
  const rel = path.relative(SRC, file).split(path.sep);
  if (rel[0] === 'ui' && rel[1] === 'scenes') {
    if (rel.length === 3) return { area: `ui/scenes/${rel[2]}` }; // catalog.ts, all.ts
    return { area: 'ui/scene', scene: rel[2] };
  }
  if (rel[0] === 'ui') return { area: `ui/${rel[1]}` };
  if (rel.length === 1) return { area: rel[0] }; // main.ts
  return { area: rel[0] };
}

const BASE = ['math'];
/** For each area, the areas it may import (its own is always allowed). */
const ALLOWED = {
  math: [],
  tex: [...BASE],
  render: [...BASE],
  practice: [...BASE, 'tex'],
  'ui/kit': [...BASE, 'tex', 'render'],
  'ui/parts': [...BASE, 'tex', 'render', 'ui/kit'],
  'ui/scene': [...BASE, 'tex', 'render', 'practice', 'ui/kit', 'ui/parts'],
  'ui/scenes/catalog.ts': ['ui/kit', 'ui/scene'],
  // The eager list is keyed by the catalogue's ids (a type), so it lists exactly its scenes.
  'ui/scenes/all.ts': ['ui/kit', 'ui/scene', 'ui/scenes/catalog.ts'],
  // practice: the print view lays out practice sheets from the core alone (print/practiceSheet.ts).
  'ui/shell': [...BASE, 'tex', 'render', 'practice', 'ui/kit', 'ui/parts', 'ui/scenes/catalog.ts'],
  embed: [
    ...BASE,
    'styles.css',
    'tex',
    'render',
    'ui/kit',
    'ui/parts',
    'ui/shell',
    'ui/scenes/catalog.ts',
    'ui/scenes/all.ts',
  ],
  'main.ts': ['ui/shell', 'ui/kit', 'embed', 'styles.css'],
};

/**
 * Files only some areas may import, beyond the rules above. The app-wide settings (the
 * system's scheme, the projector setting) are the shell's and the embed's to read; a scene and
 * its parts draw in the theme their context hands them (SceneContext.theme), so a whole scene
 * embedded in a scheme of its own draws in that scheme. figureTheme.ts wraps them for the app.
 */
const PRIVATE = {
  'ui/kit/settings.ts': ['ui/shell', 'embed', 'main.ts', 'ui/kit/figureTheme.ts'],
};

const MESSAGE = {
  'ui/scene':
    'A scene is self-contained: it may use math, tex, render, practice, ui/kit and ui/parts, never another scene or the shell.',
};

function resolveArea(fromFile, spec) {
  const target = path.resolve(path.dirname(fromFile), spec.split('?')[0]);
  if (!target.startsWith(SRC + path.sep)) return undefined;
  const isDir = existsSync(target) && statSync(target).isDirectory();
  const guess = isDir
    ? path.join(target, 'index.ts')
    : /\.[a-z]+$/.test(target)
      ? target
      : `${target}.ts`;
  return { ...areaOf(guess), file: path.relative(SRC, guess).split(path.sep).join('/') };
}

export const layers = {
  meta: { type: 'problem', schema: [] },
  create(context) {
    const file = context.filename;
    if (!file.startsWith(SRC + path.sep)) return {};
    const from = areaOf(file);
    const allowed = ALLOWED[from.area];
    if (!allowed) return {};
    const check = (node, spec) => {
      if (typeof spec !== 'string' || !spec.startsWith('.')) return;
      const to = resolveArea(file, spec);
      if (!to) return;
      const readers = PRIVATE[to.file];
      const self = path.relative(SRC, file).split(path.sep).join('/');
      if (readers && !readers.includes(from.area) && !readers.includes(self)) {
        context.report({
          node,
          message: `${from.area} may not import ${to.file}: only ${readers.join(', ')} read it. A scene and its parts draw in the theme their context gives (SceneContext.theme).`,
        });
        return;
      }
      if (to.area === from.area && (from.area !== 'ui/scene' || to.scene === from.scene)) return;
      if (allowed.includes(to.area)) return;
      // A scene folder's index is its entry: the catalogue loads it; nothing else reaches inside.
      const what = to.scene ? `the ${to.scene} scene's ${path.basename(spec)}` : to.area;
      context.report({
        node,
        message: `${from.area}${from.scene ? ` (${from.scene})` : ''} may not import ${what}. ${MESSAGE[from.area] ?? `Allowed: ${allowed.join(', ') || 'nothing outside itself'}.`}`,
      });
    };
    return {
      ImportDeclaration: (node) => check(node.source, node.source.value),
      ExportNamedDeclaration: (node) => node.source && check(node.source, node.source.value),
      ExportAllDeclaration: (node) => check(node.source, node.source.value),
      ImportExpression: (node) =>
        node.source.type === 'Literal' && check(node.source, node.source.value),
    };
  },
};
