/**
 * The practice scene's toolbar: which kind of exercise, which set (or none), which seed, and —
 * in a set — where in it. An instructor picks "Review, seed 7" and projects it; each student
 * who picks the same sees the same numbers. A seed that is not one is refused beside the field,
 * the exercise shown staying as it was.
 */
import type { KindId, PracticeLocation, SetId } from '../../../practice';
import {
  KINDS,
  MAX_SEED,
  SETS,
  exerciseIdAt,
  parseSeed,
  practiceSet,
  previousLocation,
} from '../../../practice';
import { Disposer, h } from '../../kit/dom';
import { quote } from '../../kit/urlState';
import { freshId } from './partView';

export interface Pickers {
  /** The controls, for the scene's toolbar. */
  readonly controls: readonly HTMLElement[];
  /** Shows where the scene is now. */
  show(location: PracticeLocation): void;
  destroy(): void;
}

const NO_SET = '';

function labelled(text: string, control: HTMLElement): HTMLElement {
  const id = control.id || freshId('picker');
  control.id = id;
  return h(
    'span',
    { class: 'picker' },
    h('label', { for: id, class: 'control-label', text }),
    control,
  );
}

interface SeedField {
  readonly element: HTMLElement;
  show(seed: number): void;
}

/**
 * The seed, typed: Enter or leaving the field uses it; one that is not a seed is refused beside
 * the field (aria-invalid, the reason tied by aria-describedby) and Escape shows the one in use.
 */
function createSeedField(disposer: Disposer, use: (seed: number) => void): SeedField {
  const input = h('input', {
    type: 'text',
    class: 'practice-seed',
    inputmode: 'numeric',
    autocomplete: 'off',
    spellcheck: 'false',
    size: 10,
  });
  const message = h('span', {
    class: 'field-message',
    id: freshId('seed-message'),
    role: 'status',
    'aria-live': 'polite',
  });
  input.setAttribute('aria-describedby', message.id);
  let current = 0;
  const say = (text: string): void => {
    message.textContent = text;
    if (text) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
  };
  const apply = (): void => {
    const value = parseSeed(input.value);
    if (value === undefined) {
      say(`${quote(input.value)} is not a seed: a seed is a whole number from 0 to ${MAX_SEED}.`);
      return;
    }
    say('');
    if (value !== current) use(value);
  };
  disposer.listen(input, 'change', apply);
  disposer.listen(input, 'keydown', (e) => {
    const key = (e as KeyboardEvent).key;
    if (key === 'Enter') apply();
    if (key === 'Escape') {
      input.value = String(current);
      say('');
    }
  });
  return {
    element: h('span', { class: 'picker' }, labelled('Seed', input), message),
    show(seed) {
      current = seed;
      input.value = String(seed);
      say('');
    },
  };
}

export function createPickers(go: (location: PracticeLocation) => void): Pickers {
  const disposer = new Disposer();
  const kind = h(
    'select',
    { class: 'select practice-kind' },
    ...KINDS.map((k) => h('option', { value: k.id, text: k.title })),
  );
  const set = h(
    'select',
    { class: 'select practice-set' },
    h('option', { value: NO_SET, text: 'None: one kind' }),
    ...SETS.map((s) => h('option', { value: s.id, text: s.title })),
  );
  let at: PracticeLocation | undefined;
  const seed = createSeedField(disposer, (value) => {
    if (at) go(at.mode === 'set' ? { ...at, seed: value, item: 0 } : { ...at, seed: value });
  });
  const previous = h('button', { type: 'button', class: 'chip', text: '← Previous' });
  const position = h('span', { class: 'practice-position' });
  const inSet = h('span', { class: 'practice-in-set' }, position, previous);

  disposer.listen(kind, 'change', () => {
    if (!at) return;
    go({ mode: 'single', kind: kind.value as KindId, seed: at.seed });
  });
  disposer.listen(set, 'change', () => {
    if (!at) return;
    if (set.value === NO_SET) {
      // Leaving a set keeps the exercise on the screen: its kind, with its own seed.
      const { kind: k, seed: s } = exerciseIdAt(at);
      go({ mode: 'single', kind: k, seed: s });
    } else go({ mode: 'set', set: set.value as SetId, seed: at.seed, item: 0 });
  });
  disposer.listen(previous, 'click', () => {
    const back = at && previousLocation(at);
    if (back) go(back);
  });

  return {
    controls: [labelled('Exercise', kind), labelled('Set', set), seed.element, inSet],
    show(location) {
      at = location;
      kind.value = exerciseIdAt(location).kind;
      set.value = location.mode === 'set' ? location.set : NO_SET;
      seed.show(location.seed);
      inSet.hidden = location.mode !== 'set';
      if (location.mode === 'set') {
        const size = practiceSet(location.set, location.seed).items.length;
        position.textContent = `Exercise ${location.item + 1} of ${size}`;
        previous.setAttribute('aria-disabled', String(location.item === 0));
      }
    },
    destroy: () => disposer.dispose(),
  };
}
