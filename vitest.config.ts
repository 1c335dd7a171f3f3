import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    // e2e/ holds Playwright specs; Vitest must not collect them.
    include: ['tests/**/*.test.ts'],
    environment: 'node',
    // The tests share no state through modules (the math is pure; UI tests build their own
    // stores), so one module graph per worker thread serves every file: 28 s -> 11 s here.
    pool: 'threads',
    isolate: false,
    // Vitest leaves one core free by default; on CI's two cores both may work: 11 s -> 8 s.
    maxWorkers: 2,
    // Property tests run 1000 cases each; a busy 2-core machine needs headroom.
    testTimeout: 60_000,
    coverage: {
      provider: 'v8',
      include: ['src/math/**/*.ts', 'src/tex/**/*.ts'],
      reporter: ['text-summary', 'text'],
    },
  },
});
