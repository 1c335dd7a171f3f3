/**
 * The snippets a course author pastes: the `<curves-figure>` web component and
 * the iframe embed (with the five-line script that lets the page fit the
 * frame's height). Pure string building, tested in Node.
 */

/** The parts a single-curve figure can show (the `parts` attribute). */
export const PART_NAMES = ['curve', 'plot', 'matrices', 'table', 'controls'] as const;
export type PartName = (typeof PART_NAMES)[number];

/** What a figure shows when `parts` is absent: everything but the geometry table. */
export const DEFAULT_PARTS: readonly PartName[] = ['curve', 'plot', 'matrices', 'controls'];

/** The scenes embedded as a composed single-curve figure (the others are embedded whole). */
export const CURVE_FIGURE_SCENES = ['lab', 'hermite', 'bezier'] as const;

/** A figure to embed: a scene and its URL state (as the app's URL holds it). */
export interface EmbedSpec {
  readonly scene: string;
  /** The scene's state: basis, g, t, and any of the scene's own settings. */
  readonly params?: Readonly<Record<string, string>>;
  /** The parts to show (single-curve scenes); all the usual ones when absent. */
  readonly parts?: readonly string[];
  readonly projector?: boolean;
}

/** The message type the iframe posts to its parent with its content height. */
export const HEIGHT_MESSAGE = 'curves-lab:height';

// dim: the lab in space (dim="3", G in three columns).
const CURVE_ATTRIBUTES = ['basis', 'g', 't', 'dim'] as const;

function attr(value: string): string {
  return value.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
}

/** The state as it goes into a URL, `scene` first. */
export function embedQuery(spec: EmbedSpec): string {
  const q = new URLSearchParams({ scene: spec.scene });
  for (const [key, value] of Object.entries(spec.params ?? {})) {
    if (key !== 'scene' && key !== 'parts' && key !== 'projector') q.set(key, value);
  }
  if (spec.parts?.length) q.set('parts', spec.parts.join(' '));
  if (spec.projector) q.set('projector', '1');
  // "," and ";" need no escape in a query: keep g readable, as an author would type it.
  return q.toString().replace(/%2C/gi, ',').replace(/%3B/gi, ';');
}

/** `<script type="module" src="…"></script>` and the element with the state as attributes. */
export function componentSnippet(spec: EmbedSpec, scriptUrl: string): string {
  const attrs: string[] = [`scene="${attr(spec.scene)}"`];
  const rest = new URLSearchParams();
  for (const [key, value] of Object.entries(spec.params ?? {})) {
    if ((CURVE_ATTRIBUTES as readonly string[]).includes(key))
      attrs.push(`${key}="${attr(value)}"`);
    else if (key !== 'scene' && key !== 'parts' && key !== 'projector') rest.set(key, value);
  }
  if (rest.size) attrs.push(`params="${attr(rest.toString())}"`);
  if (spec.parts?.length) attrs.push(`parts="${attr(spec.parts.join(' '))}"`);
  if (spec.projector) attrs.push('projector');
  return [
    `<script type="module" src="${attr(scriptUrl)}"></script>`,
    `<curves-figure ${attrs.join(' ')}></curves-figure>`,
  ].join('\n');
}

/** The iframe's address: `embed.html?scene=…`. */
export function iframeUrl(spec: EmbedSpec, embedPageUrl: string): string {
  return `${embedPageUrl}?${embedQuery(spec)}`;
}

/**
 * The frame, sandboxed to scripts only, and the host's five lines that set
 * each Curves Lab frame's height from the message it posts.
 */
export function iframeSnippet(
  spec: EmbedSpec,
  embedPageUrl: string,
  title = 'Curves Lab figure',
): string {
  return [
    `<iframe src="${attr(iframeUrl(spec, embedPageUrl))}" title="${attr(title)}" sandbox="allow-scripts" loading="lazy" style="width: 100%; height: 640px; border: 0"></iframe>`,
    HOST_RESIZE_SCRIPT,
  ].join('\n');
}

/** Five lines for the host page: fits every Curves Lab frame to the height it reports. */
export const HOST_RESIZE_SCRIPT = `<script>
  addEventListener('message', (e) => {
    for (const f of document.querySelectorAll('iframe'))
      if (f.contentWindow === e.source && e.data?.type === '${HEIGHT_MESSAGE}') f.style.height = e.data.height + 'px';
  });
</script>`;

/** Where the component script and the iframe page live, beside the app at `appUrl`. */
export function embedUrls(appUrl: string): { script: string; page: string } {
  const base = new URL('./', appUrl);
  return {
    script: new URL('embed/curves-figure.js', base).href,
    page: new URL('embed.html', base).href,
  };
}
