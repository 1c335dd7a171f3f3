/**
 * "Your progress": per kind, the exercises attempted and those right at the first try, as
 * this browser has counted them (nothing leaves the page), each kind a link to practise it;
 * a note where the progress cannot be kept; and "Forget my progress", asked twice.
 */
import type { KindId } from '../../../practice';
import { KINDS } from '../../../practice';
import { Disposer, h } from '../../kit/dom';
import type { ProgressStore } from './progressStore';
import { freshId } from './partView';

export interface ProgressPanel {
  readonly element: HTMLElement;
  /** Marks the kind on the screen now. */
  current(kind: KindId): void;
  destroy(): void;
}

interface KindRow {
  readonly id: KindId;
  readonly row: HTMLTableRowElement;
  readonly attempted: HTMLElement;
  readonly firstTry: HTMLElement;
}

/** The table's rows: a kind's name as a link (a plain click stays in the scene), its counts. */
function kindRows(disposer: Disposer, practise: (kind: KindId) => void): KindRow[] {
  return KINDS.map((k) => {
    const link = h('a', {
      href: `?${new URLSearchParams({ scene: 'practice', kind: k.id }).toString()}`,
      text: k.title,
    });
    disposer.listen(link, 'click', (e) => {
      const m = e as MouseEvent;
      if (m.button !== 0 || m.ctrlKey || m.metaKey || m.shiftKey || m.altKey) return;
      e.preventDefault();
      practise(k.id);
    });
    const attempted = h('td');
    const firstTry = h('td');
    const row = h('tr', {}, h('th', { scope: 'row' }, link), attempted, firstTry);
    return { id: k.id, row, attempted, firstTry };
  });
}

function progressTable(rows: readonly KindRow[]): HTMLTableElement {
  const head = (text: string): HTMLElement => h('th', { scope: 'col', text });
  return h(
    'table',
    { class: 'readout-table progress-table' },
    h(
      'thead',
      {},
      h('tr', {}, head('Exercise'), head('Attempted'), head('Right at the first try')),
    ),
    h('tbody', {}, ...rows.map((r) => r.row)),
  );
}

/** "Forget my progress", then "Yes, forget it" or "Keep it"; what was done, said politely. */
function forgetControls(disposer: Disposer, store: ProgressStore): HTMLElement[] {
  const forget = h('button', { type: 'button', class: 'chip', text: 'Forget my progress' });
  const yes = h('button', { type: 'button', class: 'chip', text: 'Yes, forget it' });
  const no = h('button', { type: 'button', class: 'chip', text: 'Keep it' });
  const confirm = h(
    'span',
    { class: 'progress-confirm', hidden: true },
    h('span', { text: 'Forget every count, in this browser? ' }),
    yes,
    no,
  );
  const said = h('p', { class: 'progress-said', role: 'status', 'aria-live': 'polite' });
  const asking = (on: boolean): void => {
    forget.hidden = on;
    confirm.hidden = !on;
    (on ? no : forget).focus();
  };
  disposer.listen(forget, 'click', () => {
    said.textContent = '';
    asking(true);
  });
  disposer.listen(no, 'click', () => asking(false));
  disposer.listen(yes, 'click', () => {
    store.forget();
    asking(false);
    said.textContent = 'Your progress is forgotten: every count is back at 0.';
  });
  return [h('div', { class: 'progress-actions' }, forget, confirm), said];
}

export function createProgressPanel(
  store: ProgressStore,
  practise: (kind: KindId) => void,
): ProgressPanel {
  const disposer = new Disposer();
  const titleId = freshId('progress-title');
  const rows = kindRows(disposer, practise);
  const note = h('p', { class: 'progress-note', role: 'status', 'aria-live': 'polite' });
  const element = h(
    'section',
    { class: 'part practice-progress', 'aria-labelledby': titleId },
    h('h2', { class: 'part-title', id: titleId, text: 'Your progress' }),
    progressTable(rows),
    note,
    h('p', {
      class: 'progress-privacy',
      text: 'Counted in this browser only; nothing leaves the page.',
    }),
    ...forgetControls(disposer, store),
  );

  const render = (): void => {
    const kinds = store.get().kinds;
    for (const r of rows) {
      r.attempted.textContent = String(kinds[r.id].attempted);
      r.firstTry.textContent = String(kinds[r.id].firstTry);
    }
    note.textContent = store.note() ?? '';
  };
  render();
  disposer.add(store.subscribe(render));

  return {
    element,
    current(kind) {
      for (const r of rows) {
        if (r.id === kind) r.row.setAttribute('aria-current', 'true');
        else r.row.removeAttribute('aria-current');
      }
    },
    destroy() {
      disposer.dispose();
      element.remove();
    },
  };
}
