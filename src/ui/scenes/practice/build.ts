/**
 * The practice scene on the page: the toolbar's pickers, the exercise at the store's location
 * with its worked solution beside it, and the progress panel. Moving on (Next, a picker, a
 * kind in the progress table) sets the location: the exercise is built anew in place and the
 * kit writes the location into the URL, so the address bar names the exercise on the screen.
 */
import type { KindId, PracticeLocation } from '../../../practice';
import { exerciseAt, nextLocation, practiceSet, SETS } from '../../../practice';
import { appendChildren, h } from '../../kit/dom';
import type { SceneBuilt, SceneKit } from '../../kit/scene';
import type { ExerciseView } from './exerciseView';
import { createExerciseView } from './exerciseView';
import { createPickers } from './pickers';
import { createProgressPanel } from './progressPanel';
import { createProgressStore } from './progressStore';

/** Where the exercise stands, in a line above its title. */
function whereText(location: PracticeLocation): string {
  if (location.mode === 'single') return `Seed ${location.seed}`;
  const title = SETS.find((s) => s.id === location.set)?.title ?? location.set;
  const size = practiceSet(location.set, location.seed).items.length;
  return `${title}, exercise ${location.item + 1} of ${size} (set seed ${location.seed})`;
}

export function buildPractice(kit: SceneKit<PracticeLocation>): SceneBuilt {
  const { store, frame, context, disposer, own } = kit;
  // The app gives a memory (typed answers per tab; progress in localStorage); an embedded
  // figure gives none, and keeps nothing in its host page's storage.
  const progress = own(
    createProgressStore(context.answers ? () => window.localStorage : undefined, window),
  );
  let view: ExerciseView | undefined;
  disposer.add(() => view?.destroy());
  const go = (to: PracticeLocation): void => {
    focusNext = true;
    store.set(to);
    // At once, not a frame later: the next exercise is there when the click's handler returns.
    store.flush();
  };
  const pickers = own(createPickers(go));
  kit.controls(...pickers.controls);
  const main = h('div', { class: 'practice-area-main' });
  const aside = h('div', { class: 'practice-area-aside' });
  const panel = own(
    createProgressPanel(progress, (kind: KindId) =>
      go({ mode: 'single', kind, seed: store.get().seed }),
    ),
  );
  appendChildren(aside, panel.element);
  appendChildren(frame.body, h('div', { class: 'practice-grid' }, main, aside));

  // Moving on (Next, a picker, the progress table) focuses the new exercise; opening does not.
  let focusNext = false;
  function show(to: PracticeLocation): void {
    view?.destroy();
    const exercise = exerciseAt(to);
    view = createExerciseView({
      exercise,
      where: whereText(to),
      progress,
      answers: context.answers,
      theme: kit.theme,
      onNext: () => go(nextLocation(store.get())),
    });
    appendChildren(main, view.element);
    aside.prepend(view.solution);
    pickers.show(to);
    panel.current(exercise.kind);
    if (focusNext) view.focus();
    focusNext = false;
  }
  show(store.get());
  disposer.add(store.subscribe(show));

  // The matching exercise's drags can be undone (Ctrl+Z); the typed fields have their own.
  return { history: () => view?.history };
}
