/**
 * `embed.html` without parameters: how to embed, for course authors, with the
 * snippets to copy and live figures made by those very snippets.
 */
import appCss from '../styles.css?raw';
import dialogCss from '../ui/shell/exportEmbedDialog.css?raw';
import docsCss from './docs.css?raw';
import { h } from '../ui/kit/dom';
import { snippetBlock } from '../ui/shell/exportEmbedDialog';
import type { EmbedSpec } from '../ui/shell/exportSnippets';
import {
  HEIGHT_MESSAGE,
  HOST_RESIZE_SCRIPT,
  PART_NAMES,
  componentSnippet,
  embedUrls,
  iframeSnippet,
  iframeUrl,
} from '../ui/shell/exportSnippets';
import { SCENE_CATALOG } from '../ui/scenes/catalog';
import { applyToDocument } from '../ui/kit/settings';

const HERMITE: EmbedSpec = {
  scene: 'hermite',
  params: { g: '0,0;4,0;3,6;3,-6', t: '0.3' },
  parts: ['curve', 'plot', 'matrices'],
};
const BEZIER: EmbedSpec = {
  scene: 'bezier',
  params: { g: '0,0;1,3;4,3;5,0', t: '0.5' },
  parts: ['curve', 'matrices'],
};
const IFRAME: EmbedSpec = {
  scene: 'lab',
  params: { basis: 'catmull-rom', g: '-2,-1;0,0;4,3;7,2', t: '0.5' },
};

/** A live figure, exactly as the snippet writes it. */
function figureFor(spec: EmbedSpec): HTMLElement {
  const el = document.createElement('curves-figure');
  el.setAttribute('scene', spec.scene);
  for (const [key, value] of Object.entries(spec.params ?? {})) el.setAttribute(key, value);
  if (spec.parts) el.setAttribute('parts', spec.parts.join(' '));
  return el;
}

const code = (text: string): HTMLElement => h('code', { text });

function attributeTable(): HTMLElement {
  const rows: [string, string][] = [
    ['scene', `Which figure: ${SCENE_CATALOG.map((s) => s.id).join(', ')}. Default lab.`],
    [
      'basis',
      'hermite, bezier, catmull-rom or bspline (the lab; the lecture scenes keep their own).',
    ],
    [
      'g',
      'The geometry vector, rows separated by “;”: x1,y1;x2,y2;x3,y3;x4,y4 (Hermite: P1;P4;R1;R4).',
    ],
    ['t', 'The parameter, 0 to 1.'],
    [
      'dim',
      'The lab only: 3 shows the curve in space, with g=x1,y1,z1;…;x4,y4,z4 and G, C 4×3 (the whole lab scene). Default 2.',
    ],
    [
      'parts',
      `Which parts of a single-curve figure show: ${PART_NAMES.join(', ')}. Default: all but table.`,
    ],
    ['projector', 'Present: larger type for a lecture hall.'],
    ['params', 'Other settings of a whole scene, as in its URL, e.g. casteljau=0&tangents=full.'],
  ];
  return h(
    'table',
    { class: 'docs-table' },
    h('thead', {}, h('tr', {}, h('th', { text: 'Attribute' }), h('th', { text: 'Meaning' }))),
    h(
      'tbody',
      {},
      ...rows.map(([name, text]) => h('tr', {}, h('td', {}, code(name)), h('td', { text }))),
    ),
  );
}

/** 1. The web component: the snippet, two live figures, the event and the attributes. */
function componentSection(script: string): HTMLElement {
  const changeLog = h('output', { class: 'docs-log', text: 'Drag a point of the Bezier figure.' });
  const bezier = figureFor(BEZIER);
  bezier.addEventListener('change', (e) => {
    const d = (e as CustomEvent<{ g?: string; t?: number }>).detail;
    changeLog.textContent = `change: g = ${d.g ?? ''}, t = ${d.t ?? ''}`;
  });
  return h(
    'section',
    {},
    h('h2', { text: '1. The web component' }),
    h('p', {
      text: 'For pages you can put a script in. Load the script once, then place as many figures as you like; each is independent, and the page’s styles cannot disturb it.',
    }),
    snippetBlock('Web component snippet', componentSnippet(HERMITE, script)).element,
    h('div', { class: 'docs-example' }, figureFor(HERMITE)),
    h(
      'p',
      {},
      'Authors who script get a ',
      code('change'),
      ' event, and the attributes read back:',
    ),
    snippetBlock(
      'Event snippet',
      `document.querySelector('curves-figure').addEventListener('change', (e) => {\n  console.log(e.detail.scene, e.detail.basis, e.detail.g, e.detail.t);\n});`,
    ).element,
    snippetBlock('Bezier snippet', componentSnippet(BEZIER, script)).element,
    h('div', { class: 'docs-example' }, bezier, changeLog),
    h('h3', { text: 'Attributes' }),
    attributeTable(),
    h(
      'p',
      {},
      'Methods for scripts: ',
      code('toPNG()'),
      ' (a 2× PNG Blob), ',
      code('toSVG()'),
      ', ',
      code('toTeX()'),
      ' (the live matrices as LaTeX, for amsmath and xcolor; ',
      code("toTeX({ colors: 'plain' })"),
      ' without colour), and the promise ',
      code('ready'),
      '.',
    ),
  );
}

/** 2. The iframe, sandboxed, with the host script that fits its height. */
function iframeSection(page: string): HTMLElement {
  const frame = h('iframe', {
    src: iframeUrl(IFRAME, page),
    title: 'Lab figure, Catmull-Rom basis — Curves Lab',
    sandbox: 'allow-scripts',
    loading: 'lazy',
    class: 'docs-frame',
  });
  // The host script of the snippet, as this page runs it.
  window.addEventListener('message', (e: MessageEvent<{ type?: string; height?: number }>) => {
    if (e.source === frame.contentWindow && e.data?.type === HEIGHT_MESSAGE) {
      frame.style.height = `${Number(e.data.height)}px`;
    }
  });
  return h(
    'section',
    {},
    h('h2', { text: '2. The iframe, for an LMS' }),
    h('p', {
      text: 'Moodle, Canvas and most LMSs take an iframe where they refuse scripts. The frame runs sandboxed (scripts only, no storage, no access to your page) and reports its height; the five-line script below lets your page fit it. Where scripts are not allowed at all, leave the script out: the frame keeps its fixed height.',
    }),
    snippetBlock('Iframe snippet', iframeSnippet(IFRAME, page, 'Lab figure — Curves Lab')).element,
    h('div', { class: 'docs-example' }, frame),
    h('p', {}, 'The host script on its own, once per page:'),
    snippetBlock('Host resize script', HOST_RESIZE_SCRIPT).element,
  );
}

/** 3. The single file, for a lecture hall without network. */
function offlineSection(): HTMLElement {
  return h(
    'section',
    {},
    h('h2', { text: '3. No network in the lecture hall' }),
    h(
      'p',
      {},
      'Download ',
      h('a', { href: './curves-lab.html', download: 'curves-lab.html', text: 'curves-lab.html' }),
      ' — the whole app in one file — put it on a USB stick and double-click it. The hosted app also keeps working offline after a first visit.',
    ),
    h(
      'p',
      { class: 'docs-small' },
      'LMS notes, CSP and hosting: see EMBEDDING.md in the Curves Lab repository.',
    ),
  );
}

export function showDocs(): void {
  applyToDocument();
  const style = document.createElement('style');
  style.textContent = [appCss, dialogCss, docsCss].join('\n');
  document.head.append(style);
  document.documentElement.classList.add('cf-docs-page');

  const { script, page } = embedUrls(location.href);
  const main = h(
    'main',
    { class: 'docs' },
    h(
      'header',
      { class: 'docs-head' },
      h('p', { class: 'docs-brand' }, h('a', { href: './', text: 'Curves Lab' })),
      h('h1', { text: 'Live figures in your course pages' }),
      h('p', {
        text: 'Any figure of the lecture — with its matrices alive — in a course site, lecture notes or an LMS, from one snippet. Readers drag, the numbers follow; nothing to install.',
      }),
    ),
    componentSection(script),
    iframeSection(page),
    offlineSection(),
  );
  document.body.append(main);
  document.title = 'Embed a live figure · Curves Lab';
  document.documentElement.dataset.ready = 'true';
}
