/** Entry point of the app. Readiness (`html[data-ready]`) is src/ui/kit/readiness.ts's. */
import 'katex/dist/katex.min.css';
import './styles.css';
import { createApp } from './ui/shell/app';
import { whenSceneReady } from './ui/kit/readiness';

const root = document.getElementById('app');
if (root) {
  // `npm run bench` needs its hooks on window before the first scene mounts; nobody else
  // pays for them (they pull in KaTeX, which the contents page does without).
  const params = new URLSearchParams(location.search);
  const benching = params.get('bench') === '1';
  // `view=print` (and the handout) is paper, not the app: its own chunk, loaded only for it.
  const view = params.get('view');
  if (view === 'print' || view === 'handout')
    void import('./ui/shell/print/printPage').then((m) => m.createPrintPage(root));
  else if (benching) {
    void import('./ui/shell/benchHooks').then((m) => {
      m.installBenchHooks();
      createApp(root);
    });
  } else createApp(root);
  // The offline copy's precache (every scene, every font) must not compete with the first
  // scene for the network and the CPU: register the worker once that scene is ready.
  void whenSceneReady().then(() => import('./embed/registerServiceWorker'));
}
