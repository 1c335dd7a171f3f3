import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

export default tseslint.config(
  { ignores: ['dist', 'coverage', 'node_modules', 'playwright-report', 'test-results', 'shots'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_' }],
      eqeqeq: ['error', 'always'],
    },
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
);
