/**
 * Polite messages about ignored input ("t=“2” was ignored: …"), each with its own
 * dismiss button, in a live region above the figure: the app's above its scene, an
 * embedded figure's above itself.
 */
import { appendChildren, h } from './dom';

export interface Notices {
  /** The live region; put it above what it speaks about. */
  readonly element: HTMLElement;
  /** Adds one notice per message (none for an empty list). */
  notify(messages: readonly string[]): void;
  /** Removes every notice (a new scene, a new figure). */
  clear(): void;
}

export function createNotices(): Notices {
  const element = h('div', { class: 'notices', role: 'status', 'aria-live': 'polite' });
  return {
    element,
    notify(messages) {
      for (const text of messages) {
        const close = h('button', {
          type: 'button',
          class: 'notice-close',
          'aria-label': 'Dismiss this message',
          text: '×',
        });
        const item = h('p', { class: 'notice' }, h('span', { text }), close);
        close.addEventListener('click', () => item.remove());
        appendChildren(element, item);
      }
    },
    clear: () => element.replaceChildren(),
  };
}
