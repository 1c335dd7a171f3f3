// The bench's preview server: the project's own config, and the page cross-origin isolated
// (COOP + COEP; everything the app loads is its own origin). Only then does Chromium give
// performance.now() 5 µs steps instead of 100 µs: a drag frame of about 1 ms must be measured
// finer than a tenth of itself.
import { mergeConfig } from 'vite';
import project from '../vite.config.ts';

export default mergeConfig(project, {
  preview: {
    headers: {
      'Cross-Origin-Opener-Policy': 'same-origin',
      'Cross-Origin-Embedder-Policy': 'require-corp',
    },
  },
});
