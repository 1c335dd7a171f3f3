/**
 * The bare package specifiers a source imports (`from 'katex'`, `import('qr')`), `node:` aside:
 * a package's name, not any quoted text after the word "from" (a scene's prose has some, such
 * as "one click from"). scripts/audit.mjs checks them against what ships.
 */
const IMPORT =
  /(?:\bfrom\s*|\bimport\s*\(\s*)['"]((?:@[a-z0-9][\w.-]*\/)?[a-z0-9][\w.-]*(?:\/[^'"\s]*)?)['"]/g;

export function packageSpecifiers(source) {
  return [...source.matchAll(IMPORT)].map((m) => m[1]).filter((spec) => !spec.startsWith('node:'));
}
