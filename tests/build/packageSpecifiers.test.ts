/** What the audit counts as an import of a package (scripts/package-specifiers.mjs). */
import { describe, expect, it } from 'vitest';
import { packageSpecifiers } from '../../scripts/package-specifiers.mjs';

describe('packageSpecifiers', () => {
  it('finds static and dynamic imports of packages, scoped or with a path', () => {
    const source = [
      "import katex from 'katex';",
      "import css from 'katex/dist/katex.min.css?raw';",
      "export { x } from '@scope/pkg/sub';",
      "const qr = await import('qr');",
      "import { join } from 'node:path';",
      "import { h } from '../kit/dom';",
    ].join('\n');
    expect(packageSpecifiers(source)).toEqual([
      'katex',
      'katex/dist/katex.min.css?raw',
      '@scope/pkg/sub',
      'qr',
    ]);
  });

  it('does not take prose with the word "from" before a quote for an import', () => {
    expect(packageSpecifiers("onScreen('one click from', 'with'),")).toEqual([]);
    expect(packageSpecifiers('say("away from" + " here")')).toEqual([]);
  });
});
