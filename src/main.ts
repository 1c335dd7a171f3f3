/** Entry point of the app. */
import 'katex/dist/katex.min.css';
import './styles.css';
import { createApp } from './ui/app';
import './ui/benchHooks';
import './embed/registerServiceWorker';

const root = document.getElementById('app');
if (root) {
  createApp(root);
  // The first complete render: canvas drawn and matrices typeset once fonts are in.
  requestAnimationFrame(() => {
    void document.fonts.ready.then(() => {
      document.documentElement.dataset.ready = 'true';
      performance.mark('curves-lab:first-render');
    });
  });
}
