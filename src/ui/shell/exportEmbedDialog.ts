/**
 * The Embed dialog: both snippets for the figure on screen — the web component
 * for pages an author controls, the iframe for an LMS — each with a copy
 * button, and for the single-curve scenes a choice of the parts to show.
 */
import './exportEmbedDialog.css';
import { h } from '../kit/dom';
import type { EmbedSpec, PartName } from './exportSnippets';
import {
  CURVE_FIGURE_SCENES,
  DEFAULT_PARTS,
  PART_NAMES,
  componentSnippet,
  embedUrls,
  iframeSnippet,
} from './exportSnippets';

export interface EmbedDialogState {
  readonly scene: string;
  /** The scene's URL state (basis, g, t, …), e.g. `new URLSearchParams(location.search)`. */
  readonly params?: Readonly<Record<string, string>> | URLSearchParams;
  /** A title for the iframe (read by screen readers); the scene's title is a good one. */
  readonly title?: string;
}

const PART_LABELS: Record<PartName, string> = {
  curve: 'Curve',
  plot: 'Blending plot',
  matrices: 'Matrices',
  table: 'Geometry table',
  controls: 'Controls',
};

/** Copies `text`; falls back to selecting it in `field` for the reader's own copy. */
export async function copyText(text: string, field?: HTMLTextAreaElement): Promise<boolean> {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    if (!field) return false;
    field.focus();
    field.select();
    return false;
  }
}

/** A labelled, read-only snippet with a Copy button and a polite status. */
export function snippetBlock(
  label: string,
  code: string,
): {
  element: HTMLElement;
  set(code: string): void;
} {
  const field = h('textarea', {
    class: 'snippet',
    readonly: true,
    spellcheck: 'false',
    'aria-label': label,
    rows: 3,
  });
  const status = h('span', { class: 'snippet-status', role: 'status', 'aria-live': 'polite' });
  const copy = h('button', { type: 'button', class: 'chip', text: 'Copy' });
  copy.setAttribute('aria-label', `Copy: ${label}`);
  const set = (text: string): void => {
    field.value = text;
    field.rows = Math.min(8, text.split('\n').length + 1);
    status.textContent = '';
  };
  set(code);
  copy.addEventListener('click', () => {
    void copyText(field.value, field).then((ok) => {
      status.textContent = ok ? 'Copied.' : 'Selected: press Ctrl+C (⌘C) to copy.';
    });
  });
  const element = h(
    'div',
    { class: 'snippet-block' },
    field,
    h('div', { class: 'snippet-actions' }, copy, status),
  );
  return { element, set };
}

function recordOf(params: EmbedDialogState['params']): Record<string, string> {
  if (!params) return {};
  if (params instanceof URLSearchParams) return Object.fromEntries(params);
  return { ...params };
}

/**
 * What the snippet shows: a curve figure's parts (kept in `parts`, at least one), or the whole
 * scene when there are none to choose; and the projector size. A change calls `onChange`.
 */
function embedOptions(
  parts: Set<PartName> | undefined,
  onChange: (projector: boolean) => void,
): HTMLElement {
  const options = h('fieldset', { class: 'embed-options' }, h('legend', { text: 'Show' }));
  const big = h('input', { type: 'checkbox' });
  const changed = (): void => onChange(big.checked);
  if (parts) {
    for (const part of PART_NAMES) {
      const input = h('input', { type: 'checkbox' });
      input.checked = parts.has(part);
      input.addEventListener('change', () => {
        if (input.checked) parts.add(part);
        else if (parts.size > 1) parts.delete(part);
        else input.checked = true; // a figure shows at least one part
        changed();
      });
      options.append(h('label', { class: 'check' }, input, ` ${PART_LABELS[part]}`));
    }
  } else {
    options.append(h('span', { class: 'embed-whole', text: 'The whole scene, as here.' }));
  }
  big.addEventListener('change', changed);
  options.append(h('label', { class: 'check' }, big, ' Projector size'));
  return options;
}

/** Opens the dialog for `state`; resolves when it closes. */
export function openEmbedDialog(state: EmbedDialogState): Promise<void> {
  const params = recordOf(state.params);
  delete params.scene;
  const isCurve = (CURVE_FIGURE_SCENES as readonly string[]).includes(state.scene);
  const urls = embedUrls(document.baseURI);
  const title = state.title ? `${state.title} — Curves Lab` : 'Curves Lab figure';

  const parts = new Set<PartName>(DEFAULT_PARTS);
  let projector = false;
  const spec = (): EmbedSpec => ({
    scene: state.scene,
    params,
    // The usual parts need no attribute.
    parts:
      parts.size === DEFAULT_PARTS.length && DEFAULT_PARTS.every((p) => parts.has(p))
        ? undefined
        : PART_NAMES.filter((p) => parts.has(p)),
    projector,
  });

  const component = snippetBlock('Web component snippet', '');
  const frame = snippetBlock('Iframe snippet', '');
  const refresh = (): void => {
    component.set(componentSnippet(spec(), urls.script));
    frame.set(iframeSnippet(spec(), urls.page, title));
  };

  const options = embedOptions(isCurve ? parts : undefined, (big) => {
    projector = big;
    refresh();
  });

  const headingId = `embed-title-${Math.random().toString(36).slice(2, 8)}`;
  const close = h('button', { type: 'button', class: 'chip primary', text: 'Close' });
  const dialog = h(
    'dialog',
    { class: 'help-dialog embed-dialog', 'aria-labelledby': headingId },
    h('h2', { id: headingId, text: 'Embed this figure' }),
    h('p', {
      class: 'embed-intro',
      text: 'Paste one snippet into a course page. The figure opens in the state shown here and stays live.',
    }),
    options,
    h('h3', { text: 'Web component' }),
    h('p', {
      class: 'embed-note',
      text: 'For pages you control (a course site, lecture notes): one script, then the element, as often as you like.',
    }),
    component.element,
    h('h3', { text: 'Iframe, for an LMS' }),
    h('p', {
      class: 'embed-note',
      text: 'For Moodle, Canvas and other LMSs: the frame runs sandboxed; the script lets the page fit its height (leave it out where scripts are not allowed, and keep the fixed height).',
    }),
    frame.element,
    location.protocol === 'file:'
      ? h('p', {
          class: 'slide-note',
          text: 'This copy of Curves Lab runs from a file, so these addresses point into your computer. Put the build folder on a web server and open this dialog there to get snippets others can use.',
        })
      : undefined,
    h('div', { class: 'dialog-actions' }, close),
  );
  refresh();
  document.body.append(dialog);

  return new Promise((resolve) => {
    close.addEventListener('click', () => dialog.close());
    dialog.addEventListener('close', () => {
      dialog.remove();
      resolve();
    });
    dialog.showModal();
  });
}
