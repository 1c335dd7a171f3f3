/**
 * `embed.html`: with `?scene=…` one figure without the app's chrome, for an
 * iframe (it tells its parent its height); without parameters, the page that
 * shows course authors how to embed, with live examples.
 *
 * Built as a classic script with its fonts inlined (vite.config.ts): a frame
 * sandboxed to `allow-scripts` has an opaque origin, and module scripts or
 * fonts fetched from there would need CORS headers a course's server may not
 * send. Nothing here touches storage.
 */
import { HEIGHT_MESSAGE } from '../ui/shell/exportSnippets';
import { defineCurvesFigure } from './element';
import { showDocs } from './docsPage';

defineCurvesFigure();

const PAGE_KEYS = ['scene', 'basis', 'g', 't', 'dim', 'parts', 'theme'] as const;

/** Posts the page's content height to the parent frame now and whenever `target` resizes. */
export function reportHeight(target: HTMLElement): () => void {
  if (window.parent === window) return () => undefined;
  let last = -1;
  const post = (): void => {
    const height = Math.ceil(document.documentElement.getBoundingClientRect().height);
    if (height === last) return;
    last = height;
    // Only a height is sent, so any parent may read it.
    window.parent.postMessage({ type: HEIGHT_MESSAGE, height }, '*');
  };
  const observer = new ResizeObserver(post);
  observer.observe(target);
  post();
  return () => observer.disconnect();
}

function showFigure(params: URLSearchParams): void {
  document.documentElement.classList.add('cf-embed-page');
  const style = document.createElement('style');
  // The frame is the figure: no margins, the host page's background shows through.
  style.textContent =
    'html.cf-embed-page,html.cf-embed-page body{margin:0;padding:0;background:transparent}' +
    'html.cf-embed-page main{display:flow-root}';
  document.head.append(style);

  const figure = document.createElement('curves-figure');
  const rest = new URLSearchParams();
  for (const [key, value] of params) {
    if ((PAGE_KEYS as readonly string[]).includes(key)) figure.setAttribute(key, value);
    else if (key === 'projector') figure.toggleAttribute('projector', value !== '0');
    else rest.append(key, value);
  }
  if (rest.size) figure.setAttribute('params', rest.toString());
  const wrap = document.createElement('main');
  wrap.append(figure);
  document.body.append(wrap);
  document.title = `${params.get('scene') ?? 'Figure'} · Curves Lab`;
  reportHeight(wrap);
  void figure.ready.then(() => {
    document.documentElement.dataset.ready = 'true';
  });
}

const params = new URLSearchParams(location.search);
if (params.has('scene')) showFigure(params);
else showDocs();
