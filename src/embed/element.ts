/**
 * `<curves-figure>`: one live figure of the lecture in any page.
 *
 *   <curves-figure scene="hermite" g="0,0;4,0;3,6;3,-6" t="0.3"
 *                  parts="curve plot matrices" projector></curves-figure>
 *
 * Attributes are the app's URL state (`scene`, `basis`, `g`, `t`; the practice
 * scene's `kind`, `seed`, `set`, `item`; `params` for a scene's other settings),
 * plus `parts` and `projector`. Changing one updates
 * the figure live; what the reader changes comes back out as attributes and as
 * a `change` event ({ scene, basis, g, geometry, t, params }). The figure lives
 * in a shadow root, so the page's CSS cannot reach it nor its CSS leak out;
 * removing the element releases every listener, observer and frame it held.
 */
import type { GeometryVector } from '../math';
import type { CurveFigureState } from '../ui/parts/curveState';
import type { CurveView } from '../ui/parts/curveView';
import { h } from '../ui/kit/dom';
import { katexLoaded, loadKatex, whenTexSettled } from '../ui/kit/katexView';
import type { OwnTheme } from '../ui/kit/figureTheme';
import { createOwnTheme } from '../ui/kit/figureTheme';
import type { Picture } from '../render/picture';
import { pictureSvg } from '../render/picture';
import { figurePng, figureSvg, picturePng, scenePicture, sceneTex } from '../ui/shell/export';
import { SCENE_CATALOG, sceneEntry } from '../ui/scenes/catalog';
import { sceneDefinition } from '../ui/scenes/all';
import type { Notices } from '../ui/kit/notices';
import { createNotices } from '../ui/kit/notices';
import { onSettingsChange, settings } from '../ui/kit/settings';
import { curveParams, quote } from '../ui/kit/urlState';
import type { CurveFigure } from './curveFigure';
import { createCurveFigure, isCurveScene } from './curveFigure';
import type { CurveSceneId } from '../ui/parts/curveScene';
import {
  essentialFontsSettled,
  katexFontsReady,
  loadEssentialFonts,
  registerKatexFonts,
} from './fonts';
import { parseParts } from './parts';
import type { SceneFigure } from './sceneFigure';
import { createSceneFigure } from './sceneFigure';
import { adoptFigureStyles } from './shadowStyles';

export const TAG_NAME = 'curves-figure';

/** What a `change` event carries, and what `element.state` returns. */
export interface CurvesFigureDetail {
  readonly scene: string;
  readonly basis?: string;
  /** The geometry as the `g` attribute writes it: `x1,y1;x2,y2;x3,y3;x4,y4`. */
  readonly g?: string;
  /** The same rows as numbers, in the lecture's order for the basis. */
  readonly geometry?: readonly (readonly [number, number])[];
  readonly t?: number;
  /** Everything the figure would put in the app's URL. */
  readonly params: Readonly<Record<string, string>>;
}

const OBSERVED = [
  'scene',
  'basis',
  'g',
  't',
  'dim',
  'parts',
  'projector',
  'theme',
  'params',
  'kind',
  'seed',
  'set',
  'item',
] as const;
type Observed = (typeof OBSERVED)[number];
const CURVE_KEYS = ['basis', 'g', 't', 'dim'] as const;
/** The practice scene's state as attributes of their own: `scene="practice" kind="…" seed="7"`. */
const PRACTICE_KEYS = ['kind', 'seed', 'set', 'item'] as const;
/** The URL keys a figure writes as attributes; a whole scene's others go into `params`. */
const ATTRIBUTE_KEYS: readonly string[] = [...CURVE_KEYS, ...PRACTICE_KEYS];

type Mounted =
  | { readonly kind: 'curve'; readonly scene: string; readonly figure: CurveFigure }
  | { readonly kind: 'scene'; readonly scene: string; readonly figure: SceneFigure }
  | { readonly kind: 'none'; readonly scene: string };

const flag = (value: string | null): boolean =>
  value !== null && !/^(false|0|off|no)$/i.test(value.trim());

function curveDetail(scene: string, s: CurveFigureState): CurvesFigureDetail {
  const params = curveParams(s.basis, s.geometry, s.t);
  return {
    scene,
    basis: s.basis,
    g: params.g ?? '',
    geometry: (s.geometry as GeometryVector).map((p) => [p[0], p[1]] as const),
    t: s.t,
    params,
  };
}

const keyOf = (detail: CurvesFigureDetail): string =>
  `${detail.scene}?${new URLSearchParams(Object.entries(detail.params).sort()).toString()}`;

export class CurvesFigureElement extends HTMLElement {
  static get observedAttributes(): readonly string[] {
    return OBSERVED;
  }

  readonly #shadow: ShadowRoot;
  readonly #root: HTMLDivElement;
  readonly #notices: Notices;
  readonly #body: HTMLDivElement;
  #mounted: Mounted | undefined;
  #teardown: (() => void)[] = [];
  /** True while the figure writes its own attributes, so it does not react to itself. */
  #reflecting = false;
  /** The state last announced or set from outside: a `change` fires only when it moves. */
  #known = '';
  #detail: CurvesFigureDetail = { scene: 'lab', params: {} };
  #readyFrame = 0;
  #ready: Promise<void> = Promise.resolve();
  /** The figure's own theme: its `theme` attribute (or the system's scheme) and `projector`. */
  readonly #theme: OwnTheme = createOwnTheme({ dark: false, projector: false });

  constructor() {
    super();
    this.#shadow = this.attachShadow({ mode: 'open' });
    adoptFigureStyles(this.#shadow);
    this.#notices = createNotices();
    this.#body = h('div', { class: 'cf-body' });
    this.#root = h('div', { class: 'cf-root' }, this.#notices.element, this.#body);
    this.#shadow.append(this.#root);
  }

  connectedCallback(): void {
    this.#syncTheme();
    this.#teardown.push(onSettingsChange(() => this.#syncTheme()));
    const onClick = (e: Event): void => this.#followSceneLink(e);
    this.#shadow.addEventListener('click', onClick);
    this.#teardown.push(() => this.#shadow.removeEventListener('click', onClick));
    // Laid out once, with KaTeX's own fonts and KaTeX itself (a dynamic import, inlined in the
    // embed's one file): no reflow when they arrive.
    const doc = this.ownerDocument;
    registerKatexFonts(doc);
    if (essentialFontsSettled(doc) && katexLoaded()) {
      this.#build();
      return;
    }
    let live = true;
    this.#teardown.push(() => (live = false));
    const katexIn = loadKatex().catch(() => undefined);
    const waited = Promise.all([loadEssentialFonts(doc), katexIn]).then(() => {
      if (live && this.isConnected) this.#build();
    });
    // Then whatever #build promised; a figure removed before its fonts came has nothing more to
    // wait for (resolving to itself would be a promise chaining cycle, an unhandled rejection).
    const pending: Promise<void> = waited.then(() =>
      this.#ready === pending ? undefined : this.#ready,
    );
    this.#ready = pending;
  }

  disconnectedCallback(): void {
    this.#unmount();
    while (this.#teardown.length) this.#teardown.pop()?.();
  }

  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (this.#reflecting || old === value || !this.isConnected || !this.#mounted) return;
    const attr = name as Observed;
    if (attr === 'projector' || attr === 'theme') {
      this.#syncTheme();
      return;
    }
    const m = this.#mounted;
    if (m.kind === 'curve' && (attr === 'basis' || attr === 'g' || attr === 't')) {
      this.#notify(m.figure.apply(attr, value));
      this.#detail = curveDetail(m.scene, m.figure.store.get());
      this.#known = keyOf(this.#detail);
      return;
    }
    // A new scene, other parts, or a whole scene's settings: build the figure afresh.
    this.#build();
  }

  // Properties mirror the attributes; the state ones read the live figure.
  get scene(): string {
    return this.getAttribute('scene') ?? 'lab';
  }
  set scene(id: string) {
    this.setAttribute('scene', id);
  }
  get basis(): string | null {
    return this.#detail.basis ?? this.getAttribute('basis');
  }
  set basis(id: string) {
    this.setAttribute('basis', id);
  }
  get g(): string | null {
    return this.#detail.g ?? this.getAttribute('g');
  }
  set g(rows: string) {
    this.setAttribute('g', rows);
  }
  get t(): number | null {
    return this.#detail.t ?? (this.hasAttribute('t') ? Number(this.getAttribute('t')) : null);
  }
  set t(value: number | string) {
    this.setAttribute('t', String(value));
  }
  get parts(): string {
    return this.getAttribute('parts') ?? '';
  }
  set parts(list: string) {
    this.setAttribute('parts', list);
  }
  /** `light`, `dark`, or `auto` (the default: the reader's system scheme). */
  get theme(): 'light' | 'dark' | 'auto' {
    const value = this.getAttribute('theme')?.trim().toLowerCase();
    return value === 'light' || value === 'dark' ? value : 'auto';
  }
  set theme(value: string) {
    this.setAttribute('theme', value);
  }
  get projector(): boolean {
    return flag(this.getAttribute('projector'));
  }
  set projector(on: boolean) {
    this.toggleAttribute('projector', on);
  }
  /** The figure's state now: what a `change` event would carry. */
  get state(): CurvesFigureDetail {
    return this.#detail;
  }
  /** Resolves once the figure has drawn and KaTeX's fonts are in. */
  get ready(): Promise<void> {
    return this.#ready;
  }

  /** The curve view as a PNG at `scale`× (2 by default). */
  toPNG(scale = 2): Promise<Blob> {
    const view = this.#curveView();
    if (view) return figurePng(view, scale);
    const picture = this.#scenePicture();
    if (picture) return picturePng(picture, scale);
    return Promise.reject(new Error(this.#noPicture()));
  }

  /** The curve view as an SVG document (vector, with its handles). */
  toSVG(): string {
    const view = this.#curveView();
    const title = `Curves Lab — ${this.#detail.scene}`;
    if (view) return figureSvg(view, title);
    const picture = this.#scenePicture();
    if (picture) return pictureSvg(picture, title);
    throw new Error(this.#noPicture());
  }

  /**
   * The live matrices as a LaTeX snippet: an `align*` with one `name &= \begin{bmatrix}…`
   * line each, for a document with `amsmath` (and `xcolor`, unless `{ colors: 'plain' }`).
   */
  toTeX(options: { colors?: 'color' | 'plain' } = {}): string {
    if (this.#mounted?.kind === 'curve') this.#mounted.figure.store.flush();
    const colors = options.colors === 'plain' ? 'plain' : 'color';
    return sceneTex(this.#shadow, colors, [`Curves Lab — ${this.#detail.scene}`]) ?? '';
  }

  #curveView(): CurveView | undefined {
    const m = this.#mounted;
    if (m?.kind !== 'curve') return undefined;
    m.figure.store.flush();
    return m.figure.view;
  }

  /** A whole scene's figures as they are drawn now (the lab in 3D: its views as turned). */
  #scenePicture(): Picture | undefined {
    return this.#mounted?.kind === 'scene' ? scenePicture(this.#shadow) : undefined;
  }

  #noPicture(): string {
    return this.#mounted?.kind === 'curve'
      ? 'This figure does not show its curve (add "curve" to its parts).'
      : 'Pictures are exported from the single-curve figures (lab, hermite, bezier).';
  }

  #syncTheme(): void {
    const scheme = this.theme;
    const dark = scheme === 'auto' ? settings().dark : scheme === 'dark';
    this.#root.classList.toggle('dark', dark);
    this.#root.classList.toggle('projector', this.projector);
    // The canvases, the plot and the matrices' colours follow the same choice, live.
    this.#theme.set({ dark, projector: this.projector });
  }

  #notify(messages: readonly string[]): void {
    this.#notices.notify(messages);
  }

  #unmount(): void {
    cancelAnimationFrame(this.#readyFrame);
    this.#readyFrame = 0;
    const m = this.#mounted;
    this.#mounted = undefined;
    if (m && m.kind !== 'none') m.figure.destroy();
    this.#body.replaceChildren();
    this.#notices.clear();
  }

  #build(): void {
    this.#unmount();
    const scene = this.getAttribute('scene')?.trim() || 'lab';
    const params = new URLSearchParams(this.getAttribute('params') ?? '');
    params.set('scene', scene);
    for (const key of ATTRIBUTE_KEYS) {
      const value = this.getAttribute(key);
      if (value !== null) params.set(key, value);
    }
    // The lab in space is the lab scene whole (its 3D view, G's z inputs, the 4×3 matrices).
    const inSpace = scene === 'lab' && params.get('dim') === '3';
    if (isCurveScene(scene) && !inSpace) this.#mountCurve(scene, params);
    else this.#mountScene(scene, params);

    // Ready once the scene has all of itself (the lab's 3D view may still be on its way), no
    // formula waits for KaTeX, a frame has drawn the figure and its type is in.
    const built = this.#mounted;
    const content = built?.kind === 'scene' ? built.figure.ready : Promise.resolve();
    this.#ready = Promise.all([content, whenTexSettled()]).then(
      () =>
        new Promise((resolve) => {
          // Rebuilt meanwhile: the new build's promise is the one `ready` hands out.
          if (this.#mounted !== built) return;
          this.#readyFrame = requestAnimationFrame(() => {
            this.#readyFrame = 0;
            void katexFontsReady(this.ownerDocument).then(resolve);
          });
        }),
    );
  }

  #mountCurve(scene: CurveSceneId, params: URLSearchParams): void {
    const notify = (messages: readonly string[]): void => this.#notify(messages);
    const { parts, messages } = parseParts(this.getAttribute('parts'));
    notify(messages);
    const figure = createCurveFigure(scene, params, parts, notify, this.#theme);
    this.#body.append(figure.element);
    this.#mounted = { kind: 'curve', scene, figure };
    this.#detail = curveDetail(scene, figure.store.get());
    this.#known = keyOf(this.#detail);
    figure.store.subscribe((s) => this.#announce(curveDetail(scene, s)));
  }

  /** Any other scene, whole: mounted as the app mounts it, in this figure's theme. */
  #mountScene(scene: string, params: URLSearchParams): void {
    const card = sceneEntry(scene);
    const definition = card && sceneDefinition(card.id);
    this.#detail = { scene, params: {} };
    this.#known = keyOf(this.#detail);
    if (!card || !definition) {
      this.#notify([
        `There is no scene ${quote(scene)}. A figure can show ${SCENE_CATALOG.map((s) => s.id).join(', ')}.`,
      ]);
      this.#mounted = { kind: 'none', scene };
      return;
    }
    if (this.hasAttribute('parts')) {
      this.#notify([
        `parts chooses among the parts of the single-curve figures (lab, hermite, bezier); the ${card.title} scene is shown whole.`,
      ]);
    }
    let mounting = true;
    const figure = createSceneFigure(card, definition, {
      params,
      notify: (messages) => this.#notify(messages),
      setParams: (p) => {
        const detail = sceneDetail(scene, { ...p });
        if (mounting) {
          this.#detail = detail;
          this.#known = keyOf(detail);
        } else this.#announce(detail);
      },
      theme: this.#theme,
    });
    mounting = false;
    this.#body.append(figure.element);
    this.#mounted = { kind: 'scene', scene, figure };
  }

  /** A change made inside the figure: written back to the attributes, then announced. */
  #announce(detail: CurvesFigureDetail): void {
    const key = keyOf(detail);
    this.#detail = detail;
    if (key === this.#known) return;
    this.#known = key;
    this.#reflect(detail);
    this.dispatchEvent(new CustomEvent<CurvesFigureDetail>('change', { detail, bubbles: true }));
  }

  #reflect(detail: CurvesFigureDetail): void {
    const rest = new URLSearchParams();
    const set: Record<string, string> = {};
    for (const [key, value] of Object.entries(detail.params)) {
      if (ATTRIBUTE_KEYS.includes(key)) set[key] = value;
      else if (key !== 'scene') rest.set(key, value);
    }
    if (this.#mounted?.kind === 'scene' && (rest.size > 0 || this.hasAttribute('params'))) {
      set.params = rest.toString();
    }
    this.#reflecting = true;
    try {
      // The lab taken back into the plane writes no dim: the attribute goes with it.
      if (this.#mounted?.kind === 'scene' && detail.params.dim === undefined)
        this.removeAttribute('dim');
      for (const [key, value] of Object.entries(set)) {
        if (this.getAttribute(key) !== value) this.setAttribute(key, value);
      }
    } finally {
      this.#reflecting = false;
    }
  }

  /**
   * Scenes link to scenes as `?scene=…` (the summary's links; practice's "See it live" with the
   * exercise's state): in a figure, that opens the scene here, in the state the link gives.
   */
  #followSceneLink(event: Event): void {
    const target = event.composedPath()[0];
    const link = target instanceof Element ? target.closest('a[href]') : null;
    const href = link?.getAttribute('href') ?? '';
    if (!href.startsWith('?')) return;
    const query = new URLSearchParams(href.slice(1));
    const next = query.get('scene');
    if (!next) return;
    event.preventDefault();
    query.delete('scene');
    // The old scene's settings do not belong to the new one; quietly, then one rebuild.
    this.#reflecting = true;
    try {
      for (const key of [...ATTRIBUTE_KEYS, 'params', 'parts']) this.removeAttribute(key);
      const rest = new URLSearchParams();
      for (const [key, value] of query) {
        if (ATTRIBUTE_KEYS.includes(key)) this.setAttribute(key, value);
        else rest.append(key, value);
      }
      if (rest.size) this.setAttribute('params', rest.toString());
    } finally {
      this.#reflecting = false;
    }
    if (this.getAttribute('scene') === next) this.#build();
    else this.setAttribute('scene', next);
  }
}

function sceneDetail(scene: string, p: Readonly<Record<string, string>>): CurvesFigureDetail {
  const t = p.t === undefined ? undefined : Number(p.t);
  return {
    scene,
    params: p,
    ...(p.basis !== undefined ? { basis: p.basis } : {}),
    ...(p.g !== undefined ? { g: p.g } : {}),
    ...(t !== undefined && Number.isFinite(t) ? { t } : {}),
  };
}

/** Defines the element once (a page may load the script twice). */
export function defineCurvesFigure(registry: CustomElementRegistry = customElements): void {
  if (!registry.get(TAG_NAME)) registry.define(TAG_NAME, CurvesFigureElement);
}

declare global {
  interface HTMLElementTagNameMap {
    'curves-figure': CurvesFigureElement;
  }
}
