/**
 * The build's scene preloads (scripts/vite-scene-preloads.mjs): from a bundle, the files each
 * scene's chunk needs beyond what the entry loads, and the script that asks for them.
 */
import { describe, expect, it } from 'vitest';
import type { Rolldown } from 'vite';
import {
  MAX_STORED_LENGTH,
  SETTINGS_KEY,
  onDemandPreloads,
  scenePreloadMap,
  scenePreloadScript,
} from '../../scripts/vite-scene-preloads.mjs';
import {
  MAX_STORED_LENGTH as APP_MAX_STORED_LENGTH,
  SETTINGS_KEY as APP_SETTINGS_KEY,
} from '../../src/ui/kit/storedSettings';

const chunk = (
  fileName: string,
  imports: string[],
  extra: { isEntry?: boolean; scene?: string; css?: string[] } = {},
) => ({
  type: 'chunk',
  fileName,
  imports,
  isEntry: extra.isEntry ?? false,
  isDynamicEntry: extra.scene !== undefined,
  facadeModuleId: extra.scene ? `/repo/src/ui/scenes/${extra.scene}/index.ts` : null,
  viteMetadata: { importedCss: new Set(extra.css ?? []), importedAssets: new Set() },
});
const font = (stem: string) => ({
  type: 'asset',
  fileName: `assets/${stem}-h4sh.woff2`,
  names: [`${stem}.woff2`],
});

// The entry imports the store; the lab and the bezier scene share KaTeX's chunk, which the
// entry does not load; bezier has a stylesheet of its own.
const BUNDLE = Object.fromEntries(
  [
    chunk('assets/index-1.js', ['assets/store-2.js'], { isEntry: true, css: ['assets/index.css'] }),
    chunk('assets/store-2.js', []),
    chunk('assets/scene-3.js', ['assets/store-2.js'], { css: ['assets/index.css'] }),
    chunk('assets/lab-4.js', ['assets/scene-3.js', 'assets/store-2.js'], { scene: 'lab' }),
    chunk('assets/bezier-5.js', ['assets/scene-3.js'], {
      scene: 'bezier',
      css: ['assets/bezier.css'],
    }),
    chunk('assets/benchHooks-6.js', ['assets/store-2.js']),
    font('KaTeX_Main-Regular'),
    font('KaTeX_Size1-Regular'),
    { type: 'asset', fileName: 'assets/scene-lab-p4g3.html', names: ['scene-lab.html'] },
  ].map((item) => [item.fileName, item]),
) as unknown as Rolldown.OutputBundle;

// The lab imports its 3D workbench on demand; the workbench needs the 3D view and its CSS.
const WITH_SPACE = {
  ...BUNDLE,
  'assets/lab-4.js': {
    ...chunk('assets/lab-4.js', ['assets/scene-3.js'], { scene: 'lab' }),
    dynamicImports: ['assets/spaceWorkbench-7.js'],
  },
  'assets/spaceWorkbench-7.js': {
    ...chunk('assets/spaceWorkbench-7.js', ['assets/spaceView-8.js', 'assets/lab-4.js']),
    facadeModuleId: '/repo/src/ui/scenes/lab/spaceWorkbench.ts',
    isDynamicEntry: true,
  },
  'assets/spaceView-8.js': chunk('assets/spaceView-8.js', ['assets/store-2.js'], {
    css: ['assets/spaceView.css'],
  }),
} as unknown as Rolldown.OutputBundle;

describe('scenePreloadMap', () => {
  it('lists each scene’s chunks, CSS and the fonts, without what the entry loads', () => {
    expect(scenePreloadMap(BUNDLE, ['KaTeX_Main-Regular'])).toEqual({
      lab: [
        'assets/lab-4.js',
        'assets/scene-3.js',
        'assets/KaTeX_Main-Regular-h4sh.woff2',
        'assets/scene-lab-p4g3.html',
      ],
      bezier: [
        'assets/bezier-5.js',
        'assets/scene-3.js',
        'assets/bezier.css',
        'assets/KaTeX_Main-Regular-h4sh.woff2',
      ],
    });
  });

  it('leaves out what a scene imports only on demand (the lab’s 3D view, a dynamic import)', () => {
    expect(scenePreloadMap(WITH_SPACE, ['KaTeX_Main-Regular']).lab).toEqual([
      'assets/lab-4.js',
      'assets/scene-3.js',
      'assets/KaTeX_Main-Regular-h4sh.woff2',
      'assets/scene-lab-p4g3.html',
    ]);
  });

  it('refuses a font the bundle lacks rather than preloading nothing', () => {
    expect(() => scenePreloadMap(BUNDLE, ['KaTeX_Fraktur-Bold'])).toThrow(/KaTeX_Fraktur-Bold/);
  });
});

describe('onDemandPreloads', () => {
  it('lists the lab’s 3D workbench for dim=3: its chunks and CSS beyond the lab’s own', () => {
    const map = scenePreloadMap(WITH_SPACE, ['KaTeX_Main-Regular']);
    expect(onDemandPreloads(WITH_SPACE, map)).toEqual([
      {
        scene: 'lab',
        key: 'dim',
        value: '3',
        files: ['assets/spaceWorkbench-7.js', 'assets/spaceView-8.js', 'assets/spaceView.css'],
      },
    ]);
  });

  it('refuses an on-demand part the bundle has no chunk for', () => {
    expect(() => onDemandPreloads(BUNDLE, scenePreloadMap(BUNDLE, []))).toThrow(/spaceWorkbench/);
  });
});

describe('scenePreloadScript', () => {
  it('names each file once, relative to the script, and reads the scene from the URL', () => {
    const source = scenePreloadScript(scenePreloadMap(BUNDLE, ['KaTeX_Size1-Regular']));
    expect(source).toContain(
      '["KaTeX_Size1-Regular-h4sh.woff2","bezier-5.js","bezier.css","lab-4.js","scene-3.js","scene-lab-p4g3.html"]',
    );
    expect(source).toContain('{"lab":[3,4,0,5],"bezier":[1,4,2,0]}');
    expect(source).toContain("get('scene')");
  });

  it('adds an on-demand part’s files where the URL asks for it (lab, dim=3)', () => {
    const map = scenePreloadMap(WITH_SPACE, ['KaTeX_Main-Regular']);
    const source = scenePreloadScript(map, onDemandPreloads(WITH_SPACE, map));
    const run = (search: string): string[] => {
      const added: string[] = [];
      const document = {
        currentScript: { src: 'http://x/assets/scenePreload.js' },
        createElement: () => ({}),
        head: { appendChild: (link: { href: string }) => added.push(link.href) },
      };
      // The lab's prerendered page is fetched (never answered here), not linked.
      const fetch = (): Promise<never> => new Promise(() => undefined);
      new Function('location', 'document', 'window', 'fetch', source)(
        { search },
        document,
        {},
        fetch,
      );
      return added.map((href) => href.slice('http://x/assets/'.length));
    };
    expect(run('?scene=lab')).toEqual(['lab-4.js', 'scene-3.js', 'KaTeX_Main-Regular-h4sh.woff2']);
    expect(run('?scene=lab&dim=3')).toEqual([
      'lab-4.js',
      'scene-3.js',
      'KaTeX_Main-Regular-h4sh.woff2',
      'spaceWorkbench-7.js',
      'spaceView-8.js',
      'spaceView.css',
    ]);
    expect(run('?scene=bezier&dim=3')).not.toContain('spaceView-8.js');
  });

  it('fetches another scene’s page when the app asks (a neighbour, at idle)', async () => {
    const source = scenePreloadScript(scenePreloadMap(BUNDLE, ['KaTeX_Size1-Regular']));
    const fetched: string[] = [];
    const window: { __curvesLabScenePage?: (id: string) => Promise<unknown> } = {};
    const document = {
      currentScript: { src: 'http://x/assets/scenePreload.js' },
      createElement: () => ({}),
      head: { appendChild: () => undefined },
    };
    const fetch = (href: string): Promise<never> => {
      fetched.push(href);
      return new Promise(() => undefined);
    };
    new Function('location', 'document', 'window', 'fetch', source)(
      { search: '?scene=bezier' },
      document,
      window,
      fetch,
    );
    expect(fetched, 'the URL’s scene, bezier, has no page').toEqual([]);
    void window.__curvesLabScenePage!('lab');
    expect(fetched).toEqual(['http://x/assets/scene-lab-p4g3.html']);
    await expect(window.__curvesLabScenePage!('bezier')).resolves.toBeUndefined();
    await expect(window.__curvesLabScenePage!('toString')).resolves.toBeUndefined();
    expect(fetched).toHaveLength(1);
  });
});

describe('scenePreloadScript: the look of the page before the first paint', () => {
  /** The classes the script gives the document for a URL, a system scheme and stored settings. */
  const classesFor = (search: string, dark: boolean, stored: string | null): string[] => {
    const source = scenePreloadScript(scenePreloadMap(BUNDLE, ['KaTeX_Size1-Regular']));
    const classes = new Set<string>();
    const document = {
      currentScript: { src: 'http://x/assets/scenePreload.js' },
      documentElement: { classList: { add: (c: string) => classes.add(c) } },
      createElement: () => ({}),
      head: { appendChild: () => undefined },
    };
    const window = {
      matchMedia: (query: string) => ({
        matches: query === '(prefers-color-scheme: dark)' && dark,
      }),
      localStorage: {
        getItem: (key: string) => (key === SETTINGS_KEY ? stored : null),
      },
    };
    const fetch = (): Promise<never> => new Promise(() => undefined);
    new Function('location', 'document', 'window', 'fetch', source)(
      { search },
      document,
      window,
      fetch,
    );
    return [...classes].sort();
  };

  it('is dark on a dark system and projected where projector mode is stored', () => {
    expect(classesFor('?scene=lab', false, null)).toEqual([]);
    expect(classesFor('?scene=lab', true, null)).toEqual(['dark']);
    expect(classesFor('', false, '{"projector":true}')).toEqual(['projector']);
    expect(classesFor('?scene=bezier', true, '{"projector":true}')).toEqual(['dark', 'projector']);
    expect(classesFor('?scene=lab', false, '{"projector":false}')).toEqual([]);
  });

  it('takes nothing odd from storage: garbage, the wrong type, null, too long', () => {
    for (const stored of [
      '{',
      '{"projector":"yes"}',
      'null',
      '[true]',
      `{"projector":true,"x":"${'a'.repeat(MAX_STORED_LENGTH)}"}`,
    ])
      expect(classesFor('?scene=lab', true, stored), stored.slice(0, 30)).toEqual(['dark']);
  });

  it('is paper for the print view and the handout, whatever the screen', () => {
    expect(classesFor('?scene=lab&view=print', true, '{"projector":true}')).toEqual(['paper-view']);
    expect(classesFor('?view=handout', false, null)).toEqual(['paper-view']);
  });

  it('reads the settings the app stores, under its key and its length limit', () => {
    expect(SETTINGS_KEY).toBe(APP_SETTINGS_KEY);
    expect(MAX_STORED_LENGTH).toBe(APP_MAX_STORED_LENGTH);
  });
});
