import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';
import { layers } from './eslint-layers.js';

// No markup from strings (the block for every src file); shared so a later block can add to it.
const NO_MARKUP_PROPERTIES = [
  ...['innerHTML', 'outerHTML', 'insertAdjacentHTML', 'createContextualFragment', 'srcdoc'].map(
    (property) => ({ property, message: 'Build DOM with h() and textContent (ui/kit/dom.ts).' }),
  ),
  { object: 'document', property: 'write', message: 'Build DOM with h() (ui/kit/dom.ts).' },
  { object: 'document', property: 'writeln', message: 'Build DOM with h() (ui/kit/dom.ts).' },
];

export default tseslint.config(
  { ignores: ['dist', 'coverage', 'node_modules', 'playwright-report', 'test-results', 'shots'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    // The tree's import rules (eslint-layers.js; ARCHITECTURE.md).
    files: ['src/**/*.ts'],
    plugins: { 'curves-lab': { rules: { layers } } },
    rules: { 'curves-lab/layers': 'error' },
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
    // The math core runs in Node and in the browser alike: no DOM, no KaTeX.
    files: ['src/math/**/*.ts', 'src/tex/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: ['katex', '../ui/*', '../render/*', '../../ui/*', '../../render/*'] },
      ],
      'no-restricted-globals': ['error', 'window', 'document', 'navigator'],
    },
  },
  {
    files: ['src/tex/**/*.ts'],
    rules: { 'no-restricted-imports': ['error', { patterns: ['../ui/*', '../render/*'] }] },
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
