import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';
import { layers } from './eslint-layers.js';
import { importExtensions } from './eslint-import-extensions.js';
import { packages } from './eslint-packages.js';

// No markup from strings (the block for every src file); shared so a later block can add to it.
const NO_MARKUP_PROPERTIES = [
  ...['innerHTML', 'outerHTML', 'insertAdjacentHTML', 'createContextualFragment', 'srcdoc'].map(
    (property) => ({ property, message: 'Build DOM with h() and textContent (ui/kit/dom.ts).' }),
  ),
  { object: 'document', property: 'write', message: 'Build DOM with h() (ui/kit/dom.ts).' },
  { object: 'document', property: 'writeln', message: 'Build DOM with h() (ui/kit/dom.ts).' },
];

export default tseslint.config(
  {
    ignores: [
      'dist',
      'lib',
      'coverage',
      'node_modules',
      'playwright-report',
      'test-results',
      'shots',
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    files: ['src/**/*.ts'],
    // The tree's import rules (eslint-layers.js; ARCHITECTURE.md), and no package in the pure
    // layers: no KaTeX in math, tex, render and practice, no dependency of the math library
    // (eslint-packages.js, a rule of its own so that no later block can replace it).
    plugins: {
      'curves-lab': { rules: { layers, packages, 'import-extensions': importExtensions } },
    },
    rules: { 'curves-lab/layers': 'error', 'curves-lab/packages': 'error' },
  },
  {
    // src/math is the library curves-lab/math: its relative imports name their .js files.
    files: ['src/math/**/*.ts'],
    rules: { 'curves-lab/import-extensions': 'error' },
  },
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_' }],
      eqeqeq: ['error', 'always'],
    },
  },
  {
    // No markup from strings: text reaches the page only as textContent (ui/kit/dom.ts `h`) and
    // TeX only through KaTeX with trust: false (ui/kit/katexView.ts); no eval of any kind (CSP).
    files: ['src/**/*.ts'],
    rules: {
      'no-restricted-properties': ['error', ...NO_MARKUP_PROPERTIES],
      'no-eval': 'error',
      'no-implied-eval': 'error',
      'no-new-func': 'error',
      'no-restricted-imports': [
        'error',
        {
          paths: [
            { name: 'katex', message: 'Typeset through ui/kit/katexView.ts (trust: false).' },
          ],
        },
      ],
    },
  },
  {
    files: ['src/ui/kit/katexView.ts'],
    rules: { 'no-restricted-imports': 'off' },
  },
  {
    // The math core and the TeX strings run in Node and in the browser alike: no DOM.
    files: ['src/math/**/*.ts', 'src/tex/**/*.ts'],
    rules: { 'no-restricted-globals': ['error', 'window', 'document', 'navigator'] },
  },
  {
    // The practice core (exercises, checking, progress) is pure too: it may use math and tex
    // only, so the practice scene's UI can be rebuilt on it and Node tests run it as it is.
    files: ['src/practice/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            'katex',
            '../ui',
            '../ui/*',
            '../render',
            '../render/*',
            '../embed',
            '../embed/*',
            '../../ui/*',
            '../../render/*',
            '../../embed/*',
          ],
        },
      ],
      'no-restricted-globals': [
        'error',
        'window',
        'document',
        'navigator',
        'localStorage',
        'sessionStorage',
      ],
      'no-restricted-properties': [
        'error',
        ...NO_MARKUP_PROPERTIES,
        { object: 'Math', property: 'random', message: 'Draw from the seeded Random (random.ts).' },
      ],
    },
  },
);
