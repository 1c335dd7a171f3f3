/**
 * No waterfall on a first visit (issue 20): Vite writes `<link rel=modulepreload>` for the
 * entry's static imports only, so the scene a URL names (`?scene=bezier`, a dynamic import)
 * used to be requested only once the entry had arrived and run, and its fonts only once it was
 * typeset. This plugin writes, at build time, a map from each scene of src/ui/scenes/catalog.ts
 * to the files its chunk needs beyond the entry's (JS, CSS, KaTeX's everyday woff2 faces), and a
 * small classic script that the page runs before the entry: it reads `?scene=` and asks for that
 * scene's files at once. It is a file of its own (`assets/scenePreload-<hash>.js`), not an inline
 * script, so the strict CSP (`script-src 'self'`) still holds; `async`, so it never holds up
 * the parser (index.html's header shell paints without it, scripts/header-shell.mjs) and runs
 * as soon as it has come — a `defer` script waits for the page's stylesheet first, which put
 * the scene's requests ~50 ms after the entry's, and a plain one held the shell's first paint
 * until it had come and run (lab first paint 370–455 ms against 226–243 ms for the stylesheet,
 * the entry held back, at load 4–5). It is a few hundred bytes beside a 58 kB entry that waits
 * for that stylesheet, so it runs first; if it ever ran after the entry, the app would start
 * without its page (as in dev) and nothing would break. It also gives the document the look
 * the app will give it (dark, projector, paper), mostly before the shell's first paint; a dark
 * system's shell is dark from its first paint whatever the order (styles.css).
 *
 * What the script adds is what Vite's own preload helper would ask for when the entry imports
 * the scene, so the helper finds the links and asks for nothing twice: modulepreload for JS;
 * `preload as=style` for CSS (the helper then adds the real stylesheet and waits for it, so a
 * scene never mounts unstyled); `preload as=font` with `crossorigin` for fonts (font requests
 * are CORS requests).
 *
 * A scene's own dynamic imports are left out (the lab's 3D workbench): the scene fetches them
 * when it needs them, and so does the script, where the URL says so (`ON_DEMAND`).
 *
 * The script also lets the app fetch any other scene's page later
 * (`window.__curvesLabScenePage(id)`): the app asks for the next and the previous scene's at
 * idle, so stepping through the lecture copies their formulas rather than typesetting them.
 *
 * Only the app build uses it: the single file inlines every chunk, the embed is one module.
 */
import { createHash } from 'node:crypto';
import EVERYDAY from '../src/ui/kit/katexFaces.json' with { type: 'json' };
import { scenePageName } from './vite-scene-prerender.mjs';

/** The app's stored settings (src/ui/kit/storedSettings.ts; a unit test holds them equal). */
export const SETTINGS_KEY = 'curves-lab:settings';
export const MAX_STORED_LENGTH = 1000;

const EVERYDAY_FONT_FILES = EVERYDAY.map((f) => f.file);

const SCENE_ENTRY = /\/src\/ui\/scenes\/([\w-]+)\/index\.ts$/;

function chunksOf(bundle) {
  const out = new Map();
  for (const item of Object.values(bundle)) if (item.type === 'chunk') out.set(item.fileName, item);
  return out;
}

/** The chunk and every chunk it imports statically, transitively. */
function staticClosure(chunks, from) {
  const seen = new Set();
  const visit = (file) => {
    if (seen.has(file)) return;
    seen.add(file);
    for (const next of chunks.get(file)?.imports ?? []) visit(next);
  };
  visit(from);
  return seen;
}

const cssOf = (chunk) => [...(chunk?.viteMetadata?.importedCss ?? [])];

/** The map, from a finished app bundle (its entry and the scenes' dynamic entries). */
export function scenePreloadMap(bundle, fontFiles = EVERYDAY_FONT_FILES) {
  const chunks = chunksOf(bundle);
  const entry = [...chunks.values()].find((c) => c.isEntry);
  if (!entry) throw new Error('scene preloads: the bundle has no entry chunk');
  const loaded = staticClosure(chunks, entry.fileName);
  const loadedCss = new Set([...loaded].flatMap((f) => cssOf(chunks.get(f))));
  const fonts = fontFiles.map((stem) => {
    const asset = Object.values(bundle).find(
      (a) =>
        a.type === 'asset' && a.fileName.endsWith('.woff2') && a.names.includes(`${stem}.woff2`),
    );
    if (!asset) throw new Error(`scene preloads: no ${stem}.woff2 in the bundle`);
    return asset.fileName;
  });
  const map = {};
  for (const chunk of chunks.values()) {
    const id = chunk.isDynamicEntry ? SCENE_ENTRY.exec(chunk.facadeModuleId ?? '')?.[1] : undefined;
    if (!id) continue;
    const js = [...staticClosure(chunks, chunk.fileName)].filter((f) => !loaded.has(f));
    const css = [...new Set(js.flatMap((f) => cssOf(chunks.get(f))))].filter(
      (f) => !loadedCss.has(f),
    );
    const page = Object.values(bundle).find(
      (a) => a.type === 'asset' && a.names?.includes(scenePageName(id)),
    );
    map[id] = [...js, ...css, ...fonts, ...(page ? [page.fileName] : [])];
  }
  return map;
}

/**
 * Parts a scene fetches on demand (a dynamic import of its own) that its URL can ask for from
 * the start: `?scene=lab&dim=3` opens the lab in 3D, whose workbench (and the 3D view) the lab
 * in 2D never fetches. For such a URL they are preloaded with the scene.
 */
export const ON_DEMAND = [
  { scene: 'lab', key: 'dim', value: '3', module: /\/src\/ui\/scenes\/lab\/spaceWorkbench\.ts$/ },
];

/** Each on-demand part's files beyond the entry's and its scene's, from the same bundle. */
export function onDemandPreloads(bundle, map, parts = ON_DEMAND) {
  const chunks = chunksOf(bundle);
  const entry = [...chunks.values()].find((c) => c.isEntry);
  const loaded = entry ? staticClosure(chunks, entry.fileName) : new Set();
  const loadedCss = new Set([...loaded].flatMap((f) => cssOf(chunks.get(f))));
  return parts.map(({ scene, key, value, module }) => {
    const chunk = [...chunks.values()].find((c) => module.test(c.facadeModuleId ?? ''));
    if (!chunk) throw new Error(`scene preloads: no chunk of its own for ${module}`);
    const own = new Set(map[scene] ?? []);
    const js = [...staticClosure(chunks, chunk.fileName)].filter(
      (f) => !loaded.has(f) && !own.has(f),
    );
    const css = [...new Set(js.flatMap((f) => cssOf(chunks.get(f))))].filter(
      (f) => !loadedCss.has(f) && !own.has(f),
    );
    return { scene, key, value, files: [...js, ...css] };
  });
}

/**
 * The classic script the page runs before its entry. Files are named relative to the script
 * (all of them sit in assets/ beside it), so the build works from any path, as `base: './'`
 * promises.
 */
export function scenePreloadScript(map, onDemand = []) {
  const files = [
    ...new Set([...Object.values(map).flat(), ...onDemand.flatMap((p) => p.files)]),
  ].sort();
  const index = new Map(files.map((f, i) => [f, i]));
  const scenes = Object.fromEntries(
    Object.entries(map).map(([id, list]) => [id, list.map((f) => index.get(f))]),
  );
  const parts = onDemand.map(({ scene, key, value, files: list }) => [
    scene,
    key,
    value,
    list.map((f) => index.get(f)),
  ]);
  const names = files.map((f) => f.slice(f.lastIndexOf('/') + 1));
  return `// Curves Lab: the files of the scene in the URL, asked for with the entry (scripts/vite-scene-preloads.mjs).
(function () {
  var files = ${JSON.stringify(names)};
  var scenes = ${JSON.stringify(scenes)};
  var parts = ${JSON.stringify(parts)};
  var query = new URLSearchParams(location.search);
  var id = query.get('scene');
  var view = query.get('view');
  // Paper first, before a request: it hides index.html's header shell (styles.css).
  var paper = view === 'print' || view === 'handout';
  if (paper) document.documentElement.classList.add('paper-view');
  var own = id !== null && Object.prototype.hasOwnProperty.call(scenes, id) ? scenes[id] : [];
  for (var p = 0; p < parts.length; p++)
    if (parts[p][0] === id && query.get(parts[p][1]) === parts[p][2]) own = own.concat(parts[p][3]);
  var here = document.currentScript.src;
  var page;
  for (var i = 0; i < own.length; i++) {
    var name = files[own[i]];
    var href = new URL(name, here).href;
    if (/\\.html$/.test(name)) {
      page = href;
      continue;
    }
    var link = document.createElement('link');
    if (/\\.js$/.test(name)) link.rel = 'modulepreload';
    else {
      link.rel = 'preload';
      link.as = /\\.css$/.test(name) ? 'style' : 'font';
      if (link.as === 'font') link.type = 'font/woff2';
    }
    link.crossOrigin = '';
    link.href = href;
    document.head.appendChild(link);
  }
  if (page) window.__curvesLabPrerendered = prerendered(id, page);
  // After the requests: its first reads of storage and of the media took 4–16 ms at load 4.
  if (!paper) screenLook(document.documentElement);
  // Any other scene's page, fetched when the app asks (the next and previous scenes, at idle:
  // src/ui/shell/neighbours.ts), so a step through the lecture copies their formulas.
  window.__curvesLabScenePage = function (scene) {
    var list = Object.prototype.hasOwnProperty.call(scenes, scene) ? scenes[scene] : [];
    for (var j = 0; j < list.length; j++)
      if (/\\.html$/.test(files[list[j]])) return prerendered(scene, new URL(files[list[j]], here).href);
    return Promise.resolve(undefined);
  };

  // The document's classes as the app will set them (src/ui/kit/settings.ts), for index.html's
  // header shell: a dark system, a stored projector mode. The app sets them again, from what it
  // validated. (Paper, above, is print/printPage.ts's class.)
  function screenLook(root) {
    try {
      if (window.matchMedia('(prefers-color-scheme: dark)').matches) root.classList.add('dark');
      var stored = window.localStorage.getItem(${JSON.stringify(SETTINGS_KEY)});
      if (stored && stored.length <= ${MAX_STORED_LENGTH} && JSON.parse(stored).projector === true)
        root.classList.add('projector');
    } catch (e) {
      // Unreadable storage or settings: the app says so, and the page starts as it would.
    }
  }

  // The scene's prerendered page, parsed (inert: a parsed document runs nothing), for the entry
  // to take its typeset formulas from (src/ui/shell/prerendered.ts).
  function prerendered(scene, href) {
    return fetch(href)
      .then(function (response) {
        return response.ok ? response.text() : undefined;
      })
      .then(function (html) {
        if (html === undefined) return undefined;
        var doc = new DOMParser().parseFromString('<!doctype html><body>' + html, 'text/html');
        return { scene: scene, body: doc.body };
      })
      .catch(function () {
        return undefined;
      });
  }
})();
`;
}

/** @returns {import('vite').Plugin} */
export function scenePreloads() {
  return {
    name: 'curves-lab:scene-preloads',
    apply: 'build',
    generateBundle: {
      // After vite:build-html has written index.html into the bundle.
      order: 'post',
      handler(_options, bundle) {
        const html = bundle['index.html'];
        if (!html || html.type !== 'asset') return;
        const map = scenePreloadMap(bundle);
        for (const list of Object.values(map)) {
          const outside = list.find((f) => !f.startsWith('assets/') || f.includes('/', 7));
          if (outside) throw new Error(`scene preloads: ${outside} is not directly in assets/`);
        }
        const source = scenePreloadScript(map, onDemandPreloads(bundle, map));
        const hash = createHash('sha256').update(source).digest('base64url').slice(0, 8);
        const fileName = `assets/scenePreload-${hash}.js`;
        this.emitFile({ type: 'asset', fileName, source });
        const tag = `<script async src="./${fileName}"></script>\n    `;
        const page = String(html.source);
        const at = page.indexOf('<script type="module"');
        if (at < 0) throw new Error('scene preloads: index.html has no module script');
        html.source = page.slice(0, at) + tag + page.slice(at);
      },
    },
  };
}
