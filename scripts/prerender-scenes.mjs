/**
 * Scenes that arrive typeset (issue 20): at build time each scene of src/ui/scenes/catalog.ts
 * is opened in its default state (`?scene=<id>`) by the app's own code, in Node, in a
 * happy-dom document, with KaTeX typesetting as in the browser; what the app's element then
 * holds is that scene's prerendered page. The browser shows it as the first paint and fills
 * the typeset cache from it (src/ui/kit/texCache.ts), so the app takes the page over without
 * typesetting what is already right.
 *
 * happy-dom has no canvas and no layout: canvases get a context that draws nothing (their
 * pixels are the app's to draw), every box measures 0, and fonts count as loaded. A page
 * therefore carries the scene's text, controls and formulas, never its pictures.
 */
import { GlobalRegistrator } from '@happy-dom/global-registrator';
import { mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { build } from 'vite';
import { SHELL_SCENE, headerShell } from './header-shell.mjs';

/** A 2D context that accepts every call and draws nothing; text measures by its length. */
function silentContext() {
  const state = {};
  const calls = {
    measureText: (text) => ({
      width: String(text).length * 7,
      actualBoundingBoxAscent: 8,
      actualBoundingBoxDescent: 2,
      fontBoundingBoxAscent: 9,
      fontBoundingBoxDescent: 3,
    }),
    getTransform: () => new DOMMatrix(),
    getLineDash: () => [],
    createLinearGradient: () => ({ addColorStop() {} }),
    createRadialGradient: () => ({ addColorStop() {} }),
    createPattern: () => null,
    getImageData: (_x, _y, w, h) => ({
      data: new Uint8ClampedArray(w * h * 4),
      width: w,
      height: h,
    }),
  };
  return new Proxy(state, {
    get: (target, key) => (key in target ? target[key] : (calls[key] ?? (() => undefined))),
    set: (target, key, value) => {
      target[key] = value;
      return true;
    },
  });
}

/**
 * What a control holds is a property (value, checked, the selected option), which HTML does not
 * carry: written as attributes, so that the page shows the controls as the scene set them.
 */
function reflectFormState(root) {
  for (const input of root.querySelectorAll('input')) {
    if (input.type === 'checkbox' || input.type === 'radio')
      input.toggleAttribute('checked', input.checked);
    else input.setAttribute('value', input.value);
  }
  for (const select of root.querySelectorAll('select')) {
    for (const option of select.options) option.toggleAttribute('selected', option.selected);
  }
  for (const area of root.querySelectorAll('textarea')) area.textContent = area.value;
}

/** A browser's globals from happy-dom, Node's own timers kept (Vite's server needs them). */
function installDocument(url) {
  const timers = {
    setTimeout,
    clearTimeout,
    setInterval,
    clearInterval,
    setImmediate,
    queueMicrotask,
  };
  GlobalRegistrator.register({ url, width: 1280, height: 800 });
  Object.assign(globalThis, timers);
  document.write('<!doctype html><html lang="en"><head></head><body></body></html>');
  // KaTeX refuses quirks mode; happy-dom's document does not say which mode it is in.
  Object.defineProperty(document, 'compatMode', { value: 'CSS1Compat' });
  const fonts = {
    ready: Promise.resolve(),
    status: 'loaded',
    load: () => Promise.resolve([]),
    check: () => true,
    add() {},
    addEventListener() {},
    removeEventListener() {},
  };
  Object.defineProperty(document, 'fonts', { value: fonts });
  const context = silentContext();
  HTMLCanvasElement.prototype.getContext = () => context;
}

/** The app's code for Node: one SSR bundle of scripts/prerender-entry.ts, in a folder of its own. */
async function bundleForNode(root, outDir) {
  await build({
    root,
    configFile: false,
    logLevel: 'error',
    publicDir: false,
    build: {
      ssr: join(root, 'scripts/prerender-entry.ts'),
      outDir,
      emptyOutDir: true,
      target: 'node20',
      rolldownOptions: { output: { entryFileNames: 'prerender.mjs', codeSplitting: false } },
    },
  });
  return pathToFileURL(join(outDir, 'prerender.mjs')).href;
}

/**
 * The prerendered page of every scene (id → the HTML of the app's element, `#app`, once the
 * scene's default state is ready) and the header shell of index.html (`headerShell`). `root`
 * is the project's root (where index.html is).
 */
export async function prerenderScenes(root) {
  // Inside the project, so that the bundle's packages (KaTeX, qr) resolve from its node_modules.
  mkdirSync(join(root, 'node_modules/.cache'), { recursive: true });
  const outDir = mkdtempSync(join(root, 'node_modules/.cache/prerender-'));
  try {
    const bundle = await bundleForNode(root, outDir);
    installDocument('http://localhost/');
    try {
      return await prerenderEach(await import(bundle));
    } finally {
      await GlobalRegistrator.unregister();
    }
  } finally {
    rmSync(outDir, { recursive: true, force: true });
  }
}

async function prerenderEach({
  createApp,
  whenSceneReady,
  loadKatex,
  SCENE_CATALOG,
  stampElements,
}) {
  await loadKatex();
  // The browser's app adopts the page's elements by these numbers (src/ui/kit/adoption.ts).
  stampElements();
  const pages = {};
  let header = '';
  for (const { id } of SCENE_CATALOG) {
    // Each scene as a first visit opens it: its URL, nothing remembered.
    history.replaceState(null, '', `/?scene=${id}`);
    sessionStorage.clear();
    localStorage.clear();
    const element = document.createElement('div');
    element.id = 'app';
    element.className = 'app';
    document.body.replaceChildren(element);
    const app = createApp(element);
    await whenSceneReady();
    if (element.querySelector('.scene-host')?.dataset.scene !== id)
      throw new Error(`prerender: the ${id} scene did not mount`);
    reflectFormState(element);
    pages[id] = element.innerHTML;
    if (id === SHELL_SCENE) header = headerShell(element.querySelector('.app-header'));
    app.destroy();
  }
  if (!header)
    throw new Error(`prerender: the header shell's scene, ${SHELL_SCENE}, is not in the catalogue`);
  return { pages, header };
}
