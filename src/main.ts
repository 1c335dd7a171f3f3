/** Entry point of the app. Readiness (`html[data-ready]`) is src/ui/kit/readiness.ts's. */
import 'katex/dist/katex.min.css';
import './styles.css';
import { createApp } from './ui/shell/app';
import { whenSceneReady } from './ui/kit/readiness';
import { loadKatex } from './ui/kit/katexView';
import { whenIdle } from './ui/kit/idle';
import { takePrerendered } from './ui/shell/prerendered';

/**
 * The app, at once (index.html's copy of its header, scripts/header-shell.mjs, is the first
 * paint; createApp replaces it). Its first scene mounts once the scene's
 * prerendered formulas are in the typeset cache, when the build made them; when the URL asks
 * for the scene's default state, the prerendered scene itself is shown as soon as it has come,
 * and the scene adopts it (ui/shell/prerendered.ts).
 */
async function startApp(root: HTMLElement, benching: boolean): Promise<void> {
  const prerendered = takePrerendered();
  if (benching) (await import('./ui/shell/benchHooks')).installBenchHooks();
  createApp(root, { prerendered });
}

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
  else void startApp(root, benching);
  // The offline copy's precache (every scene, every font) must not compete with the first
  // scene for the network and the CPU: register the worker once that scene is ready. KaTeX
  // too: a prerendered scene needs none for its first frame, its next formula will.
  void whenSceneReady().then(() => {
    void import('./embed/registerServiceWorker');
    whenIdle(() => void loadKatex().catch(() => undefined));
  });
}
